/**
 * The scene document, version 1 (DESIGN §2): plain data, the only thing saved.
 * Units are canvas pixels with y pointing down; time is in frames.
 *
 * These types describe a document that has passed `loadScene`; every field is
 * present (defaults filled) and every number is finite. Unknown fields that a
 * newer tool wrote are kept on the objects (see `Extra`) so they survive a save.
 */

/** Fields this version does not know, kept for forward compatibility. */
export type Extra = { [unknownField: string]: unknown };

export const SCENE_FORMAT = 'energy-brushes-scene';
export const SCENE_VERSION = 1;

export type BuiltinParticle = 'wind' | 'swirl' | 'smoke';
export const BUILTIN_PARTICLES: readonly BuiltinParticle[] = ['wind', 'swirl', 'smoke'];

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

export interface EnergyBrush extends Extra {
  id: string;
  /** 'wind' | 'swirl' | 'smoke' or the id of a custom particle of the scene. */
  particle: string;
  /** Particles travel from the first point to the last. */
  path: [number, number][];
  interval: number;
  speed: number;
  strength: number;
  size: number;
  clockwise: boolean;
  randomness: Randomness;
  fade: Partial<Record<FadedParameter, Fade>> & Extra;
}

export interface Motion extends Extra {
  /** [frame, dx, dy], frames increasing. */
  points: [number, number, number][];
  speed: number;
}

export interface Layer extends Extra {
  id: string;
  name: string;
  visible: boolean;
  running: boolean;
  stretch: number;
  rigidity: number;
  motion: Motion | null;
  strokes: Stroke[];
  brushes: EnergyBrush[];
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
}

export interface Scene extends Extra {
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
