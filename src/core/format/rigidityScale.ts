/**
 * The layer's rigidity, as the file holds it and the slider shows it (format version
 * 2), and the strength the rigidity constraint uses (the paper's s, 0..1).
 *
 * Why a scale: a layer's rigidity is applied every frame, so its effect compounds.
 * Measured on a cloth (a flag in one wind, nothing painted, version 1's scale, where
 * the value was s): at s = 0.05 the cloth kept 47 % of its motion, 0.1 30 %, 0.2 16 %,
 * 0.3 10 %, 0.5 5 %, 0.8 1 % (the motion is about 1 / (1 + 20·s) of its motion at 0):
 * half the slider was a still picture and all of the control lay in its first tenth.
 * The value r now maps to s by the rational bias curve
 *   s = r / (K·(1 − r) + r),   K = 20,
 * which runs from s(0) = 0 to s(1) = 1 and makes the motion about 1 − r: r = 0.25 keeps
 * about three quarters of it, 0.5 half, 0.75 a quarter, 1 none. Files of version 1
 * are migrated by the inverse (migrations.ts), so they play as before.
 */

/** The curve's bias: how much of the old scale's range the new scale's middle holds. */
export const RIGIDITY_BIAS = 20;

/** The constraint's strength s for a layer's rigidity r (0..1; out of range clamps, NaN is 0). */
export function rigidityStrength(r: number): number {
  if (!(r > 0)) return 0;
  if (r >= 1) return 1;
  return r / (RIGIDITY_BIAS * (1 - r) + r);
}

/** The rigidity r whose strength is s: the inverse of rigidityStrength (version 1's value → 2's). */
export function rigidityFromStrength(s: number): number {
  if (!(s > 0)) return 0;
  if (s >= 1) return 1;
  return (RIGIDITY_BIAS * s) / (1 + (RIGIDITY_BIAS - 1) * s);
}
