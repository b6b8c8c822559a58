import type { Frame, Scene } from '../core/index.ts';
import { animationFrames } from './animationFrames.ts';
import { createLoopMeter, type LoopJump } from './loopMeter.ts';
import { planLoop, type LoopPlan } from './planLoop.ts';

/** A clip when not told its length: 2 s of scene frames. */
const DEFAULT_SECONDS = 2;

export interface ClipOptions {
  /** Scene frames wanted (a loop rounds them up to whole periods); default 2 s. */
  frames?: number;
  /**
   * The first scene frame shown; the frames before it are simulated, not shown. With
   * a loop, above 0 it is the loop's warm-up (the editor's export range).
   */
  start?: number;
  /** Which frames an output keeps: every k-th from the first (default 1), or only the last. */
  keep?: number | 'last';
  /** A seamless loop (see planLoop), cut in whole numbers of the kept frames. */
  loop: boolean;
}

/** What to simulate for an output, as plain data (it is posted to workers as it is). */
export interface Clip {
  loop: LoopPlan | null;
  /** Scene frames in the clip: the loop's length, or the frames asked for. */
  frames: number;
  start: number;
  keep: number | 'last';
}

/** One kept frame of a clip. */
export interface ClipFrame {
  frame: Frame;
  /** Its index in the clip, 0-based, counting the frames not kept. */
  index: number;
}

/** Plans the clip an output takes from `scene` (the loop, when asked, planned in full). */
export function planClip(scene: Scene, options: ClipOptions): Clip {
  const keep = options.keep === 'last' ? 'last' : Math.max(1, Math.round(options.keep ?? 1));
  const start = Math.max(0, Math.round(options.start ?? 0));
  const loop = options.loop
    ? planLoop(scene, {
        minFrames: options.frames,
        frameStep: keep === 'last' ? 1 : keep,
        warmup: start > 0 ? start : undefined,
      })
    : null;
  const frames = loop
    ? loop.length
    : (options.frames ?? Math.max(1, Math.round(DEFAULT_SECONDS * scene.fps)));
  return { loop, frames, start, keep };
}

/** Whether frame i (0-based) of the clip goes into the output. */
export function keeps(clip: Pick<Clip, 'keep' | 'frames'>, i: number): boolean {
  return clip.keep === 'last' ? i === clip.frames - 1 : i % clip.keep === 0;
}

/** How many frames the output gets. */
export function keptFrames(clip: Pick<Clip, 'keep' | 'frames'>): number {
  return clip.keep === 'last' ? 1 : Math.ceil(clip.frames / clip.keep);
}

/**
 * The kept frames of a clip, in order, simulated from the document (see
 * animationFrames: the warm-up, the loop and its blend), so that the editor and the
 * command line give the same pictures. Each frame is valid until the next is asked
 * for. `onFrame(done)` is told after each scene frame, kept or not, for progress.
 * Returns a loop's seam, measured over the kept frames; null without a loop.
 */
export function* clipFrames(
  scene: Scene,
  clip: Clip,
  onFrame: (done: number) => void = () => {},
): Generator<ClipFrame, LoopJump | null, undefined> {
  const meter = clip.loop ? createLoopMeter() : null;
  let i = 0;
  for (const frame of animationFrames(scene, clip.loop, clip.frames, clip.start)) {
    if (keeps(clip, i)) {
      yield { frame, index: i };
      // Still this frame: the world steps only when the next is asked for.
      meter?.add(frame);
    }
    onFrame(++i);
  }
  return meter ? meter.result() : null;
}
