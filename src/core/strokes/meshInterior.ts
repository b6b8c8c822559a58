import { length } from '../math/length.ts';

/** The lattice's pitch to begin with, as a multiple of the outline's sample spacing. */
export const INTERIOR_PITCH = 1.5;

/**
 * Interior vertices for a filled stroke's mesh: the points of a triangular lattice
 * of pitch h that lie inside the outline (even–odd rule) and at least h/2 from it,
 * so that together with the outline samples a Delaunay triangulation has no slivers
 * along the edge. The pitch is INTERIOR_PITCH × the outline's spacing (the outline is
 * sampled finer, at 6 px, because it is drawn), grown until at most `room` points fit.
 * Returns [x, y, …] of the points, in rows from the top (a deterministic order).
 */
export function meshInterior(
  outline: Float64Array,
  n: number,
  spacing: number,
  room: number,
): Float64Array {
  if (n < 3 || room <= 0) return new Float64Array(0);
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    x0 = Math.min(x0, outline[i * 2]);
    x1 = Math.max(x1, outline[i * 2]);
    y0 = Math.min(y0, outline[i * 2 + 1]);
    y1 = Math.max(y1, outline[i * 2 + 1]);
  }
  const area = Math.abs(signedArea(outline, n));
  let h = INTERIOR_PITCH * spacing;
  // A lattice cell of pitch h holds (√3/2)·h² of area: grow h until the points fit.
  const needed = area / ((Math.sqrt(3) / 2) * h * h);
  if (needed > room) h *= Math.sqrt(needed / room) * 1.05;
  if (!(h > 0) || !Number.isFinite(h)) return new Float64Array(0);
  for (let tries = 0; tries < 8; tries++) {
    const pts = lattice(outline, n, h, x0, y0, x1, y1, room);
    if (pts) return pts;
    h *= 1.2;
  }
  return new Float64Array(0);
}

function lattice(
  outline: Float64Array,
  n: number,
  h: number,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  room: number,
): Float64Array | null {
  const out: number[] = [];
  const rowStep = (h * Math.sqrt(3)) / 2;
  const minGap = h / 2;
  let row = 0;
  for (let y = y0 + rowStep / 2; y < y1; y += rowStep, row++) {
    const shift = row % 2 === 0 ? 0 : h / 2;
    for (let x = x0 + h / 2 + shift; x < x1; x += h) {
      if (!inside(outline, n, x, y)) continue;
      if (distanceToOutline(outline, n, x, y) < minGap) continue;
      if (out.length / 2 >= room) return null;
      out.push(x, y);
    }
  }
  return Float64Array.from(out);
}

/** The polygon's signed area (shoelace formula). */
export function signedArea(xy: Float64Array, n: number): number {
  let a = 0;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    a += xy[i * 2] * xy[j * 2 + 1] - xy[j * 2] * xy[i * 2 + 1];
  }
  return a / 2;
}

/** Even–odd point in polygon, by crossings of a ray toward +x. */
function inside(xy: Float64Array, n: number, x: number, y: number): boolean {
  let odd = false;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const yi = xy[i * 2 + 1];
    const yj = xy[j * 2 + 1];
    if (yi > y === yj > y) continue;
    const xc = xy[i * 2] + ((y - yi) / (yj - yi)) * (xy[j * 2] - xy[i * 2]);
    if (x < xc) odd = !odd;
  }
  return odd;
}

function distanceToOutline(xy: Float64Array, n: number, x: number, y: number): number {
  let best = Infinity;
  for (let i = 0; i < n; i++) {
    const j = i + 1 === n ? 0 : i + 1;
    const ax = xy[i * 2];
    const ay = xy[i * 2 + 1];
    const dx = xy[j * 2] - ax;
    const dy = xy[j * 2 + 1] - ay;
    const l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, length(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}
