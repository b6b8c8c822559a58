import type { Vec } from './view.ts';

/** Where a loaded image sits on the scene while the user places it (scene px). */
export interface Placement {
  x: number;
  y: number;
  width: number;
  height: number;
}

export type PlacementPart = 'resize' | 'move' | null;

/** The smallest an image may be made by its resize handle, scene px. */
export const MIN_PLACEMENT_SIZE = 8;

/**
 * What part of a placed image is under p: the resize handle at its bottom-right
 * corner, the move handle at its top-left corner or its outline (dragging either
 * moves it), or nothing: the inside is left free for the lasso. `radius` is the
 * grab distance in scene px.
 */
export function placementPart(r: Placement, p: Vec, radius: number): PlacementPart {
  if (Math.hypot(p.x - (r.x + r.width), p.y - (r.y + r.height)) <= radius) return 'resize';
  if (Math.hypot(p.x - r.x, p.y - r.y) <= radius) return 'move';
  const inX = p.x >= r.x - radius && p.x <= r.x + r.width + radius;
  const inY = p.y >= r.y - radius && p.y <= r.y + r.height + radius;
  const nearX = Math.abs(p.x - r.x) <= radius / 2 || Math.abs(p.x - r.x - r.width) <= radius / 2;
  const nearY = Math.abs(p.y - r.y) <= radius / 2 || Math.abs(p.y - r.y - r.height) <= radius / 2;
  return (nearX && inY) || (nearY && inX) ? 'move' : null;
}

/**
 * The placement resized by dragging its bottom-right corner to p, the top-left
 * corner fixed and the aspect kept: the new diagonal is p's projection onto the
 * old one, so the corner follows the pointer smoothly along it.
 */
export function resizePlacement(r: Placement, p: Vec): Placement {
  const d2 = r.width * r.width + r.height * r.height;
  const k = ((p.x - r.x) * r.width + (p.y - r.y) * r.height) / d2;
  const min = MIN_PLACEMENT_SIZE / Math.min(r.width, r.height);
  const s = Math.max(min, Number.isFinite(k) ? k : 1);
  return { x: r.x, y: r.y, width: r.width * s, height: r.height * s };
}

/** Signed area of a closed polygon (shoelace), px². */
export function polygonArea(points: readonly (readonly number[])[]): number {
  let a = 0;
  for (let i = 0; i < points.length; i++) {
    const p = points[i];
    const q = points[(i + 1) % points.length];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}
