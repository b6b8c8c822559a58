import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';

export const ANCHOR_COLOR = '#dc2626';
export const RIGID_COLOR = '#16a34a';
/** A mesh's rigid regions are washed over with the rigid colour at this opacity. */
const REGION_ALPHA = 0.3;
/** Dot radius in device pixels: a view aid, so it does not grow with the zoom. */
const DOT_RADIUS = 2.5;

/**
 * Marks constrained samples: rigid ones green, anchored ones red (drawn last, on
 * top); a mesh's painted rigid regions get a green wash over their triangles, so
 * what the paint holds inside a filled shape shows, not only its outline. A run of marked samples is one thick line through them, round at its ends,
 * the look of a row of overlapping dots at a fraction of the raster work; a lone
 * sample is a dot. `alpha` (0..1) fades them all alike; a run drawn as one path
 * does not darken where its segments overlap.
 */
export function drawConstraints(
  ctx: Canvas2D,
  strokes: readonly StrokeView[],
  scale: number,
  alpha = 1,
): void {
  // NaN or out of range: drawn whole rather than not at all.
  const a = Number.isFinite(alpha) ? Math.min(1, Math.max(0, alpha)) : 1;
  ctx.globalAlpha = a * REGION_ALPHA;
  drawRigidRegions(ctx, strokes);
  ctx.globalAlpha = a;
  const r = DOT_RADIUS / scale;
  ctx.lineWidth = 2 * r;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (const [flag, color] of [
    ['rigid', RIGID_COLOR],
    ['anchored', ANCHOR_COLOR],
  ] as const) {
    ctx.strokeStyle = color;
    ctx.beginPath();
    let lone = 0;
    for (const s of strokes) {
      const marks = s[flag];
      for (let i = 0; i < s.count; i++) {
        if (!marks[i]) continue;
        if (i + 1 >= s.count || !marks[i + 1]) {
          lone++;
          continue;
        }
        ctx.moveTo(s.xy[2 * i], s.xy[2 * i + 1]);
        while (i + 1 < s.count && marks[i + 1]) {
          i++;
          ctx.lineTo(s.xy[2 * i], s.xy[2 * i + 1]);
        }
      }
    }
    ctx.stroke();
    if (lone > 0) drawLoneDots(ctx, strokes, flag, color, r);
  }
  ctx.globalAlpha = 1;
}

/** The marked samples with no marked neighbour after them and none before: dots. */
function drawLoneDots(
  ctx: Canvas2D,
  strokes: readonly StrokeView[],
  flag: 'rigid' | 'anchored',
  color: string,
  r: number,
): void {
  ctx.fillStyle = color;
  ctx.beginPath();
  for (const s of strokes) {
    const marks = s[flag];
    for (let i = 0; i < s.count; i++) {
      if (!marks[i] || (i > 0 && marks[i - 1]) || (i + 1 < s.count && marks[i + 1])) continue;
      const x = s.xy[2 * i];
      const y = s.xy[2 * i + 1];
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, 2 * Math.PI);
    }
  }
  ctx.fill();
}

/** The triangles of meshes whose three vertices are all rigid, filled in one path. */
function drawRigidRegions(ctx: Canvas2D, strokes: readonly StrokeView[]): void {
  let any = false;
  for (const s of strokes) {
    const v = s.vertices;
    if (!v || s.rigid.length * 2 !== v.length) continue;
    const t = s.triangles;
    if (!t) continue;
    const rigid = s.rigid;
    for (let k = 0; k + 2 < t.length; k += 3) {
      const a = t[k];
      const b = t[k + 1];
      const c = t[k + 2];
      if (!rigid[a] || !rigid[b] || !rigid[c]) continue;
      if (!any) {
        ctx.fillStyle = RIGID_COLOR;
        ctx.beginPath();
        any = true;
      }
      ctx.moveTo(v[a * 2], v[a * 2 + 1]);
      ctx.lineTo(v[b * 2], v[b * 2 + 1]);
      ctx.lineTo(v[c * 2], v[c * 2 + 1]);
      ctx.closePath();
    }
  }
  if (any) ctx.fill();
}
