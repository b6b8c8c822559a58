import type { RGBAPixels } from './RGBAPixels.ts';

/**
 * The colour space the video encoder's frames are in, and its files are tagged with:
 * BT.709 (HD video's, and sRGB's primaries), limited range (Y' 16–235, Cb Cr 16–240),
 * as players expect of H.264 and VP9. Converting here rather than in the platform's
 * encoder makes the tag and the numbers agree everywhere: Node's encoder converts RGBA
 * with BT.601's matrix and tags the file as full-range RGB, so players showed white as
 * grey and shifted hues.
 */
export const VIDEO_COLOR_SPACE = {
  primaries: 'bt709',
  transfer: 'bt709',
  matrix: 'bt709',
  fullRange: false,
} as const;

const KR = 0.2126;
const KB = 0.0722;
const KG = 1 - KR - KB;

/**
 * RGBA (opaque; alpha is ignored) of an even-sized frame to planar I420 in
 * VIDEO_COLOR_SPACE: a Y' plane of w·h bytes, then Cb and Cr planes of (w/2)·(h/2),
 * each chroma sample from the mean of its 2×2 pixels.
 */
export function rgbaToI420(
  rgba: RGBAPixels,
  w: number,
  h: number,
  out = new Uint8Array((w * h * 3) / 2),
): Uint8Array {
  if (w % 2 !== 0 || h % 2 !== 0) throw new RangeError(`I420 needs an even size, got ${w}×${h}`);
  const cw = w / 2;
  const uOffset = w * h;
  const vOffset = uOffset + cw * (h / 2);
  // Y' = 16 + 219·L, Cb = 128 + 112·(B − L)/(1 − Kb), Cr = 128 + 112·(R − L)/(1 − Kr), with L
  // the luma of R, G, B in [0, 1].
  const ys = 219 / 255;
  const cbs = 112 / 255 / (1 - KB);
  const crs = 112 / 255 / (1 - KR);
  for (let y = 0; y < h; y += 2) {
    for (let x = 0; x < w; x += 2) {
      let r4 = 0;
      let g4 = 0;
      let b4 = 0;
      for (let dy = 0; dy < 2; dy++) {
        for (let dx = 0; dx < 2; dx++) {
          const p = ((y + dy) * w + x + dx) * 4;
          const r = rgba[p];
          const g = rgba[p + 1];
          const b = rgba[p + 2];
          out[(y + dy) * w + x + dx] = Math.round(16 + ys * (KR * r + KG * g + KB * b));
          r4 += r;
          g4 += g;
          b4 += b;
        }
      }
      const r = r4 / 4;
      const b = b4 / 4;
      const l = KR * r + KG * (g4 / 4) + KB * b;
      const c = (y / 2) * cw + x / 2;
      out[uOffset + c] = Math.round(128 + cbs * (b - l));
      out[vOffset + c] = Math.round(128 + crs * (r - l));
    }
  }
  return out;
}
