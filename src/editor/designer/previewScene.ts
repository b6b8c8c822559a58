/**
 * The designer's preview (issue: "one particle travelling along a short path with
 * the current design acting on a test stroke"): a tiny scene compiled and stepped
 * by the core like any other, so what it shows is what a brush will do.
 */
import {
  compile,
  defaultForce,
  emptyScene,
  patchWorld,
  step,
  type CustomParticle,
  type Scene,
  type StaticForce,
  type World,
} from '../../core/index.ts';

export const PREVIEW_WIDTH = 320;
export const PREVIEW_HEIGHT = 200;
const SPEED = 2;
/** Frames the particle takes to cross, and a pause before it starts again. */
export const PREVIEW_FRAMES = Math.round((PREVIEW_HEIGHT - 20) / SPEED) + 30;

/**
 * With static forces on, the test stroke first settles under them for this many
 * frames (unseen), so the particle meets it as it will hang in the scene.
 */
export const SETTLE_FRAMES = 180;
/**
 * Stretch iterations of the preview's layer when static forces act: the test stroke
 * keeps its length and hangs at rest within SETTLE_FRAMES. At the default layer's 4
 * it gives a little to the pull every frame and creeps out of the small stage for
 * seconds (gravity 10: 107 px in 120 frames, still moving at 600).
 */
export const FORCES_STRETCH = 30;

/**
 * The preview's scene: the particle's brush crossing the test stroke, with the
 * static forces given (see previewForces) acting on the same layer.
 */
export function previewScene(particle: CustomParticle, forces: readonly StaticForce[] = []): Scene {
  const y = PREVIEW_HEIGHT / 2;
  const points: [number, number][] = [];
  for (let x = 40; x <= PREVIEW_WIDTH - 40; x += 8) points.push([x, y]);
  return {
    ...emptyScene(),
    width: PREVIEW_WIDTH,
    height: PREVIEW_HEIGHT,
    background: '#ffffff',
    particles: [particle],
    layers: [
      {
        id: 'preview',
        name: 'Preview',
        visible: true,
        running: true,
        stretch: forces.length > 0 ? FORCES_STRETCH : 4,
        rigidity: 0,
        motion: null,
        forces: [...forces],
        strokes: [
          {
            id: 'test-stroke',
            points,
            closed: false,
            fill: null,
            dynamic: true,
            color: '#334155',
            width: 2.5,
            opacity: 1,
            texture: null,
            // Anchored at both ends, like the paper's fire stroke of Figure 17a.
            anchors: [
              [0, 0.03],
              [0.97, 1],
            ],
            rigid: [],
          },
        ],
        brushes: [
          {
            id: 'preview-brush',
            particle: particle.id,
            // Bottom to top: the particle's direction of travel is up, as on the field canvas.
            path: [
              [PREVIEW_WIDTH / 2, PREVIEW_HEIGHT - 10],
              [PREVIEW_WIDTH / 2, 10],
            ],
            // One particle per run: the next would come after the preview restarts.
            interval: 100_000,
            speed: SPEED,
            strength: 1,
            size: 56,
            clockwise: true,
            randomness: { interval: 0, speed: 0, strength: 0, size: 0 },
            fade: {},
          },
        ],
      },
    ],
  };
}

/** The designer's choice of static forces for the preview. */
export interface PreviewForceSettings {
  /** A gravity of the preview's own, to try the design under. */
  gravity: boolean;
  /** Its strength, px per unit time (as a Gravity force's). */
  gravityStrength: number;
  /** The way it pulls, degrees: 90 is down. */
  gravityAngle: number;
  /** Also the active layer's own static forces, those that act everywhere (gravity). */
  layerForces: boolean;
}

export const DEFAULT_PREVIEW_FORCES: PreviewForceSettings = {
  gravity: false,
  gravityStrength: 10,
  gravityAngle: 90,
  layerForces: false,
};

/**
 * The static forces the preview acts with: the preview's own gravity, and the active
 * layer's gravity forces when asked. A layer's wind, attractors and repellers act at
 * places on the main canvas that the preview's small stage does not have, so they
 * are left out, and counted for the designer to say so.
 */
export function previewForces(
  settings: PreviewForceSettings,
  layerForces: readonly StaticForce[],
): { forces: StaticForce[]; leftOut: number } {
  const forces: StaticForce[] = [];
  let leftOut = 0;
  if (settings.layerForces) {
    for (const f of layerForces) {
      if (f.kind === 'gravity') forces.push({ ...f, id: `layer-${f.id}` });
      else leftOut++;
    }
  }
  if (settings.gravity) {
    const a = (settings.gravityAngle * Math.PI) / 180;
    const r3 = (x: number) => Math.round(x * 1000) / 1000;
    forces.push({
      ...defaultForce('preview-gravity', 'gravity'),
      strength: settings.gravityStrength,
      direction: [r3(Math.cos(a)), r3(Math.sin(a))],
    });
  }
  return { forces, leftOut };
}

/**
 * A preview world ready to run: with static forces, the test stroke has settled
 * under them for SETTLE_FRAMES (without the brush), then the brush is added and
 * emits its particle on the next step. `start` is the frame the run starts at.
 */
export function startPreview(scene: Scene): { world: World; start: number } {
  const forces = scene.layers[0]?.forces ?? [];
  if (forces.length === 0) return { world: compile(scene), start: 0 };
  const still: Scene = {
    ...scene,
    layers: scene.layers.map((l) => ({ ...l, brushes: [] })),
  };
  const world = compile(still);
  for (let i = 0; i < SETTLE_FRAMES; i++) step(world);
  return { world: patchWorld(world, scene), start: world.frame };
}

/** Which key-frame a particle of this age shows (the core's rule: in order, repeating). */
export function keyframeIndexAt(lifetimes: readonly number[], age: number): number {
  const period = lifetimes.reduce((s, l) => s + l, 0);
  let t = period > 0 ? age % period : 0;
  for (let k = 0; k < lifetimes.length; k++) {
    if (t < lifetimes[k]) return k;
    t -= lifetimes[k];
  }
  return lifetimes.length - 1;
}
