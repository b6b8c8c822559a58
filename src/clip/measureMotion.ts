import { compile, frameOf, step, type Scene, type World } from '../core/index.ts';
import { captureShape, meanDisplacement, type FrameShape } from './frameShape.ts';

/**
 * Below this mean frame-to-frame displacement (scene px per scene frame, ≈1 px a
 * second at 60 fps) a clip "barely moves": exported, it looks like a still picture.
 * The bundled examples move 0.05–1 px a frame once warmed up.
 */
export const BARELY_MOVES = 0.02;

/**
 * How much a scene's animation moves from frame to frame, measured by simulating it
 * a few steps at a time (so a dialog can measure without freezing the page), from
 * frame 0 on. `step(t)` is the mean displacement (see meanDisplacement) from frame
 * t − 1 to frame t.
 */
export interface MotionProfile {
  /** Frames simulated so far (frame 0 counts). */
  frames(): number;
  /** Simulates `steps` more frames. */
  advance(steps: number): void;
  /** Mean displacement per scene frame over frames [from, to), both clamped to what is simulated; 0 for fewer than two frames. */
  meanStep(from: number, to: number): number;
}

export function measureMotion(scene: Scene): MotionProfile {
  let world: World | null = null;
  let prev: FrameShape | null = null;
  // steps[t] is the displacement from frame t − 1 to t; steps[0] is unused.
  let steps = new Float64Array(256);
  let frames = 0;
  return {
    frames: () => frames,
    advance(n) {
      for (let i = 0; i < n; i++) {
        if (!world) {
          world = compile(scene);
        } else {
          step(world);
        }
        const shape = captureShape(frameOf(world));
        if (frames >= steps.length) {
          const grown = new Float64Array(steps.length * 2);
          grown.set(steps);
          steps = grown;
        }
        steps[frames] = prev ? meanDisplacement(prev, shape) : 0;
        prev = shape;
        frames++;
      }
    },
    meanStep(from, to) {
      const a = Math.max(1, Math.floor(from) + 1);
      const b = Math.min(frames, Math.floor(to));
      if (b <= a) return 0;
      let sum = 0;
      for (let t = a; t < b; t++) sum += steps[t];
      return sum / (b - a);
    },
  };
}
