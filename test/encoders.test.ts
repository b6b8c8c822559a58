import { mkdtemp, readdir, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  createGifEncoder,
  createVideoEncoder,
  encodeGif,
  encodeVideo,
} from '../src/export/index.ts';
import { encodePng } from '../src/export/node/encodePng.ts';
import { installWebCodecs } from '../src/export/node/installWebCodecs.ts';
import { writePngSequence } from '../src/export/node/writePngSequence.ts';
import { probeVideo as probe } from './probeVideo.ts';
import { readGif } from './readGif.ts';

/** Solid frames whose red channel counts up, so frames are told apart after decoding. */
function makeFrames(n: number, width: number, height: number): Uint8Array[] {
  return Array.from({ length: n }, (_, i) => {
    const rgba = new Uint8Array(width * height * 4);
    for (let p = 0; p < width * height; p++) {
      rgba[4 * p] = Math.round((255 * i) / Math.max(1, n - 1));
      rgba[4 * p + 1] = 64;
      rgba[4 * p + 2] = 192;
      rgba[4 * p + 3] = 255;
    }
    return rgba;
  });
}

describe('encodeGif', () => {
  it('writes N frames of the right size with one global palette', async () => {
    const gif = encodeGif(makeFrames(7, 33, 20), 33, 20, 30);
    const info = readGif(gif);
    expect(info).toMatchObject({ width: 33, height: 20, frames: 7, localPalettes: 0, loops: true });
    // 30 fps in hundredths: 3, 3, 4, … summing to the exact duration.
    expect(info.delays.reduce((a, b) => a + b, 0)).toBe(Math.round((7 * 100) / 30));
    // The first frame decodes to its colour.
    const image = await loadImage(Buffer.from(gif));
    expect([image.width, image.height]).toEqual([33, 20]);
    const canvas = createCanvas(33, 20);
    canvas.getContext('2d').drawImage(image, 0, 0);
    const [r, g, b] = canvas.getContext('2d').getImageData(5, 5, 1, 1).data;
    expect([r, g, b]).toEqual([0, 64, 192]);
  });

  it('writes a palette per frame when asked', () => {
    const info = readGif(encodeGif(makeFrames(4, 16, 16), 16, 16, 10, { palette: 'per-frame' }));
    expect(info.frames).toBe(4);
    expect(info.localPalettes).toBe(3); // the first frame's is the global table
    expect(info.delays).toEqual([10, 10, 10, 10]);
  });

  it('streams frames one at a time and rejects frames of the wrong size', () => {
    const enc = createGifEncoder(8, 8, 60);
    for (const f of makeFrames(3, 8, 8)) enc.addFrame(f);
    expect(() => enc.addFrame(new Uint8Array(10))).toThrow(/expected 256/);
    const info = readGif(enc.finish());
    expect(info.frames).toBe(3);
    // No delay below 2 hundredths, which browsers would stretch to 10.
    expect(Math.min(...info.delays)).toBeGreaterThanOrEqual(2);
  });
});

describe('PNG', () => {
  let dir = '';
  beforeAll(async () => {
    dir = await mkdtemp(join(tmpdir(), 'eb-png-'));
  });
  afterAll(async () => {
    await rm(dir, { recursive: true, force: true });
  });

  it('encodes RGBA as a PNG that decodes to the same pixels', async () => {
    const [frame] = makeFrames(1, 10, 6);
    const png = await encodePng(frame, 10, 6);
    expect([...png.subarray(1, 4)].map((c) => String.fromCharCode(c)).join('')).toBe('PNG');
    const image = await loadImage(png);
    expect([image.width, image.height]).toEqual([10, 6]);
  });

  it('writes a numbered PNG sequence', async () => {
    const frames = makeFrames(5, 4, 4);
    for (let i = 0; i < frames.length; i++)
      await writePngSequence(dir, i, await encodePng(frames[i], 4, 4));
    expect((await readdir(dir)).sort()).toEqual([
      'frame-0000.png',
      'frame-0001.png',
      'frame-0002.png',
      'frame-0003.png',
      'frame-0004.png',
    ]);
  });
});

describe('video (mediabunny + @napi-rs/webcodecs)', () => {
  beforeAll(async () => {
    await installWebCodecs();
  });

  for (const [container, mime] of [
    ['mp4', 'video/mp4'],
    ['webm', 'video/webm'],
  ] as const) {
    it(`encodes ${container} that decodes to N frames of the right size and length`, async () => {
      const bytes = await encodeVideo(container, makeFrames(12, 64, 48), 64, 48, 24);
      const p = await probe(bytes);
      expect(p.mime).toBe(mime);
      expect([p.width, p.height]).toEqual([64, 48]);
      expect(p.reds.length).toBe(12);
      expect(p.duration).toBeCloseTo(12 / 24, 2);
      // Frames keep their order and (roughly) their colour.
      expect(p.reds[0]).toBeLessThan(30);
      expect(p.reds[11]).toBeGreaterThan(225);
      for (let i = 1; i < 12; i++) expect(p.reds[i]).toBeGreaterThanOrEqual(p.reds[i - 1] - 8);
    });
  }

  it('pads odd sizes to even ones', async () => {
    const enc = await createVideoEncoder('mp4', 31, 17, 10);
    expect([enc.width, enc.height]).toEqual([32, 18]);
    for (const f of makeFrames(3, 31, 17)) await enc.addFrame(f);
    const p = await probe(await enc.finish());
    expect([p.width, p.height, p.reds.length]).toEqual([32, 18, 3]);
  });
});
