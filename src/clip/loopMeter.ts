import type { Frame } from '../core/index.ts';
import { captureShape, meanDisplacement, type FrameShape } from './frameShape.ts';

/** How smoothly a loop closes, in scene px of mean stroke-sample displacement. */
export interface LoopJump {
  /** From the last frame to the first (the seam). */
  jump: number;
  /** Mean and largest displacement between consecutive frames. */
  meanStep: number;
  maxStep: number;
  frames: number;
}

/** Measures a sequence of output frames, fed in order, for its loop seam. */
export function createLoopMeter(): { add(frame: Frame): void; result(): LoopJump } {
  let first: FrameShape | null = null;
  let prev: FrameShape | null = null;
  let sum = 0;
  let max = 0;
  let frames = 0;
  return {
    add(frame) {
      const shape = captureShape(frame);
      if (prev) {
        const d = meanDisplacement(prev, shape);
        sum += d;
        max = Math.max(max, d);
      } else {
        first = shape;
      }
      prev = shape;
      frames++;
    },
    result() {
      return {
        jump: first && prev ? meanDisplacement(prev, first) : 0,
        meanStep: frames > 1 ? sum / (frames - 1) : 0,
        maxStep: max,
        frames,
      };
    },
  };
}

/** `loop jump 0.41 px (last → first), frame-to-frame 0.52 px mean, 1.3 px max`. */
export function describeLoopJump(j: LoopJump): string {
  const px = (v: number) => `${v < 10 ? v.toFixed(3) : v.toFixed(1)} px`;
  return `loop jump ${px(j.jump)} (last → first); frame to frame ${px(j.meanStep)} mean, ${px(j.maxStep)} max`;
}
