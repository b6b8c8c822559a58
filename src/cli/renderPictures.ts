import { createCanvas, type Image } from '@napi-rs/canvas';
import type { Scene } from '../core/index.ts';
import { animationFrames } from '../clip/animationFrames.ts';
import { createLoopMeter, type LoopJump } from '../clip/loopMeter.ts';
import type { LoopPlan } from '../clip/planLoop.ts';
import { draw } from '../render/draw.ts';

/**
 * What `render` asks of the frames, as plain data: the same job runs on the main
 * thread or is posted to the render worker (renderWorker.ts).
 */
export interface PictureJob {
  scene: Scene;
  loop: LoopPlan | null;
  frames: number;
  /** Output pixels per scene px; the canvas is the scene's size times this, rounded. */
  scale: number;
  width: number;
  height: number;
  /** RGBA pixels (GIF, video) or a PNG file (PNG, PNG sequence) per kept frame. */
  format: 'rgba' | 'png';
  /** Which frames the output keeps: every k-th from the first, or only the last. */
  keep: number | 'last';
}

/** One kept frame's picture. */
export interface Picture {
  /** The frame's index in the render, 0-based. */
  index: number;
  bytes: Uint8Array;
}

/** Whether frame i (0-based) of `frames` goes into the output. */
export function keeps(job: Pick<PictureJob, 'keep' | 'frames'>, i: number): boolean {
  return job.keep === 'last' ? i === job.frames - 1 : i % job.keep === 0;
}

/**
 * The pictures of a render, in order, on this thread: simulate each frame, draw the
 * kept ones and read them out. `onFrame(done)` is told after each frame (kept or
 * not), for progress. Returns the loop seam's measure when the job is a loop.
 */
export async function* renderPictures(
  job: PictureJob,
  images: ReadonlyMap<string, Image>,
  onFrame: (done: number) => void = () => {},
): AsyncGenerator<Picture, LoopJump | null, undefined> {
  const canvas = createCanvas(job.width, job.height);
  const ctx = canvas.getContext('2d');
  const meter = job.loop ? createLoopMeter() : null;
  let i = 0;
  for (const frame of animationFrames(job.scene, job.loop, job.frames)) {
    if (keeps(job, i)) {
      draw(ctx, frame, { scale: job.scale, images });
      meter?.add(frame);
      const bytes =
        job.format === 'png'
          ? await canvas.encode('png')
          : ctx.getImageData(0, 0, job.width, job.height).data;
      yield { index: i, bytes: bytes as Uint8Array };
    }
    onFrame(++i);
  }
  return meter ? meter.result() : null;
}
