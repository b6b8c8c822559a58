import { gifenc } from './gifenc.ts';
import { createGifEncoder, type GifOptions } from './createGifEncoder.ts';
import type { RGBAPixels } from './RGBAPixels.ts';

/** Pixels sampled across all frames to build a global palette. */
const PALETTE_SAMPLE_PIXELS = 1 << 20;

/**
 * Encodes RGBA frames as an animated GIF at `fps` (GIF stores delays in
 * hundredths of a second, so rates above 50 fps play at 50). The global palette
 * is quantized from pixels sampled evenly across all frames.
 */
export function encodeGif(
  frames: readonly RGBAPixels[],
  width: number,
  height: number,
  fps: number,
  options: GifOptions = {},
): Uint8Array {
  if (frames.length === 0) throw new RangeError('a GIF needs at least one frame');
  const globalPalette =
    (options.palette ?? 'global') === 'global'
      ? gifenc.quantize(samplePixels(frames, width * height), options.maxColors ?? 256)
      : undefined;
  const encoder = createGifEncoder(width, height, fps, { ...options, globalPalette });
  for (const frame of frames) encoder.addFrame(frame);
  return encoder.finish();
}

/** Every k-th pixel of every frame, k chosen so the sample stays near PALETTE_SAMPLE_PIXELS. */
function samplePixels(frames: readonly RGBAPixels[], pixelsPerFrame: number): Uint8Array {
  const stride = Math.max(1, Math.floor((frames.length * pixelsPerFrame) / PALETTE_SAMPLE_PIXELS));
  if (stride === 1 && frames.length === 1)
    return new Uint8Array(frames[0].buffer, frames[0].byteOffset, frames[0].length);
  const perFrame = Math.ceil(pixelsPerFrame / stride);
  const out = new Uint8Array(frames.length * perFrame * 4);
  let o = 0;
  frames.forEach((frame, f) => {
    // Offset the start per frame so a stride that divides the width does not
    // sample the same columns in every frame.
    for (let p = f % stride; p < pixelsPerFrame && o < out.length; p += stride) {
      out[o++] = frame[4 * p];
      out[o++] = frame[4 * p + 1];
      out[o++] = frame[4 * p + 2];
      out[o++] = frame[4 * p + 3];
    }
  });
  return out.subarray(0, o);
}
