import { createCanvas } from '@napi-rs/canvas';
import { fc, test } from '@fast-check/vitest';
import { describe, expect, it } from 'vitest';
import type { Frame, StrokeView } from '../src/core/index.ts';
import { draw } from '../src/render/index.ts';
import { simplifyLine } from '../src/render/simplifyLine.ts';

/** The error simplifyLine bounds: sample i's distance from chord a–b, plus half its width error. */
function edgeError(xy: Float64Array, width: Float64Array, a: number, i: number, b: number): number {
  const dx = xy[2 * b] - xy[2 * a];
  const dy = xy[2 * b + 1] - xy[2 * a + 1];
  const px = xy[2 * i] - xy[2 * a];
  const py = xy[2 * i + 1] - xy[2 * a + 1];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, (px * dx + py * dy) / len2)) : 0;
  const w = width[a] + t * (width[b] - width[a]);
  return Math.hypot(px - t * dx, py - t * dy) + Math.abs(width[i] - w) / 2;
}

const line = fc
  .array(
    fc.tuple(
      fc.double({ min: -200, max: 200, noNaN: true }),
      fc.double({ min: -200, max: 200, noNaN: true }),
      fc.double({ min: 0.5, max: 12, noNaN: true }),
    ),
    { minLength: 1, maxLength: 80 },
  )
  .map((pts) => ({
    xy: Float64Array.from(pts.flatMap(([x, y]) => [x, y])),
    width: Float64Array.from(pts.map((p) => p[2])),
  }));

/** A wavy line of `n` samples 6 px apart, as the core resamples them. */
function wave(n: number, amplitude: number, wavelength: number, width = () => 3) {
  const xy = new Float64Array(2 * n);
  const w = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    xy[2 * i] = 6 * i;
    xy[2 * i + 1] = amplitude * Math.sin((2 * Math.PI * 6 * i) / wavelength);
    w[i] = width();
  }
  return { xy, width: w };
}

describe('simplifyLine', () => {
  test.prop([line, fc.double({ min: 0, max: 5, noNaN: true })])(
    'keeps both ends, in order, and every dropped sample within the tolerance of its chord',
    ({ xy, width }, tolerance) => {
      const count = width.length;
      const keep = new Int32Array(count);
      const n = simplifyLine(xy, width, count, tolerance, keep);
      expect(keep[0]).toBe(0);
      expect(keep[n - 1]).toBe(count - 1);
      for (let k = 1; k < n; k++) {
        expect(keep[k]).toBeGreaterThan(keep[k - 1]);
        for (let i = keep[k - 1] + 1; i < keep[k]; i++) {
          expect(edgeError(xy, width, keep[k - 1], i, keep[k])).toBeLessThanOrEqual(
            tolerance + 1e-9,
          );
        }
      }
    },
  );

  it('keeps every sample at tolerance 0, and of a straight line only the ends', () => {
    const { xy, width } = wave(50, 0, 100);
    const keep = new Int32Array(50);
    expect(simplifyLine(xy, width, 50, 0, keep)).toBe(50);
    expect(simplifyLine(xy, width, 50, 0.25, keep)).toBe(2);
    expect([keep[0], keep[1]]).toEqual([0, 49]);
  });

  it('keeps a sample whose width alone differs by more than twice the tolerance', () => {
    const { xy, width } = wave(9, 0, 100);
    width[4] = 3.6;
    const keep = new Int32Array(9);
    expect(simplifyLine(xy, width, 9, 0.25, keep)).toBe(3);
    expect(Array.from(keep.subarray(0, 3))).toEqual([0, 4, 8]);
    width[4] = 3.4;
    expect(simplifyLine(xy, width, 9, 0.25, keep)).toBe(2);
  });

  it('keeps a NaN sample rather than hiding it', () => {
    const { xy, width } = wave(9, 0, 100);
    xy[9] = NaN;
    const keep = new Int32Array(9);
    const n = simplifyLine(xy, width, 9, 0.25, keep);
    expect(Array.from(keep.subarray(0, n))).toContain(4);
  });

  it('leaves out a share of a gently curved line, none of a tight zigzag', () => {
    const gentle = wave(60, 4, 240);
    const keep = new Int32Array(60);
    expect(simplifyLine(gentle.xy, gentle.width, 60, 0.25, keep)).toBeLessThan(30);
    const zigzag = new Float64Array(120);
    for (let i = 0; i < 60; i++) zigzag[2 * i + 1] = i % 2 ? 1 : -1;
    for (let i = 0; i < 60; i++) zigzag[2 * i] = 6 * i;
    expect(simplifyLine(zigzag, gentle.width, 60, 0.25, keep)).toBe(60);
  });
});

describe('draw with a tolerance', () => {
  function frameOf(xy: Float64Array, width: Float64Array): Frame {
    const count = width.length;
    const stroke: StrokeView = {
      id: 's',
      layer: 'l1',
      dynamic: true,
      closed: false,
      count,
      xy,
      width,
      anchored: new Uint8Array(count),
      rigid: new Uint8Array(count),
      color: '#000000',
      opacity: 1,
      fill: null,
      vertices: null,
      texture: null,
      triangles: null,
      tint: null,
    };
    return {
      frame: 0,
      width: 400,
      height: 120,
      background: '#ffffff',
      layers: [
        {
          id: 'l1',
          name: 'L',
          visible: true,
          running: true,
          strokes: [stroke],
          brushes: [],
          forces: [],
          particles: [],
        },
      ],
      velocityAt(_l, _x, _y, out) {
        out.x = 0;
        out.y = 0;
      },
    };
  }

  function render(frame: Frame, tolerance?: number): Uint8ClampedArray {
    const canvas = createCanvas(400, 120);
    const ctx = canvas.getContext('2d');
    draw(ctx as never, frame, tolerance === undefined ? {} : { tolerance });
    return ctx.getImageData(0, 0, 400, 120).data;
  }

  /** Largest difference of a channel between two pictures, and the pixels that differ. */
  function compare(a: Uint8ClampedArray, b: Uint8ClampedArray): { max: number; changed: number } {
    let max = 0;
    let changed = 0;
    for (let i = 0; i < a.length; i += 4) {
      const d = Math.max(
        Math.abs(a[i] - b[i]),
        Math.abs(a[i + 1] - b[i + 1]),
        Math.abs(a[i + 2] - b[i + 2]),
      );
      if (d > 0) changed++;
      max = Math.max(max, d);
    }
    return { max, changed };
  }

  for (const pressure of [false, true]) {
    it(`changes a ${pressure ? 'pressure' : 'uniform'} line by under a quarter pixel's coverage`, () => {
      let k = 0;
      const { xy, width } = wave(60, 14, 90, () => (pressure ? 2 + 2 * Math.sin(k++ / 9) : 3));
      for (let i = 0; i < 60; i++) {
        xy[2 * i] += 20;
        xy[2 * i + 1] += 60;
      }
      const frame = frameOf(xy, width);
      const exact = render(frame);
      expect(compare(exact, render(frame, 0)).changed).toBe(0);
      const { max, changed } = compare(exact, render(frame, 0.25));
      // A fourth of a pixel's coverage is 64 levels; some pixels do change.
      expect(changed).toBeGreaterThan(0);
      expect(max).toBeLessThanOrEqual(72);
    });
  }
});
