/**
 * Textures checked on load (issue 15, items 1–2): an image's kind and size come
 * from its header, and a scene with an image that is not one, is cut short, or
 * decodes to more pixels than the limits is refused at the image's JSON path.
 * The hostile images are made here, byte by byte; none is stored in the repository.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { createCanvas } from '@napi-rs/canvas';
import { describe, expect, it } from 'vitest';
import { loadScene, parseSceneText, SCENE_LIMITS } from '../src/core/index.ts';
import { readImageHeader } from '../src/core/load/imageHeader.ts';
import { createGifEncoder } from '../src/export/createGifEncoder.ts';

const url = (bytes: Uint8Array, mime = 'png') =>
  `data:image/${mime};base64,${Buffer.from(bytes).toString('base64')}`;

function canvasImage(kind: 'png' | 'jpeg' | 'webp', width: number, height: number): Uint8Array {
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#7c3aed';
  ctx.fillRect(0, 0, width, height);
  return kind === 'png' ? canvas.encodeSync('png') : canvas.encodeSync(kind, 90);
}

function u32be(n: number): number[] {
  return [(n >>> 24) & 255, (n >>> 16) & 255, (n >>> 8) & 255, n & 255];
}

/** A PNG signature and IHDR claiming width×height, then `body`, then (if `end`) IEND. CRCs are not checked by the header reader. */
function pngHeader(width: number, height: number, body: Uint8Array, end = true): Uint8Array {
  const ascii = (s: string) => [...s].map((c) => c.charCodeAt(0));
  return new Uint8Array([
    0x89,
    ...ascii('PNG\r\n\x1a\n'),
    ...u32be(13),
    ...ascii('IHDR'),
    ...u32be(width),
    ...u32be(height),
    8,
    6,
    0,
    0,
    0,
    0,
    0,
    0,
    0,
    ...body,
    ...(end ? [0, 0, 0, 0, ...ascii('IEND'), 0xae, 0x42, 0x60, 0x82] : []),
  ]);
}

/** Seeded bytes (mulberry32), so a failure replays. */
function randomBytes(n: number, seed: number): Uint8Array {
  const out = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    out[i] = (t ^ (t >>> 14)) & 255;
  }
  return out;
}

/** A scene whose layer 0 has plain strokes 0 and 1 and then one textured stroke per image. */
function sceneWith(images: string[]): unknown {
  const plain = (id: string) => ({
    id,
    points: [
      [10, 10],
      [50, 50],
    ],
  });
  return {
    format: 'energy-brushes-scene',
    version: 1,
    width: 200,
    height: 100,
    layers: [
      {
        id: 'l1',
        strokes: [
          plain('a'),
          plain('b'),
          ...images.map((image, i) => ({
            id: `t${i}`,
            points: [
              [20, 20],
              [80, 20],
              [80, 60],
              [20, 60],
            ],
            closed: true,
            texture: { image, x: 20, y: 20, width: 60, height: 40 },
          })),
        ],
      },
    ],
  };
}

function errorsOf(images: string[]): string[] {
  const r = loadScene(sceneWith(images));
  return r.ok ? [] : r.errors.map((e) => `${e.path}: ${e.message}`);
}

describe('readImageHeader', () => {
  it('reads the kind and size of real PNG, JPEG, WebP and GIF images', () => {
    expect(readImageHeader(url(canvasImage('png', 7, 3)))).toEqual({
      ok: true,
      kind: 'PNG',
      width: 7,
      height: 3,
    });
    expect(readImageHeader(url(canvasImage('jpeg', 9, 4), 'jpeg'))).toEqual({
      ok: true,
      kind: 'JPEG',
      width: 9,
      height: 4,
    });
    expect(readImageHeader(url(canvasImage('webp', 11, 5), 'webp'))).toEqual({
      ok: true,
      kind: 'WebP',
      width: 11,
      height: 5,
    });
    const gif = createGifEncoder(6, 2, 10);
    gif.addFrame(new Uint8Array(6 * 2 * 4).fill(200));
    expect(readImageHeader(url(gif.finish(), 'gif'))).toEqual({
      ok: true,
      kind: 'GIF',
      width: 6,
      height: 2,
    });
  });

  it('finds a JPEG’s frame header after 60 kB of other segments, decoding only what it reads', () => {
    const jpeg = canvasImage('jpeg', 13, 8);
    const app1 = new Uint8Array(4 + 60_000);
    app1.set([0xff, 0xe1, (60_002 >> 8) & 255, 60_002 & 255]);
    const spliced = new Uint8Array([...jpeg.subarray(0, 2), ...app1, ...jpeg.subarray(2)]);
    expect(readImageHeader(url(spliced, 'jpeg'))).toMatchObject({ ok: true, width: 13, height: 8 });
  });

  it('reads the header of a 30000×30000 PNG bomb without decoding its body', () => {
    const bomb = url(pngHeader(30_000, 30_000, randomBytes(1 << 20, 1)));
    const t0 = performance.now();
    expect(readImageHeader(bomb)).toEqual({ ok: true, kind: 'PNG', width: 30_000, height: 30_000 });
    // Decoding 900 Mpx would take seconds; the header takes microseconds (slack for a busy machine).
    expect(performance.now() - t0).toBeLessThan(250);
  });
});

describe('the loader refuses textures that cannot be drawn, at their JSON path', () => {
  const path = 'layers[0].strokes[2].texture.image';
  const real = url(canvasImage('png', 4, 4));
  const hostile: [string, string, RegExp][] = [
    [
      'a 30000×30000 PNG',
      url(pngHeader(30_000, 30_000, randomBytes(4096, 2))),
      /is a 30000×30000 PNG \(900 Mpx decoded\); an image may have at most 16\.8 Mpx/,
    ],
    [
      'a 100000×2000 PNG',
      url(pngHeader(100_000, 2000, randomBytes(64, 3))),
      /is a 100000×2000 PNG/,
    ],
    ['a 20000×1 strip', url(pngHeader(20_000, 1, new Uint8Array(0))), /16384 px on a side/],
    [
      'an IHDR then garbage (no end)',
      url(pngHeader(30_000, 30_000, randomBytes(4096, 4), false)),
      /is a PNG cut short/,
    ],
    [
      'random bytes',
      url(randomBytes(16_384, 5)),
      /is not a PNG, JPEG, GIF or WebP image \(its data starts with the bytes [0-9a-f ]+\)$/,
    ],
    ['an empty payload', 'data:image/png;base64,', /holds no image data/],
    ['text', 'data:image/png;base64,bm90IGFuIGltYWdl', /is not a PNG, JPEG, GIF or WebP image/],
    ['a truncated PNG', url(canvasImage('png', 64, 64).subarray(0, 60)), /is a PNG cut short/],
    [
      'a PNG signature alone',
      url(pngHeader(1, 1, new Uint8Array(0), false).subarray(0, 8)),
      /is a PNG cut short/,
    ],
    [
      'a truncated JPEG',
      url(canvasImage('jpeg', 16, 16).subarray(0, 10), 'jpeg'),
      /is a JPEG cut short/,
    ],
    ['a truncated GIF', url(new TextEncoder().encode('GIF89a\x05\0'), 'gif'), /is a GIF cut short/],
    ['a 0×0 PNG', url(pngHeader(0, 0, new Uint8Array(0))), /has no pixels/],
  ];
  for (const [what, image, message] of hostile) {
    it(`${what}`, () => {
      const errors = errorsOf([image]);
      expect(errors).toHaveLength(1);
      expect(errors[0].startsWith(`${path}: `), errors[0]).toBe(true);
      expect(errors[0]).toMatch(message);
    });
  }

  it('names each bad image of a scene, and passes the good ones', () => {
    const errors = errorsOf([real, url(randomBytes(100, 6)), real, 'data:image/png;base64,']);
    expect(errors.map((e) => e.split(':')[0])).toEqual([
      'layers[0].strokes[3].texture.image',
      'layers[0].strokes[5].texture.image',
    ]);
  });

  it('counts the decoded pixels of the distinct images of a scene against its limit', () => {
    const side = 4096;
    const images = Array.from({ length: 5 }, (_, i) =>
      url(pngHeader(side, side, new Uint8Array([i]))),
    );
    expect(5 * side * side).toBeGreaterThan(SCENE_LIMITS.maxTotalImagePixels);
    expect(errorsOf(images.slice(0, 4))).toEqual([]);
    expect(errorsOf(images)).toEqual([
      "layers: the textures' images hold 83.9 Mpx in all, decoded; at most 67.1 Mpx are allowed",
    ]);
    // Strokes sharing one image share its decoding.
    expect(errorsOf(Array(8).fill(images[0]))).toEqual([]);
  });

  it('still loads the bundled examples and a scene with real images of every kind', () => {
    const dir = new URL('../examples/', import.meta.url);
    const names = readdirSync(dir).filter((f) => f.endsWith('.json'));
    expect(names.length).toBeGreaterThan(0);
    for (const name of names) {
      const r = parseSceneText(readFileSync(new URL(name, dir), 'utf8'));
      expect(r.ok ? 'ok' : r.errors, name).toBe('ok');
    }
    const gif = createGifEncoder(2, 2, 10);
    gif.addFrame(new Uint8Array(16));
    expect(
      errorsOf([
        real,
        url(canvasImage('jpeg', 5, 5), 'jpeg'),
        url(canvasImage('webp', 5, 5), 'webp'),
        url(gif.finish(), 'gif'),
      ]),
    ).toEqual([]);
  });
});
