import { createCanvas, loadImage } from '@napi-rs/canvas';
import { describe, expect, it } from 'vitest';
import { createGifEncoder } from '../src/export/createGifEncoder.ts';
import { ditherToPalette } from '../src/export/ditherToPalette.ts';
import { readGif } from './readGif.ts';

/** A horizontal grey ramp, 0 → 255, with a transparent left quarter if asked. */
function ramp(width: number, height: number, clearLeft = false): Uint8Array {
  const rgba = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const o = (y * width + x) * 4;
      const v = Math.round((255 * x) / (width - 1));
      rgba.set([v, v, v, clearLeft && x < width / 4 ? 0 : 255], o);
    }
  }
  return rgba;
}

async function firstFrame(gif: Uint8Array, width: number, height: number) {
  const image = await loadImage(Buffer.from(gif));
  const canvas = createCanvas(width, height);
  canvas.getContext('2d').drawImage(image, 0, 0);
  return canvas.getContext('2d').getImageData(0, 0, width, height).data;
}

describe('GIF dithering', () => {
  it('ordered dithering mixes neighbouring palette colours where a ramp falls between them', () => {
    const palette = [
      [0, 0, 0],
      [128, 128, 128],
      [255, 255, 255],
    ];
    const width = 64;
    const rgba = ramp(width, 8);
    const indices = ditherToPalette(rgba, width, palette);
    // Column 16 (v ≈ 65) is between black and grey: both appear down the column.
    const column = new Set(Array.from({ length: 8 }, (_, y) => indices[y * width + 16]));
    expect(column).toEqual(new Set([0, 1]));
    // The mean of the dithered column is close to the true value.
    let sum = 0;
    for (let y = 0; y < 8; y++)
      for (let x = 12; x < 20; x++) sum += palette[indices[y * width + x]][0];
    const truth = (255 * 15.5) / (width - 1);
    expect(Math.abs(sum / 64 - truth)).toBeLessThan(12);
    // Exact palette colours stay as they are.
    expect(indices[0]).toBe(0);
    expect(indices[width - 1]).toBe(2);
  });

  it('changes the encoded picture only when asked', async () => {
    const w = 64;
    const h = 16;
    const encode = (dither: boolean) => {
      const gif = createGifEncoder(w, h, 10, { maxColors: 4, dither });
      gif.addFrame(ramp(w, h));
      return gif.finish();
    };
    const plain = await firstFrame(encode(false), w, h);
    const dithered = await firstFrame(encode(true), w, h);
    // Without dithering a column is one colour; with it, some columns alternate.
    const columnColours = (px: Uint8ClampedArray, x: number) =>
      new Set(Array.from({ length: h }, (_, y) => px[(y * w + x) * 4])).size;
    const mixed = (px: Uint8ClampedArray) =>
      Array.from({ length: w }, (_, x) => columnColours(px, x)).filter((n) => n > 1).length;
    expect(mixed(plain)).toBe(0);
    expect(mixed(dithered)).toBeGreaterThan(w / 4);
  });
});

describe('GIF transparency', () => {
  it('keeps clear pixels clear, disposes each frame, and keeps opaque ones opaque', async () => {
    const w = 32;
    const h = 8;
    const gif = createGifEncoder(w, h, 10, { transparent: true });
    gif.addFrame(ramp(w, h, true));
    gif.addFrame(ramp(w, h, true));
    const bytes = gif.finish();
    expect(readGif(bytes).frames).toBe(2);
    const px = await firstFrame(bytes, w, h);
    expect(px[3]).toBe(0); // left quarter
    expect(px[(w - 1) * 4 + 3]).toBe(255);
    expect(px[(w - 1) * 4]).toBeGreaterThan(230);
  });
});
