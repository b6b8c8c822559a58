/**
 * The designer's preview (issue: "one particle travelling along a short path with
 * the current design acting on a test stroke"): a tiny scene compiled and stepped
 * by the core like any other, so what it shows is what a brush will do.
 */
import { emptyScene, type CustomParticle, type Scene } from '../../core/index.ts';

export const PREVIEW_WIDTH = 320;
export const PREVIEW_HEIGHT = 200;
const SPEED = 2;
/** Frames the particle takes to cross, and a pause before it starts again. */
export const PREVIEW_FRAMES = Math.round((PREVIEW_HEIGHT - 20) / SPEED) + 30;

export function previewScene(particle: CustomParticle): Scene {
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
        stretch: 4,
        rigidity: 0,
        motion: null,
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
