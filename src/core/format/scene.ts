/**
 * The scene document, version 2 (docs/ARCHITECTURE.md §3: version 1 with its
 * extensions, and a layer's rigidity on an even scale; migrations.ts reads version 1):
 * plain data, the only thing saved.
 * Units are canvas pixels with y pointing down; time is in frames.
 *
 * These types describe a document that has passed `loadScene`; every field is
 * present (defaults filled) and every number is finite. Unknown fields that a
 * newer tool wrote are kept on the objects (see `Extra`) so they survive a save.
 */

/** Fields this version does not know, kept for forward compatibility. */
export type Extra = { [unknownField: string]: unknown };

export const SCENE_FORMAT = 'energy-brushes-scene';
export const SCENE_VERSION = 2;

export { BUILTIN_PARTICLES, type BuiltinParticle } from './particleKinds.ts';

/** [x, y] or [x, y, pressure 0..1]. */
export type Point = [number, number] | [number, number, number];

/** An arc-length range, as fractions 0..1 of the stroke's drawn length. */
export type Range = [number, number];

export interface Texture extends Extra {
  /** A data URL (PNG, JPEG, WebP or GIF). */
  image: string;
  /** Placement of the image on the canvas, in canvas pixels. */
  x: number;
  y: number;
  width: number;
  height: number;
}

export interface Stroke extends Extra {
  id: string;
  points: Point[];
  closed: boolean;
  fill: string | null;
  dynamic: boolean;
  color: string;
  width: number;
  opacity: number;
  texture: Texture | null;
  anchors: Range[];
  rigid: Range[];
  /**
   * Rigid body (an extension of v1, beyond the paper, which "does not support (near)
   * rigid object animations"): the stroke keeps its drawn shape exactly and the flow
   * moves and turns it as a whole (rigidBody.ts): a leaf on water, a paper boat; one
   * anchored sample pins it (a lantern on a string), two or more hold it still. The
   * loader fills it in (false); code may omit it.
   */
  rigidBody?: boolean;
}

export interface Randomness extends Extra {
  interval: number;
  speed: number;
  strength: number;
  size: number;
}

export interface Fade extends Extra {
  /** Fraction of the path over which the parameter ramps up from 0. */
  in: number;
  /** Fraction of the path over which the parameter ramps down to 0. */
  out: number;
}

export type FadedParameter = 'interval' | 'speed' | 'strength' | 'size';

/** One colour of a tint's gradient, at a point of the particle's progress along its path. */
export interface TintStop extends Extra {
  /** Progress along the brush path, 0 (its start) to 1 (its end). */
  at: number;
  /** The colour the particle lends, hex (#rrggbb); null keeps the stroke's own colour (opacity only). */
  color: string | null;
  /** Factor on the stroke's opacity, 0..1. */
  opacity: number;
}

/**
 * How a flow particle changes the colour and opacity of the samples it passes (the
 * paper's "other attributes"): it pulls each sample within its size toward its
 * current colour, by `amount` per frame at its centre (less toward its edge); a
 * sample no particle is near returns toward the stroke's own colour and opacity by
 * `recovery` per frame. A v1 extension: brushes and custom particles may carry one.
 */
export interface Tint extends Extra {
  /** The particle's colour and opacity over its progress, `at` increasing (1 to 8 stops). */
  stops: TintStop[];
  /** Fraction of the way to the particle's colour a sample moves per frame, 0..1. */
  amount: number;
  /** Fraction of the way back to its own colour a sample moves per frame, 0..1. */
  recovery: number;
}

export interface EnergyBrush extends Extra {
  id: string;
  /** A built-in kind's id (particleKinds.ts) or the id of a custom particle of the scene. */
  particle: string;
  /** Particles travel from the first point to the last. */
  path: [number, number][];
  interval: number;
  speed: number;
  strength: number;
  size: number;
  clockwise: boolean;
  randomness: Randomness;
  /**
   * Gusts (an extension of v1): how far the strength of the particles it emits
   * rises and falls over time, a fraction 0..1 of its strength, in swells a few
   * seconds long (energyBrush.ts, gustFactor). The loader fills it in (0).
   */
  gust?: number;
  fade: Partial<Record<FadedParameter, Fade>> & Extra;
  /**
   * Colour influence of its particles; null takes its custom particle's, if any. The
   * loader always fills it (default null); documents built in code may omit it.
   */
  tint?: Tint | null;
}

export interface Motion extends Extra {
  /** [frame, dx, dy], frames increasing. */
  points: [number, number, number][];
  speed: number;
}

/** What a static force does (see staticForces.ts). */
export type ForceKind = 'gravity' | 'wind' | 'attractor' | 'repeller';

/**
 * A force that neither travels nor changes with time (the paper's participants asked
 * for gravity): a velocity field of the layer, added to its flow particles' in the
 * influence stage. A v1 extension: layers may carry `forces`, default none.
 */
export interface StaticForce extends Extra {
  id: string;
  kind: ForceKind;
  /** Velocity at full effect, px per unit time (the step moves t_g·strength px). */
  strength: number;
  /** Gravity: the direction it pulls, [dx, dy] (normalized when compiled). */
  direction: [number, number];
  /** Steady wind: the path whose tangent it blows along; attractor/repeller: path[0] is the point. */
  path: [number, number][];
  /** Reach in px: the wind's half-width, an attractor's radius. Gravity reaches everywhere. */
  size: number;
}

export interface Layer extends Extra {
  id: string;
  name: string;
  visible: boolean;
  running: boolean;
  stretch: number;
  /**
   * Rigidity, 0..1 (version 2's even scale): how firmly the parts painted rigid, or
   * a mesh with none painted, keep their drawn shape; the constraint's strength is
   * rigidityStrength(rigidity) (rigidityScale.ts), so equal steps change the motion
   * about equally (0.5 keeps about half of it, 1 none).
   */
  rigidity: number;
  /**
   * Elastic pull (an extension of v1): the fraction of each free dynamic sample's
   * offset from its drawn place (relative to the layer's motion) taken back every
   * frame, 0..1. The loader fills it in (see sceneSchema); code may omit it (0).
   */
  elasticity?: number;
  /**
   * Flutter (an extension of v1): how far each flow particle of the layer tilts its
   * push off its direction of travel, alternately to one side and the other from one
   * particle to the next, as a transverse fraction 0..1 (1: 45°). The loader fills it
   * in (0); code may omit it.
   */
  flutter?: number;
  /**
   * Swing (an extension of v1): the share of its last frame's motion each free
   * dynamic sample keeps, 0..1 (inertia.ts): strands and cloth carry momentum and
   * overshoot; 1 − swing is the damping. The loader fills it in (0: the paper's
   * first-order step); code may omit it.
   */
  swing?: number;
  /**
   * Fold (an extension of v1): how freely a mesh (a filled or textured stroke) folds
   * inside, 0..1 (strokeMesh.ts, stretchMesh): 0 holds every edge both ways (card),
   * 1 lets inner edges shorten while each triangle keeps its area (cloth). The loader
   * fills it in (0); code may omit it.
   */
  fold?: number;
  /**
   * The material the layer was set to (an extension of v1): 'smoke', 'water' and
   * 'fire' make its filled strokes flow as outlines; any other ('cloth', 'strand',
   * 'custom') makes them meshes that keep their form. The loader fills it in
   * ('custom'); code may omit it.
   */
  material?: string;
  motion: Motion | null;
  strokes: Stroke[];
  brushes: EnergyBrush[];
  /** Static forces; the loader always fills it (default none), documents built in code may omit it. */
  forces?: StaticForce[];
}

export interface Keyframe extends Extra {
  lifetime: number;
  /** 2·n·n numbers: [vx, vy] per node, row-major, row 0 at local y = −1 (see fields.ts). */
  field: number[];
}

export interface CustomParticle extends Extra {
  id: string;
  name: string;
  color: string;
  resolution: number;
  keyframes: Keyframe[];
  /** Colour influence of brushes using this particle that have none of their own. */
  tint?: Tint | null;
}

export interface Scene extends Extra {
  /**
   * The URL or path of the format's JSON Schema (the package ships it as
   * `energy-brushes/scene.schema.json`), for editors that validate JSON. Optional;
   * kept on save and otherwise ignored.
   */
  $schema?: string;
  format: typeof SCENE_FORMAT;
  version: typeof SCENE_VERSION;
  width: number;
  height: number;
  background: string;
  fps: number;
  seed: number;
  particles: CustomParticle[];
  layers: Layer[];
}
