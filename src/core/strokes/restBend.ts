/**
 * hᵢ for every sample of a drawn polyline: its distance from its triple's centroid (0 at
 * open ends), the rest value of the bending term (bend.ts applyBend).
 */
export function restBend(xy: Float64Array, n: number, closed: boolean, out: Float64Array): void {
  for (let i = 0; i < n; i++) {
    if (!closed && (i === 0 || i === n - 1)) {
      out[i] = 0;
      continue;
    }
    const a = i === 0 ? n - 1 : i - 1;
    const b = i === n - 1 ? 0 : i + 1;
    const dx = xy[i * 2] - (xy[a * 2] + xy[i * 2] + xy[b * 2]) / 3;
    const dy = xy[i * 2 + 1] - (xy[a * 2 + 1] + xy[i * 2 + 1] + xy[b * 2 + 1]) / 3;
    out[i] = Math.sqrt(dx * dx + dy * dy);
  }
}
