import type { GifPalette } from 'gifenc';
import type { RGBAPixels } from './RGBAPixels.ts';

/** The 8×8 Bayer threshold matrix, 0..63. */
const BAYER_8 = (() => {
  const m = new Uint8Array(64);
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) {
      // Bit-reversed interleave of x and x^y: the standard recursive construction.
      let v = 0;
      const xy = x ^ y;
      for (let bit = 0; bit < 3; bit++) {
        v = (v << 2) | (((xy >> bit) & 1) << 1) | ((x >> bit) & 1);
      }
      m[y * 8 + x] = v;
    }
  }
  return m;
})();

/**
 * Maps RGBA pixels to palette indices with ordered (Bayer 8×8) dithering. Ordered,
 * not error diffusion, because in an animation diffusion's pattern changes with
 * every pixel that moves, so still areas shimmer and compress badly; a fixed
 * threshold pattern stays put where the picture does. Pixels with alpha under 128
 * go to `transparentIndex` when it is ≥ 0.
 *
 * The dither spread is about half the spacing of a uniform palette of this size,
 * enough to break up banding in gradients without speckling flat colours. Nearest
 * colours are cached per 5-6-5 bit colour, so the search runs once per colour.
 */
export function ditherToPalette(
  rgba: RGBAPixels,
  width: number,
  palette: GifPalette,
  transparentIndex = -1,
): Uint8Array {
  const n = rgba.length >> 2;
  const out = new Uint8Array(n);
  const spread = 128 / Math.cbrt(Math.max(2, palette.length));
  const cache = new Int16Array(65536).fill(-1);
  for (let p = 0; p < n; p++) {
    const o = p * 4;
    if (transparentIndex >= 0 && rgba[o + 3] < 128) {
      out[p] = transparentIndex;
      continue;
    }
    const x = p % width;
    const y = (p / width) | 0;
    const t = (BAYER_8[(y & 7) * 8 + (x & 7)] / 64 - 0.5) * spread;
    const r = clamp(rgba[o] + t);
    const g = clamp(rgba[o + 1] + t);
    const b = clamp(rgba[o + 2] + t);
    const key = ((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3);
    let index = cache[key];
    if (index < 0) {
      index = nearest(palette, r, g, b, transparentIndex);
      cache[key] = index;
    }
    out[p] = index;
  }
  return out;
}

function nearest(palette: GifPalette, r: number, g: number, b: number, skip: number): number {
  let best = 0;
  let bestD = Infinity;
  for (let i = 0; i < palette.length; i++) {
    if (i === skip) continue;
    const c = palette[i];
    const d = (c[0] - r) ** 2 + (c[1] - g) ** 2 + (c[2] - b) ** 2;
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

function clamp(v: number): number {
  return v < 0 ? 0 : v > 255 ? 255 : Math.round(v);
}
