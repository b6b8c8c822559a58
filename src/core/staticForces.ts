import type { StaticForce } from './scene.ts';
import type { Vec } from './fields.ts';

/**
 * Static forces (a v1 extension): velocity fields that neither travel nor change,
 * added in the influence stage to what the layer's flow particles give, so they
 * compose by summing (p′ = p + t_g·(v_particles + v_forces)). With s the force's
 * strength (px per unit time) and R its reach (`size`):
 *
 * - gravity: s·d everywhere, d the unit direction;
 * - steady wind: s·(1 − δ/R)·t within R of its path, δ the distance to the path
 *   and t the path's unit tangent at the nearest point;
 * - attractor / repeller: s·(1 − δ/R) toward / away from its point within R, δ the
 *   distance to it, eased to zero inside R/10 so samples settle at the point rather
 *   than jitter across it.
 *
 * Points and paths move with the layer's motion offset, as brush paths do.
 */
export interface CompiledForce {
  id: string;
  kind: StaticForce['kind'];
  strength: number;
  /** Gravity's unit direction. */
  dx: number;
  dy: number;
  /** The path as [x0, y0, x1, y1, …] (an attractor's point alone). */
  path: Float64Array;
  size: number;
  /** Bounding box of the reach, before the offset (wind, attractor, repeller). */
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export function compileForces(forces: readonly StaticForce[] | undefined): CompiledForce[] {
  return (forces ?? []).map((f) => {
    const len = Math.sqrt(f.direction[0] ** 2 + f.direction[1] ** 2) || 1;
    const points = f.kind === 'wind' ? f.path : f.path.slice(0, 1);
    const path = Float64Array.from(points.flat());
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let i = 0; i < path.length; i += 2) {
      minX = Math.min(minX, path[i] - f.size);
      maxX = Math.max(maxX, path[i] + f.size);
      minY = Math.min(minY, path[i + 1] - f.size);
      maxY = Math.max(maxY, path[i + 1] + f.size);
    }
    return {
      id: f.id,
      kind: f.kind,
      strength: f.strength,
      dx: f.direction[0] / len,
      dy: f.direction[1] / len,
      path,
      size: f.size,
      minX,
      minY,
      maxX,
      maxY,
    };
  });
}

/** Adds the forces' velocity at (x, y) to `out`; (ox, oy) is the layer's motion offset. */
export function addForceVelocity(
  forces: readonly CompiledForce[],
  x: number,
  y: number,
  ox: number,
  oy: number,
  out: Vec,
): void {
  for (const f of forces) {
    if (f.kind === 'gravity') {
      out.x += f.strength * f.dx;
      out.y += f.strength * f.dy;
      continue;
    }
    // In the force's own coordinates (before the layer's offset).
    const px = x - ox;
    const py = y - oy;
    if (px < f.minX || px > f.maxX || py < f.minY || py > f.maxY) continue;
    if (f.kind === 'wind') addWind(f, px, py, out);
    else addPoint(f, px, py, out);
  }
}

function addWind(f: CompiledForce, px: number, py: number, out: Vec): void {
  const p = f.path;
  let best = f.size * f.size;
  let tx = 0;
  let ty = 0;
  for (let i = 0; i + 3 < p.length; i += 2) {
    const ax = p[i];
    const ay = p[i + 1];
    const dx = p[i + 2] - ax;
    const dy = p[i + 3] - ay;
    const len2 = dx * dx + dy * dy;
    if (len2 === 0) continue;
    const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
    const ex = ax + t * dx - px;
    const ey = ay + t * dy - py;
    const d2 = ex * ex + ey * ey;
    if (d2 < best) {
      best = d2;
      const len = Math.sqrt(len2);
      tx = dx / len;
      ty = dy / len;
    }
  }
  if (tx === 0 && ty === 0) return;
  const fall = 1 - Math.sqrt(best) / f.size;
  out.x += f.strength * fall * tx;
  out.y += f.strength * fall * ty;
}

function addPoint(f: CompiledForce, px: number, py: number, out: Vec): void {
  const ex = f.path[0] - px;
  const ey = f.path[1] - py;
  const d = Math.sqrt(ex * ex + ey * ey);
  if (!(d < f.size) || d === 0) return;
  const ease = Math.min(1, d / (0.1 * f.size));
  const sign = f.kind === 'attractor' ? 1 : -1;
  const k = (sign * f.strength * (1 - d / f.size) * ease) / d;
  out.x += k * ex;
  out.y += k * ey;
}
