import { createCanvas } from '@napi-rs/canvas';
import { fc, test } from '@fast-check/vitest';
import { describe, expect, it } from 'vitest';
import type { Canvas2D } from '../src/render/Canvas2D.ts';
import { traceInkContour } from '../src/render/traceInkContour.ts';
import { traceInkOutline } from '../src/render/traceInkOutline.ts';

// The one-contour outline must paint what the union of discs and tangent quads
// paints (the reference), translucent strokes included: no holes at inner turns,
// no double coverage where the line crosses itself.

const SIZE = 96;

type Line = { xy: Float64Array; width: Float64Array; closed: boolean };

/** Alpha of each pixel after filling the line's outline black at `opacity`. */
function coverage(line: Line, trace: 'contour' | 'union', opacity = 1): Uint8ClampedArray {
  const canvas = createCanvas(SIZE, SIZE);
  const ctx = canvas.getContext('2d');
  ctx.globalAlpha = opacity;
  ctx.fillStyle = '#000';
  ctx.beginPath();
  const count = line.width.length;
  const c = ctx as unknown as Canvas2D;
  if (trace === 'union') traceInkOutline(c, line.xy, line.width, count, line.closed);
  else if (!traceInkContour(c, line.xy, line.width, count, line.closed))
    return new Uint8ClampedArray(0);
  ctx.fill('nonzero');
  const rgba = ctx.getImageData(0, 0, SIZE, SIZE).data;
  const alpha = new Uint8ClampedArray(SIZE * SIZE);
  for (let i = 0; i < alpha.length; i++) alpha[i] = rgba[4 * i + 3];
  return alpha;
}

/**
 * The contour's alpha over pixel (px, py), measured at 16×16 samples: the shape's
 * own coverage, free of the rasterizer's anti-aliasing where edges cross inside one
 * pixel (Skia's analytic AA can leave such a pixel 3–6 % light though the geometry
 * covers it all).
 */
function supersampled(line: Line, px: number, py: number, opacity: number): number {
  const S = 16;
  const canvas = createCanvas(S, S);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(S, 0, 0, S, -px * S, -py * S);
  ctx.globalAlpha = opacity;
  ctx.fillStyle = '#000';
  ctx.beginPath();
  traceInkContour(ctx as unknown as Canvas2D, line.xy, line.width, line.width.length, line.closed);
  ctx.fill('nonzero');
  const rgba = ctx.getImageData(0, 0, S, S).data;
  let sum = 0;
  for (let i = 0; i < S * S; i++) sum += rgba[4 * i + 3];
  return sum / (S * S);
}

/** Pixels whose alpha differs by more than `tolerance` (anti-aliasing of joins differs a little). */
function differing(a: Uint8ClampedArray, b: Uint8ClampedArray, tolerance: number): number {
  let n = 0;
  for (let i = 0; i < a.length; i++) if (Math.abs(a[i] - b[i]) > tolerance) n++;
  return n;
}

function line(points: [number, number][], widths: number[], closed = false): Line {
  return { xy: Float64Array.from(points.flat()), width: Float64Array.from(widths), closed };
}

describe('traceInkContour', () => {
  it('paints a tapered line as the union does', () => {
    const l = line(
      [
        [10, 50],
        [30, 40],
        [50, 50],
        [70, 60],
        [86, 50],
      ],
      [2, 6, 10, 6, 2],
    );
    const contour = coverage(l, 'contour');
    expect(contour.reduce((s, a) => s + a, 0)).toBeGreaterThan(255 * 300);
    expect(differing(contour, coverage(l, 'union'), 64)).toBeLessThanOrEqual(4);
  });

  it('has no hole at a hairpin turn, and a translucent crossing is painted once', () => {
    // Out and back with a loop: the inner side of the hairpin and the crossing.
    const l = line(
      [
        [10, 40],
        [50, 40],
        [80, 45],
        [50, 50],
        [40, 30],
        [45, 80],
      ],
      [8, 10, 12, 10, 8, 6],
    );
    for (const opacity of [1, 0.5]) {
      const contour = coverage(l, 'contour', opacity);
      expect(differing(contour, coverage(l, 'union', opacity), 64)).toBeLessThanOrEqual(6);
    }
  });

  it('paints a closed line as a ring, its inside left empty', () => {
    const points: [number, number][] = [];
    for (let i = 0; i < 24; i++) {
      const a = (i / 24) * 2 * Math.PI;
      points.push([48 + 30 * Math.cos(a), 48 + 30 * Math.sin(a)]);
    }
    const l = line(
      points,
      points.map((_, i) => 4 + 2 * Math.sin(i)),
      true,
    );
    const contour = coverage(l, 'contour');
    expect(contour[48 * SIZE + 48]).toBe(0);
    expect(contour[48 * SIZE + 78]).toBe(255);
    expect(differing(contour, coverage(l, 'union'), 64)).toBeLessThanOrEqual(6);
  });

  it('declines a segment whose disc holds its neighbour, for the union to draw', () => {
    const l = line(
      [
        [40, 40],
        [42, 40],
      ],
      [20, 2],
    );
    const canvas = createCanvas(8, 8);
    const ctx = canvas.getContext('2d') as unknown as Canvas2D;
    expect(traceInkContour(ctx, l.xy, l.width, 2, false)).toBe(false);
  });

  // Random wiggly lines at the resampler's spacing (about 6 px), any turns, widths
  // changing smoothly as pen pressure does, translucent or not.
  const lineArb = fc
    .record({
      n: fc.integer({ min: 2, max: 24 }),
      turns: fc.array(fc.double({ min: -2.6, max: 2.6, noNaN: true }), {
        minLength: 24,
        maxLength: 24,
      }),
      widths: fc.array(fc.double({ min: 1, max: 12, noNaN: true }), {
        minLength: 24,
        maxLength: 24,
      }),
      closed: fc.boolean(),
      opacity: fc.constantFrom(1, 0.6),
    })
    .map(({ n, turns, widths, closed, opacity }) => {
      const points: [number, number][] = [[30, 48]];
      let heading = 0;
      for (let i = 1; i < n; i++) {
        heading += turns[i];
        const [x, y] = points[i - 1];
        points.push([x + 6 * Math.cos(heading), y + 6 * Math.sin(heading)]);
      }
      // Neighbouring widths differ by less than the spacing, as sampled pressure does.
      const w = widths.slice(0, n).map((v, i, all) => (i > 0 ? (v + all[i - 1]) / 2 : v));
      return { line: line(points, w, closed), opacity };
    });

  test.prop([lineArb], { numRuns: 150 })('covers what the union covers', ({ line: l, opacity }) => {
    const contour = coverage(l, 'contour', opacity);
    if (contour.length === 0) return; // declined: the union draws it
    const union = coverage(l, 'union', opacity);
    // Never a hole: inside the union (a solid pixel with solid neighbours, away from
    // the edges' anti-aliasing), the contour is solid too — measured supersampled
    // where the 1× raster reads light, so that a crossing of edges is not a hole.
    const solid = 250 * opacity;
    let holes = 0;
    for (let y = 1; y < SIZE - 1; y++) {
      for (let x = 1; x < SIZE - 1; x++) {
        let inside = true;
        for (let dy = -1; dy <= 1 && inside; dy++) {
          for (let dx = -1; dx <= 1; dx++) inside &&= union[(y + dy) * SIZE + x + dx] >= solid;
        }
        if (inside && contour[y * SIZE + x] < solid && supersampled(l, x, y, opacity) < solid)
          holes++;
      }
    }
    expect(holes).toBe(0);
    // Elsewhere they differ only in the anti-aliasing of a few edge pixels.
    expect(differing(contour, union, 96)).toBeLessThanOrEqual(12);
  });
});
