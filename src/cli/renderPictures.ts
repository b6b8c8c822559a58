import { createCanvas, type Image } from '@napi-rs/canvas';
import type { Scene } from '../core/index.ts';
import { clipFrames, type Clip } from '../clip/clipFrames.ts';
import type { LoopJump } from '../clip/loopMeter.ts';
import { draw } from '../render/draw.ts';

/**
 * What `render` asks of the frames, as plain data: the same job runs on the main
 * thread or is posted to the render worker (renderWorker.ts).
 */
export interface PictureJob {
  scene: Scene;
  /** The frames, and which of them the output keeps (every k-th, or only the last). */
  clip: Clip;
  /** Output pixels per scene px; the canvas is the scene's size times this, rounded. */
  scale: number;
  width: number;
  height: number;
  /** RGBA pixels (GIF, video) or a PNG file (PNG, PNG sequence) per kept frame. */
  format: 'rgba' | 'png';
}

/** One kept frame's picture. */
export interface Picture {
  /** The frame's index in the render, 0-based. */
  index: number;
  bytes: Uint8Array;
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
  const frames = clipFrames(job.scene, job.clip, onFrame);
  for (;;) {
    const next = frames.next();
    if (next.done) return next.value;
    draw(ctx, next.value.frame, { scale: job.scale, images });
    const bytes =
      job.format === 'png'
        ? await canvas.encode('png')
        : ctx.getImageData(0, 0, job.width, job.height).data;
    yield { index: next.value.index, bytes: bytes as Uint8Array };
  }
}
