import { particleKind, type ParticleKind, type ParticleView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { particleColor } from './particleColor.ts';

/** Draws a particle's icon of radius r in its local frame (+y its travel). */
export type ParticleIcon = (ctx: Canvas2D, r: number) => void;

/** Icon radius as a fraction of the particle's range (its `size`). */
const ICON_PER_SIZE = 0.5;
/** Smallest icon radius and line width, in device pixels, so small particles stay visible. */
const MIN_ICON_RADIUS = 5;
const MIN_LINE_WIDTH = 1.5;
/** Opacity follows strength, but never fades out of sight nor exceeds 1. */
const MIN_OPACITY = 0.2;

/** The icon of each kind; a particle of a kind not listed gets the custom one. */
export const PARTICLE_ICONS: Readonly<Record<ParticleKind, ParticleIcon>> = {
  wind: drawWindIcon,
  swirl: drawSwirlIcon,
  smoke: drawSmokeIcon,
  custom: drawCustomIcon,
};

/**
 * Draws an icon per flow particle: wind an arrow, swirl a circular arrow turning
 * its way, smoke a rising plume, a custom particle a ring in its colour. Icons are
 * turned so that their "up" is the particle's direction of travel, sized by the
 * particle's size and faded by its strength.
 */
export function drawParticles(
  ctx: Canvas2D,
  particles: readonly ParticleView[],
  scale: number,
  ox = 0,
  oy = 0,
): void {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (const p of particles) {
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) continue;
    const r = Math.max(MIN_ICON_RADIUS / scale, ICON_PER_SIZE * (p.size > 0 ? p.size : 0));
    const strength = Number.isFinite(p.strength) ? Math.abs(p.strength) : 0;
    ctx.globalAlpha = Math.min(1, Math.max(MIN_OPACITY, strength));
    const color = particleColor(p.kind, p.color);
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = Math.max(MIN_LINE_WIDTH / scale, 0.12 * r);
    // Local frame: origin at the particle, +y along its travel (a rotation, so
    // "clockwise" on screen stays clockwise).
    let dx = p.dx;
    let dy = p.dy;
    const len = Math.hypot(dx, dy);
    if (len > 0) {
      dx /= len;
      dy /= len;
    } else {
      dx = 0;
      dy = 1;
    }
    // Icons of kinds that turn are drawn turning clockwise: anticlockwise, the local
    // x is mirrored.
    const mirror = particleKind(p.kind)?.clockwise && !p.clockwise ? -1 : 1;
    ctx.setTransform(
      mirror * scale * dy,
      -mirror * scale * dx,
      scale * dx,
      scale * dy,
      scale * p.x + ox,
      scale * p.y + oy,
    );
    (Object.hasOwn(PARTICLE_ICONS, p.kind) ? PARTICLE_ICONS[p.kind] : drawCustomIcon)(ctx, r);
  }
  ctx.globalAlpha = 1;
  ctx.setTransform(scale, 0, 0, scale, ox, oy);
}

/** An arrow along +y with two shorter streaks beside it. */
function drawWindIcon(ctx: Canvas2D, r: number): void {
  ctx.beginPath();
  ctx.moveTo(0, -r);
  ctx.lineTo(0, r);
  ctx.moveTo(-0.45 * r, 0.5 * r);
  ctx.lineTo(0, r);
  ctx.lineTo(0.45 * r, 0.5 * r);
  ctx.moveTo(-0.6 * r, -0.7 * r);
  ctx.lineTo(-0.6 * r, 0.2 * r);
  ctx.moveTo(0.6 * r, -0.7 * r);
  ctx.lineTo(0.6 * r, 0.2 * r);
  ctx.stroke();
}

/**
 * Three quarters of a circle with an arrowhead at its end, turning clockwise on
 * screen (increasing angle in y-down coordinates).
 */
function drawSwirlIcon(ctx: Canvas2D, r: number): void {
  const rr = 0.75 * r;
  const start = -0.5 * Math.PI;
  const end = start + 1.5 * Math.PI;
  ctx.beginPath();
  ctx.arc(0, 0, rr, start, end, false);
  ctx.stroke();
  // Head at the arc's end, pointing along its tangent (−sin, cos).
  const ex = rr * Math.cos(end);
  const ey = rr * Math.sin(end);
  const tx = -Math.sin(end);
  const ty = Math.cos(end);
  const h = 0.4 * r;
  ctx.beginPath();
  ctx.moveTo(ex + h * tx, ey + h * ty);
  ctx.lineTo(ex - 0.6 * h * ty, ey + 0.6 * h * tx);
  ctx.lineTo(ex + 0.6 * h * ty, ey - 0.6 * h * tx);
  ctx.closePath();
  ctx.fill();
  ctx.beginPath();
  ctx.arc(0, 0, Math.max(0.08 * r, ctx.lineWidth * 0.6), 0, 2 * Math.PI);
  ctx.fill();
}

/** Two wavy strands rising along +y into a puff. */
function drawSmokeIcon(ctx: Canvas2D, r: number): void {
  ctx.beginPath();
  for (const side of [-1, 1]) {
    const steps = 12;
    for (let s = 0; s <= steps; s++) {
      const y = -r + (1.3 * r * s) / steps;
      const x =
        side * 0.25 * r + 0.2 * r * Math.sin((3 * Math.PI * s) / steps + (side > 0 ? 1 : 0));
      if (s === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
  }
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0, 0.6 * r, 0.35 * r, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0, 0, 0.1 * r, 0, 2 * Math.PI);
  ctx.fill();
}

/** A ring with a faint disc and a centre dot. */
function drawCustomIcon(ctx: Canvas2D, r: number): void {
  const alpha = ctx.globalAlpha;
  ctx.globalAlpha = alpha * 0.2;
  ctx.beginPath();
  ctx.arc(0, 0, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.globalAlpha = alpha;
  ctx.beginPath();
  ctx.arc(0, 0, r, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0, 0, 0.15 * r, 0, 2 * Math.PI);
  ctx.fill();
}
