import type { SketchStroke } from './designDraft.ts';

/**
 * Drawing the velocity-field canvas of the designer: the unit disk of the particle's
 * local frame, its direction of travel pointing up, an arrow per grid node inside
 * the disk over the strokes sketched so far (faint), the sketch stroke in progress
 * and the brush outline under the pointer.
 */

export interface FieldView {
  /** CSS px of the square canvas. */
  size: number;
  dpr: number;
  /** A thumbnail: the disk fills the square, without guides or the travel marker. */
  compact?: boolean;
}

/** Where local (x, y) lands on the canvas, CSS px: local +y (travel) is up on screen. */
export function toCanvas(v: FieldView, x: number, y: number): [number, number] {
  const r = diskRadius(v);
  return [v.size / 2 + x * r, v.size / 2 - y * r];
}

/** The inverse of toCanvas. */
export function toLocal(v: FieldView, px: number, py: number): [number, number] {
  const r = diskRadius(v);
  return [(px - v.size / 2) / r, -(py - v.size / 2) / r];
}

/** The disk's radius in CSS px: a margin is left for the travel marker. */
export function diskRadius(v: FieldView): number {
  return (v.size / 2) * (v.compact ? 0.94 : 0.88);
}

export interface FieldDrawing {
  field: ArrayLike<number>;
  n: number;
  /** The particle's colour: the sketch strokes are drawn in it. */
  color: string;
  /** Points (local) of the stroke being drawn, or null. */
  trail: [number, number][] | null;
  /** The finished strokes of this key-frame's sketch, drawn faintly under the arrows. */
  strokes?: readonly SketchStroke[];
  erasing: boolean;
  /** The brush under the pointer: centre (local) and radius (local), or null. */
  brush: { x: number; y: number; radius: number } | null;
}

const ARROW = '#1e293b';
/** The sketched strokes are a faint trace: the arrows (the field the particle carries) stay on top. */
const SKETCH_ALPHA = 0.22;

export function drawDesignField(
  ctx: CanvasRenderingContext2D,
  v: FieldView,
  d: FieldDrawing,
): void {
  const { size, dpr } = v;
  const r = diskRadius(v);
  const c = size / 2;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, size, size);

  // The disk, lifted off the panel like the scene off the pasteboard.
  ctx.save();
  ctx.shadowColor = 'rgba(15, 23, 42, 0.18)';
  ctx.shadowBlur = v.compact ? 2 : 10;
  ctx.shadowOffsetY = 1;
  ctx.fillStyle = '#ffffff';
  ctx.beginPath();
  ctx.arc(c, c, r, 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();

  if (v.compact) {
    drawArrows(ctx, v, d);
    return;
  }

  // Quiet guides: axes and the half-radius ring.
  ctx.strokeStyle = '#e2e4ea';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(c - r, c);
  ctx.lineTo(c + r, c);
  ctx.moveTo(c, c - r);
  ctx.lineTo(c, c + r);
  ctx.stroke();
  ctx.setLineDash([3, 4]);
  ctx.beginPath();
  ctx.arc(c, c, r / 2, 0, 2 * Math.PI);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = '#b9bcc6';
  ctx.beginPath();
  ctx.arc(c, c, r, 0, 2 * Math.PI);
  ctx.stroke();

  if (d.strokes && d.strokes.length > 0) drawSketch(ctx, v, d.color, d.strokes);

  // The direction of travel: a chevron over the top of the disk.
  ctx.fillStyle = '#8a8d98';
  ctx.beginPath();
  ctx.moveTo(c, c - r - 12);
  ctx.lineTo(c - 7, c - r - 3);
  ctx.lineTo(c + 7, c - r - 3);
  ctx.closePath();
  ctx.fill();

  drawArrows(ctx, v, d);

  if (d.trail && d.trail.length > 1) {
    ctx.strokeStyle = d.erasing ? 'rgba(100, 116, 139, 0.45)' : d.color;
    ctx.globalAlpha = d.erasing ? 1 : 0.55;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.lineWidth = d.erasing ? 2 * (d.brush?.radius ?? 0.1) * r : 4;
    ctx.beginPath();
    d.trail.forEach(([x, y], i) => {
      const [px, py] = toCanvas(v, x, y);
      if (i === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    });
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  if (d.brush) {
    const [bx, by] = toCanvas(v, d.brush.x, d.brush.y);
    ctx.strokeStyle = d.erasing ? '#64748b' : d.color;
    ctx.lineWidth = 1.25;
    ctx.setLineDash(d.erasing ? [4, 3] : []);
    ctx.beginPath();
    ctx.arc(bx, by, d.brush.radius * r, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

/**
 * The sketch as it was drawn: each stroke as a soft band of the particle's colour,
 * erase strokes cutting through what came before, clipped to the disk. Drawn on a
 * layer of its own so an erase cuts the sketch and not the disk.
 */
function drawSketch(
  ctx: CanvasRenderingContext2D,
  v: FieldView,
  color: string,
  strokes: readonly SketchStroke[],
): void {
  const w = Math.max(1, Math.round(v.size * v.dpr));
  const layer = sketchLayer(w);
  const g = layer.getContext('2d');
  if (!g) return;
  const r = diskRadius(v);
  g.setTransform(v.dpr, 0, 0, v.dpr, 0, 0);
  g.clearRect(0, 0, v.size, v.size);
  g.lineCap = 'round';
  g.lineJoin = 'round';
  g.strokeStyle = color;
  for (const s of strokes) {
    if (s.points.length === 0) continue;
    g.globalCompositeOperation = s.erase ? 'destination-out' : 'source-over';
    // A sketch stroke as wide as the brush's core; an erase as wide as the brush.
    g.lineWidth = Math.max(3, (s.erase ? 2 : 0.6) * s.radius * r);
    g.beginPath();
    s.points.forEach(([x, y], i) => {
      const [px, py] = toCanvas(v, x, y);
      if (i === 0) g.moveTo(px, py);
      else g.lineTo(px, py);
    });
    // A dab (one point) still leaves a round mark.
    if (s.points.length === 1) g.lineTo(...toCanvas(v, s.points[0][0] + 1e-3, s.points[0][1]));
    g.stroke();
  }
  g.globalCompositeOperation = 'source-over';
  ctx.save();
  ctx.beginPath();
  ctx.arc(v.size / 2, v.size / 2, r, 0, 2 * Math.PI);
  ctx.clip();
  ctx.globalAlpha = SKETCH_ALPHA;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.drawImage(layer, 0, 0);
  ctx.restore();
}

let layerCanvas: HTMLCanvasElement | null = null;

/** One scratch canvas for the sketch layer, resized as needed. */
function sketchLayer(size: number): HTMLCanvasElement {
  layerCanvas ??= document.createElement('canvas');
  if (layerCanvas.width !== size) layerCanvas.width = size;
  if (layerCanvas.height !== size) layerCanvas.height = size;
  return layerCanvas;
}

/** An arrow per node inside the disk, its length ∝ |v| (the strongest spans 0.9 of a cell). */
function drawArrows(ctx: CanvasRenderingContext2D, v: FieldView, d: FieldDrawing): void {
  const { field, n } = d;
  const r = diskRadius(v);
  const cell = (2 * r) / (n - 1);
  // Lengths relative to the strongest arrow, so a gentle design reads as clearly as a strong one.
  let strongest = 0;
  for (let k = 0; k < field.length; k += 2)
    strongest = Math.max(strongest, Math.hypot(field[k], field[k + 1]));
  const unit = strongest > 0.02 ? 1 / strongest : 1;
  ctx.strokeStyle = ARROW;
  ctx.fillStyle = ARROW;
  ctx.lineWidth = v.compact ? 1 : 1.2;
  ctx.lineCap = 'round';
  for (let j = 0; j < n; j++) {
    const y = -1 + (2 * j) / (n - 1);
    for (let i = 0; i < n; i++) {
      const x = -1 + (2 * i) / (n - 1);
      if (x * x + y * y > 1) continue;
      const k = 2 * (j * n + i);
      const vx = field[k];
      const vy = field[k + 1];
      const m = Math.hypot(vx, vy);
      const [px, py] = toCanvas(v, x, y);
      if (m * unit < 0.02) {
        if (v.compact) continue;
        ctx.globalAlpha = 0.25;
        ctx.fillRect(px - 0.75, py - 0.75, 1.5, 1.5);
        continue;
      }
      const rel = m * unit;
      const len = rel * 0.9 * cell;
      // Screen y is down; local y is up.
      const ux = vx / m;
      const uy = -vy / m;
      const tx = px + ux * len;
      const ty = py + uy * len;
      ctx.globalAlpha = 0.3 + 0.7 * rel;
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.lineTo(tx, ty);
      ctx.stroke();
      const head = Math.min(4, 0.45 * len);
      ctx.beginPath();
      ctx.moveTo(tx, ty);
      ctx.lineTo(tx - ux * head - uy * head * 0.6, ty - uy * head + ux * head * 0.6);
      ctx.lineTo(tx - ux * head + uy * head * 0.6, ty - uy * head - ux * head * 0.6);
      ctx.closePath();
      ctx.fill();
    }
  }
  ctx.globalAlpha = 1;
}
