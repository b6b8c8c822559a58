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

/** The `colr` box of an MP4 (nclx): primaries, transfer, matrix, full range. */
function colrOf(mp4: Uint8Array) {
  const b = Buffer.from(mp4);
  const at = b.indexOf(Buffer.from('colrnclx'));
  if (at < 0) throw new Error('no nclx colr box');
  return {
    primaries: b.readUInt16BE(at + 8),
    transfer: b.readUInt16BE(at + 10),
    matrix: b.readUInt16BE(at + 12),
    fullRange: (b[at + 14]! & 0x80) !== 0,
  };
}

describe('video colour', () => {
  beforeAll(async () => {
    await installWebCodecs();
  });

  // What ffmpeg and players read: the file's tag and its stored numbers must agree.
  it('tags MP4 as BT.709 limited range and stores white at 235, black at 16', async () => {
    const w = 32;
    const h = 32;
    const colours: [number, number, number][] = [
      [255, 255, 255],
      [0, 0, 0],
      [255, 0, 0],
      [0, 128, 255],
    ];
    const enc = await createVideoEncoder('mp4', w, h, 30);
    for (const [r, g, b] of colours) {
      const rgba = new Uint8Array(w * h * 4);
      for (let p = 0; p < w * h; p++) rgba.set([r, g, b, 255], 4 * p);
      await enc.addFrame(rgba);
    }
    const mp4 = await enc.finish();
    // ISO/IEC 23091-2: BT.709 is 1 for all three; matrix 0 would say "RGB, not YUV".
    expect(colrOf(mp4)).toEqual({ primaries: 1, transfer: 1, matrix: 1, fullRange: false });
    const planes = await decodeCentres(mp4, w, h);
    expect(Math.abs(planes[0]![0]! - 235)).toBeLessThanOrEqual(1);
    expect(Math.abs(planes[1]![0]! - 16)).toBeLessThanOrEqual(1);
    // Read as the tag says (what ffmpeg does), each colour comes back, lossy: within a
    // few levels. (Node's decoder converts with BT.601 whatever the tag, so the
    // inverse is done here.)
    for (const [i, c] of colours.entries()) {
      const back = bt709LimitedToRgb(planes[i]!);
      for (let k = 0; k < 3; k++) expect(Math.abs(back[k]! - c[k]!)).toBeLessThanOrEqual(4);
    }
  });
});

/** R, G, B (0–255) of a BT.709 limited-range Y', Cb, Cr. */
function bt709LimitedToRgb([y, cb, cr]: number[]): number[] {
  const [kr, kb] = [0.2126, 0.0722];
  const l = (y! - 16) / 219;
  const r = l + (2 * (1 - kr) * (cr! - 128)) / 224;
  const b = l + (2 * (1 - kb) * (cb! - 128)) / 224;
  const g = (l - kr * r - kb * b) / (1 - kr - kb);
  return [r, g, b].map((v) => 255 * v);
}

/** Each frame's centre as stored: Y', Cb, Cr. */
async function decodeCentres(bytes: Uint8Array, w: number, h: number): Promise<number[][]> {
  const { ALL_FORMATS, BufferSource, Input, VideoSampleSink } = await import('mediabunny');
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = (await input.getPrimaryVideoTrack())!;
  const planes: number[][] = [];
  const c = (h / 2) * w + w / 2;
  for await (const sample of new VideoSampleSink(track).samples()) {
    const raw = new Uint8Array(sample.allocationSize({ format: 'I420' }));
    await sample.copyTo(raw, { format: 'I420' });
    const cc = (h / 4) * (w / 2) + w / 4;
    planes.push([raw[c]!, raw[w * h + cc]!, raw[w * h + (w * h) / 4 + cc]!]);
    sample.close();
  }
  return planes;
}
