import type { RGBAPixels } from './RGBAPixels.ts';
import {
  createVideoEncoder,
  type VideoContainer,
  type VideoOptions,
} from './createVideoEncoder.ts';

/** Encodes RGBA frames as an MP4 or WebM file at `fps` (see `createVideoEncoder`). */
export async function encodeVideo(
  container: VideoContainer,
  frames: readonly RGBAPixels[],
  width: number,
  height: number,
  fps: number,
  options: VideoOptions = {},
): Promise<Uint8Array> {
  const encoder = await createVideoEncoder(container, width, height, fps, options);
  try {
    for (const frame of frames) await encoder.addFrame(frame);
    return await encoder.finish();
  } catch (e) {
    await encoder.cancel().catch(() => {});
    throw e;
  }
}
