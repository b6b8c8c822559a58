import type { Samples, StrokeState } from './strokeState.ts';

/*
 * A sample's tint state (the tint stage's method is in sim/tint.ts): its colour kept
 * relative to its stroke's own, a mix m, the colour mixed in premultiplied by m
 * (q = m·c), and an opacity factor o. Shown colour = own·(1 − m) + q; shown opacity =
 * own opacity · o. Resampling carries it with the samples.
 */

/** Numbers per sample in `Samples.tint`: q·r, q·g, q·b, m, o. */
export const TINT_STRIDE = 5;

/** Give a stroke's two sample buffers their tint state, neutral: its own colour, opacity 1. */
export function enableTint(st: StrokeState): void {
  for (const s of [st.s, st.spare]) {
    s.tint = new Float64Array(st.capacity * TINT_STRIDE);
    s.recovery = new Float64Array(st.capacity);
    for (let i = 0; i < st.capacity; i++) s.tint[i * TINT_STRIDE + 4] = 1;
  }
}

/** Resampling: copy sample i of `s` to w of `out`. */
export function copyTint(s: Samples, i: number, out: Samples, w: number): void {
  if (!s.tint || !out.tint || !s.recovery || !out.recovery) return;
  for (let c = 0; c < TINT_STRIDE; c++) out.tint[w * TINT_STRIDE + c] = s.tint[i * TINT_STRIDE + c];
  out.recovery[w] = s.recovery[i];
}

/** Resampling: sample w of `out` between samples p and q of `s`, at t. */
export function blendTint(
  s: Samples,
  p: number,
  q: number,
  t: number,
  out: Samples,
  w: number,
): void {
  if (!s.tint || !out.tint || !s.recovery || !out.recovery) return;
  const a = s.tint;
  for (let c = 0; c < TINT_STRIDE; c++) {
    const x = a[p * TINT_STRIDE + c];
    out.tint[w * TINT_STRIDE + c] = x + (a[q * TINT_STRIDE + c] - x) * t;
  }
  out.recovery[w] = s.recovery[p] + (s.recovery[q] - s.recovery[p]) * t;
}
