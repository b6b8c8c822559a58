// From the files, not core/index.ts: the render worker loads this, and the index
// brings the scene loader (zod), a third of a second to load in a worker.
import { compile, frameOf, step } from '../core/sim/world.ts';
import type { Frame, Scene } from '../core/index.ts';
import { blendFrame } from './blendFrame.ts';
import { captureShape, type FrameShape } from './frameShape.ts';
import type { LoopPlan } from './planLoop.ts';

/**
 * The frames of an export, simulated from the document (so the editor and the
 * command line give the same pictures): without a loop, scene frames start …
 * start+frames−1 (frame 0 is the document's shapes, then one step per frame; the
 * frames before `start` are simulated, not shown); with one, the
 * loop's `length` frames after its warm-up, the last `blend` of them blended into
 * the frames just before the first, so the last flows into the first as one step
 * does into the next. Each frame is valid until the next is asked for.
 */
export function* animationFrames(
  scene: Scene,
  loop: LoopPlan | null,
  frames: number,
  start = 0,
): Generator<Frame, void, undefined> {
  const world = compile(scene);
  if (!loop) {
    while (world.frame < start) step(world);
    for (let i = 0; i < frames; i++) {
      if (i > 0) step(world);
      yield frameOf(world);
    }
    return;
  }
  const { warmup, length, blend, frameStep } = loop;
  for (let i = 0; i < warmup - blend; i++) step(world);
  // The frames just before the loop's first: what its last frames blend into.
  const before: FrameShape[] = [];
  for (let j = 0; j < blend; j++) {
    before.push(captureShape(frameOf(world)));
    step(world);
  }
  for (let i = 0; i < length; i++) {
    if (i > 0) step(world);
    const j = i - (length - blend);
    if (j < 0) {
      yield frameOf(world);
      continue;
    }
    // The weight reaches 1 on the last frame the output keeps, which then shows the
    // frame one output step before the first.
    yield blendFrame(frameOf(world), before[j], smoothstep(Math.min(1, (j + frameStep) / blend)));
  }
}

/** 3t² − 2t³: starts and ends the blend without a kink in the motion. */
function smoothstep(t: number): number {
  return t * t * (3 - 2 * t);
}
