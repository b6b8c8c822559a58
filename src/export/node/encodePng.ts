import { createCanvas } from '@napi-rs/canvas';
import type { RGBAPixels } from '../RGBAPixels.ts';

/** Encodes RGBA pixels as a PNG file (Node only: @napi-rs/canvas). */
export async function encodePng(rgba: RGBAPixels, width: number, height: number): Promise<Buffer> {
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const image = ctx.createImageData(width, height);
  image.data.set(rgba);
  ctx.putImageData(image, 0, 0);
  return canvas.encode('png');
}
