// Not core/index.ts, which brings the scene loader into the render worker.
import { TINT_STRIDE } from '../core/strokes/sampleTint.ts';
import type { StrokeView } from '../core/index.ts';
import { canvasColor } from './canvasColor.ts';
import type { Canvas2D } from './Canvas2D.ts';

/** Mix or opacity change below this (half a level of 8-bit colour) is drawn as none. */
const NEUTRAL = 1 / 512;
/** Most colour stops a gradient gets. */
const MAX_STOPS = 24;
/** Directions tried for the gradient's axis, over half a turn. */
const AXES = 12;
/** Scratch, reused from stroke to stroke: shown colours per sample, sums per bin, one stop. */
let rgbaScratch = new Float64Array(1024);
const binScratch = new Float64Array(MAX_STOPS * 6);
const avg = new Float64Array(4);

/**
 * The paint for a stroke's line or fill (`own` its colour) under the stroke's colour
 * state (frame.ts, `tint`): null when no sample is tinted (draw as usual), else a
 * colour or a linear gradient whose stops carry colour and opacity factor.
 *
 * Canvas 2D paints one path with one paint; two calls abutting would leave
 * anti-aliasing seams, and overlapping ones double translucent ink. So a tinted
 * stroke stays one call, its colours a linear gradient along the direction in
 * which they vary most (the principal axis of the colour channels' least-squares
 * gradients): exact for colour that changes with height, as fire rising, and the
 * mean along that axis otherwise. The line's or fill's own opacity stays in
 * globalAlpha; stops are averaged over samples in up to 16 bins along the axis.
 */
export function tintPaint(ctx: Canvas2D, stroke: StrokeView, own: string): unknown {
  const { tint, xy, count: n } = stroke;
  if (!tint || n === 0) return null;
  let tinted = false;
  for (let i = 0; i < n && !tinted; i++) {
    const k = i * TINT_STRIDE;
    tinted = tint[k + 3] > NEUTRAL || Math.abs(tint[k + 4] - 1) > NEUTRAL;
  }
  if (!tinted) return null;
  const base = canvasColor(ctx, own);
  if (!base) return null;

  // Shown colour and alpha per sample, and their means with the samples' centre.
  if (rgbaScratch.length < n * 4) rgbaScratch = new Float64Array(n * 8);
  const rgba = rgbaScratch;
  const mean = [0, 0, 0, 0];
  let cx = 0;
  let cy = 0;
  for (let i = 0; i < n; i++) {
    const k = i * TINT_STRIDE;
    const m = tint[k + 3];
    rgba[i * 4] = base.r * (1 - m) + tint[k];
    rgba[i * 4 + 1] = base.g * (1 - m) + tint[k + 1];
    rgba[i * 4 + 2] = base.b * (1 - m) + tint[k + 2];
    rgba[i * 4 + 3] = base.a * tint[k + 4];
    for (let c = 0; c < 4; c++) mean[c] += rgba[i * 4 + c] / n;
    cx += xy[i * 2] / n;
    cy += xy[i * 2 + 1] / n;
  }

  // The axis along which binned colours explain the samples best: of 12 directions
  // every 15°, the one whose bins leave the least variance within them.
  const bins = Math.min(MAX_STOPS, n);
  const sum = binScratch.subarray(0, bins * 6); // r, g, b, a, t, count per bin
  let best = { residual: Infinity, dx: 1, dy: 0, t0: 0, t1: 0 };
  for (let k = 0; k < AXES; k++) {
    const dx = Math.cos((k * Math.PI) / AXES);
    const dy = Math.sin((k * Math.PI) / AXES);
    const [t0, t1] = span(xy, n, cx, cy, dx, dy);
    if (!(t1 - t0 > 1e-6)) continue;
    binSamples(xy, rgba, n, cx, cy, dx, dy, t0, t1, sum);
    let residual = 0;
    for (let i = 0; i < n; i++) {
      const b = binOf(xy, i, cx, cy, dx, dy, t0, t1, bins);
      const count = sum[b * 6 + 5];
      for (let c = 0; c < 4; c++) {
        const d = rgba[i * 4 + c] - sum[b * 6 + c] / count;
        residual += d * d;
      }
    }
    if (residual < best.residual - 1e-12) best = { residual, dx, dy, t0, t1 };
  }
  if (best.residual === Infinity) return css(mean, 0);
  const { dx, dy, t0, t1 } = best;

  binSamples(xy, rgba, n, cx, cy, dx, dy, t0, t1, sum);
  const gradient = ctx.createLinearGradient(cx + t0 * dx, cy + t0 * dy, cx + t1 * dx, cy + t1 * dy);
  for (let b = 0; b < bins; b++) {
    const count = sum[b * 6 + 5];
    if (count === 0) continue;
    for (let c = 0; c < 4; c++) avg[c] = sum[b * 6 + c] / count;
    gradient.addColorStop(Math.min(1, Math.max(0, sum[b * 6 + 4] / count)), css(avg, 0));
  }
  return gradient;
}

/** The samples' extent along (dx, dy) from the centre. */
function span(
  xy: ArrayLike<number>,
  n: number,
  cx: number,
  cy: number,
  dx: number,
  dy: number,
): [number, number] {
  let t0 = Infinity;
  let t1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const t = (xy[i * 2] - cx) * dx + (xy[i * 2 + 1] - cy) * dy;
    t0 = Math.min(t0, t);
    t1 = Math.max(t1, t);
  }
  return [t0, t1];
}

function binOf(
  xy: ArrayLike<number>,
  i: number,
  cx: number,
  cy: number,
  dx: number,
  dy: number,
  t0: number,
  t1: number,
  bins: number,
): number {
  const t = ((xy[i * 2] - cx) * dx + (xy[i * 2 + 1] - cy) * dy - t0) / (t1 - t0);
  return Math.min(bins - 1, Math.max(0, Math.floor(t * bins)));
}

/** Sums per bin along the axis: r, g, b, a, the position 0..1, the count. */
function binSamples(
  xy: ArrayLike<number>,
  rgba: Float64Array,
  n: number,
  cx: number,
  cy: number,
  dx: number,
  dy: number,
  t0: number,
  t1: number,
  sum: Float64Array,
): void {
  const bins = sum.length / 6;
  sum.fill(0);
  for (let i = 0; i < n; i++) {
    const b = binOf(xy, i, cx, cy, dx, dy, t0, t1, bins);
    for (let c = 0; c < 4; c++) sum[b * 6 + c] += rgba[i * 4 + c];
    sum[b * 6 + 4] += ((xy[i * 2] - cx) * dx + (xy[i * 2 + 1] - cy) * dy - t0) / (t1 - t0);
    sum[b * 6 + 5]++;
  }
}

function css(v: ArrayLike<number>, o: number): string {
  const ch = (x: number) => Math.round(255 * Math.min(1, Math.max(0, x)));
  const a = Math.min(1, Math.max(0, v[o + 3]));
  return `rgba(${ch(v[o])}, ${ch(v[o + 1])}, ${ch(v[o + 2])}, ${Math.round(a * 1000) / 1000})`;
}
