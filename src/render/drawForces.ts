import type { ForceView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { tracePolyline } from './drawBrushes.ts';

/** Each kind of static force has its colour, apart from the particles'. */
export const FORCE_COLORS: Record<ForceView['kind'], string> = {
  gravity: '#0f766e',
  wind: '#0891b2',
  attractor: '#7c3aed',
  repeller: '#db2777',
};

/** Device px. */
const LINE_WIDTH = 2;
const HANDLE_RADIUS = 6;
const GRAVITY_ARROW = 34;

/**
 * Where a force's handle is, in scene px: a wind's path start, an attractor's or
 * repeller's point; gravity, which is everywhere, gets a badge near the scene's
 * top-left corner, one per gravity force of the layer.
 */
export function forceHandle(force: ForceView, gravityIndex: number): [number, number] {
  if (force.kind === 'gravity') return [48 + 72 * gravityIndex, 48];
  return [force.path[0], force.path[1]];
}

/**
 * Draws static forces over the scene as the brushes are drawn: a steady wind as a
 * faint band as wide as its reach along its path, with chevrons the way it blows;
 * an attractor or repeller as its circle of reach with arrows in or out; gravity
 * as a badge with an arrow the way it pulls. Each has a handle; the selected one is
 * drawn bolder.
 */
export function drawForces(
  ctx: Canvas2D,
  forces: readonly ForceView[],
  scale: number,
  selected: string | null,
): void {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  let gravityIndex = 0;
  for (const f of forces) {
    const color = FORCE_COLORS[f.kind];
    const bold = f.id === selected ? 1.6 : 1;
    const [hx, hy] = forceHandle(f, f.kind === 'gravity' ? gravityIndex++ : 0);
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = (bold * LINE_WIDTH) / scale;
    if (f.kind === 'wind') drawWind(ctx, f, scale, bold);
    else if (f.kind === 'gravity') drawArrow(ctx, hx, hy, f.dx, f.dy, GRAVITY_ARROW / scale, scale);
    else drawPoint(ctx, f, scale, bold);
    // The handle: a white ring round a dot.
    ctx.globalAlpha = 1;
    ctx.beginPath();
    ctx.arc(hx, hy, (bold * HANDLE_RADIUS) / scale, 0, 2 * Math.PI);
    ctx.fillStyle = '#ffffff';
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.arc(hx, hy, (0.5 * bold * HANDLE_RADIUS) / scale, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.globalAlpha = 1;
}

function drawWind(ctx: Canvas2D, f: ForceView, scale: number, bold: number): void {
  const p = f.path;
  const n = p.length >> 1;
  if (n < 2) return;
  ctx.globalAlpha = 0.12 * bold;
  ctx.lineWidth = 2 * f.size;
  tracePolyline(ctx, p, n);
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.lineWidth = (bold * LINE_WIDTH) / scale;
  tracePolyline(ctx, p, n);
  ctx.stroke();
  // Chevrons every 60 screen px along the path, the way it blows.
  const every = 60 / scale;
  let next = every / 2;
  let walked = 0;
  for (let i = 0; i + 1 < n; i++) {
    const dx = p[2 * i + 2] - p[2 * i];
    const dy = p[2 * i + 3] - p[2 * i + 1];
    const d = Math.sqrt(dx * dx + dy * dy);
    while (d > 0 && next <= walked + d) {
      const t = (next - walked) / d;
      drawChevron(ctx, p[2 * i] + t * dx, p[2 * i + 1] + t * dy, dx / d, dy / d, 7 / scale);
      next += every;
    }
    walked += d;
  }
}

function drawPoint(ctx: Canvas2D, f: ForceView, scale: number, bold: number): void {
  const [x, y] = [f.path[0], f.path[1]];
  ctx.globalAlpha = 0.08 * bold;
  ctx.beginPath();
  ctx.arc(x, y, f.size, 0, 2 * Math.PI);
  ctx.fill();
  ctx.globalAlpha = 0.7;
  ctx.beginPath();
  ctx.arc(x, y, f.size, 0, 2 * Math.PI);
  ctx.stroke();
  // Four arrows between the rim and the point: inward for an attractor, outward for a repeller.
  const inward = (f.kind === 'attractor') === f.strength >= 0;
  for (let k = 0; k < 4; k++) {
    const a = Math.PI / 4 + (k * Math.PI) / 2;
    const ux = Math.cos(a);
    const uy = Math.sin(a);
    const r0 = inward ? 0.85 * f.size : 0.35 * f.size;
    const r1 = inward ? 0.45 * f.size : 0.75 * f.size;
    const len = Math.abs(r0 - r1);
    drawArrow(
      ctx,
      x + r0 * ux,
      y + r0 * uy,
      (r1 > r0 ? 1 : -1) * ux,
      (r1 > r0 ? 1 : -1) * uy,
      len,
      scale,
    );
  }
  ctx.globalAlpha = 1;
}

/** A shaft from (x, y) along (ux, uy) of `length`, with a head. */
function drawArrow(
  ctx: Canvas2D,
  x: number,
  y: number,
  ux: number,
  uy: number,
  length: number,
  scale: number,
): void {
  const ex = x + ux * length;
  const ey = y + uy * length;
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(ex, ey);
  ctx.stroke();
  const h = Math.min(10 / scale, 0.45 * length);
  ctx.beginPath();
  ctx.moveTo(ex + 0.3 * h * ux, ey + 0.3 * h * uy);
  ctx.lineTo(ex - h * ux - 0.55 * h * uy, ey - h * uy + 0.55 * h * ux);
  ctx.lineTo(ex - h * ux + 0.55 * h * uy, ey - h * uy - 0.55 * h * ux);
  ctx.closePath();
  ctx.fill();
}

function drawChevron(ctx: Canvas2D, x: number, y: number, ux: number, uy: number, s: number): void {
  ctx.beginPath();
  ctx.moveTo(x - s * ux - s * uy, y - s * uy + s * ux);
  ctx.lineTo(x, y);
  ctx.lineTo(x - s * ux + s * uy, y - s * uy - s * ux);
  ctx.stroke();
}
