import type { Tint } from '../format/scene.ts';
import { parseHexColor } from '../math/parseColor.ts';
import { TINT_STRIDE } from '../strokes/sampleTint.ts';

/*
 * A brush's (or particle's) tint, compiled: the stops as channels, and the target
 * (q·r, q·g, q·b, m, o) at a particle's progress along its path. The tint stage's
 * method is in sim/tint.ts.
 */

/** A tint ready for the move stage: its stops as channels. */
export interface CompiledTint {
  at: Float64Array;
  /** Per stop: r·m, g·m, b·m, m (1 with a colour, 0 without), o. */
  stops: Float64Array;
  amount: number;
  recovery: number;
}

export function compileTint(tint: Tint | null | undefined): CompiledTint | null {
  if (!tint || tint.stops.length === 0 || !(tint.amount > 0)) return null;
  const n = tint.stops.length;
  const at = new Float64Array(n);
  const stops = new Float64Array(n * TINT_STRIDE);
  tint.stops.forEach((st, i) => {
    at[i] = st.at;
    const c = st.color === null ? null : parseHexColor(st.color);
    const k = i * TINT_STRIDE;
    if (c) {
      stops[k] = c.r;
      stops[k + 1] = c.g;
      stops[k + 2] = c.b;
      stops[k + 3] = 1;
    }
    stops[k + 4] = st.opacity;
  });
  return { at, stops, amount: tint.amount, recovery: tint.recovery };
}

/** The target (q·r, q·g, q·b, m, o) at progress t, linear between stops, held beyond the ends. */
export function tintAt(ct: CompiledTint, t: number, out: Float64Array, o: number): void {
  const { at, stops } = ct;
  const n = at.length;
  let k = 0;
  while (k < n - 1 && at[k + 1] <= t) k++;
  const a = k * TINT_STRIDE;
  if (k === n - 1 || t <= at[k]) {
    for (let c = 0; c < TINT_STRIDE; c++) out[o + c] = stops[a + c];
    return;
  }
  const span = at[k + 1] - at[k];
  const u = span > 0 ? (t - at[k]) / span : 1;
  const b = a + TINT_STRIDE;
  for (let c = 0; c < TINT_STRIDE; c++)
    out[o + c] = stops[a + c] + (stops[b + c] - stops[a + c]) * u;
}
