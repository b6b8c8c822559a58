import { motionOffset, type Layer } from '../../core/index.ts';
import { findLayer, setMotion } from '../state/commands.ts';
import type { Vec } from './view.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';

const PATH_COLOR = '#7c3aed';

type State =
  | { kind: 'idle' }
  | { kind: 'recording'; start: Vec; t0: number; points: [number, number, number][]; trail: Vec[] };

/**
 * The Motion tool (motion scripting): dragging records the pointer's path in real
 * time as the active layer's motion, [frame, dx, dy] from where the drag began at
 * the scene's fps; released, it replaces the layer's motion (one edit). The layer's
 * strokes and brushes then follow it, looping, while the particles already
 * emitted keep their own way (the torch's trailing fire of the paper's Figure 18).
 * While the tool is active the active layer's recorded path is drawn, from the
 * centre of the layer's drawn strokes, with a marker where the layer is now.
 */
export class MotionTool implements CanvasTool {
  private state: State = { kind: 'idle' };

  constructor(
    private readonly ctx: ToolContext,
    private readonly now: () => number = () => performance.now(),
  ) {}

  down(p: ToolPointer): boolean {
    const { doc, activeLayerId } = this.ctx.store.getState();
    if (activeLayerId === null || !findLayer(doc, activeLayerId)) return false;
    this.state = {
      kind: 'recording',
      start: { x: p.x, y: p.y },
      t0: this.now(),
      points: [[0, 0, 0]],
      trail: [{ x: p.x, y: p.y }],
    };
    return true;
  }

  move(p: ToolPointer): void {
    const s = this.state;
    if (s.kind !== 'recording') return;
    const fps = this.ctx.store.getState().doc.fps;
    const dx = Math.round((p.x - s.start.x) * 100) / 100;
    const dy = Math.round((p.y - s.start.y) * 100) / 100;
    const last = s.points[s.points.length - 1];
    // The press is the path's start, at frame 0: a move away from it in that same
    // frame (a busy page hands the press and the first moves over together) counts
    // for the next frame rather than replacing it. Frames never go back.
    const start = s.points.length === 1;
    if (start && dx === 0 && dy === 0) return;
    const frame = Math.max(start ? 1 : last[0], Math.round(((this.now() - s.t0) / 1000) * fps));
    const point: [number, number, number] = [frame, dx, dy];
    // Frames must increase: several events within one frame keep the latest.
    if (last[0] === frame) s.points[s.points.length - 1] = point;
    else s.points.push(point);
    s.trail.push({ x: p.x, y: p.y });
  }

  up(p: ToolPointer): void {
    this.move(p);
    const s = this.state;
    this.state = { kind: 'idle' };
    if (s.kind !== 'recording' || s.points.length < 2) return;
    const { doc, activeLayerId } = this.ctx.store.getState();
    const layer = activeLayerId === null ? undefined : findLayer(doc, activeLayerId);
    if (!layer) return;
    this.ctx.store
      .getState()
      .edit('Record motion', setMotion(layer.id, s.points, layer.motion?.speed ?? 1));
  }

  cancel(): void {
    this.state = { kind: 'idle' };
  }

  cursor(): string {
    return 'crosshair';
  }

  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void {
    if (this.state.kind === 'recording') {
      const t = this.state.trail;
      drawPath(ctx, scale, t, true);
      return;
    }
    const { doc, activeLayerId } = this.ctx.store.getState();
    const layer = activeLayerId === null ? undefined : findLayer(doc, activeLayerId);
    const motion = layer?.motion;
    if (!layer || !motion || motion.points.length < 2) return;
    const origin = layerCentre(layer as Layer);
    const path = motion.points.map(([, dx, dy]) => ({ x: origin.x + dx, y: origin.y + dy }));
    drawPath(ctx, scale, path, false);
    // Where the layer is in the animation now (the path loops, scaled by its speed).
    const now = { x: 0, y: 0 };
    motionOffset(motion, this.ctx.sim.frameNumber, now);
    ctx.fillStyle = '#fff';
    ctx.strokeStyle = PATH_COLOR;
    ctx.lineWidth = 2 / scale;
    ctx.beginPath();
    ctx.arc(origin.x + now.x, origin.y + now.y, 6 / scale, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
}

/** The recorded (or recording) path: dashed while it is being drawn, solid once it is the layer's. */
function drawPath(
  ctx: CanvasRenderingContext2D,
  scale: number,
  t: Vec[],
  recording: boolean,
): void {
  if (t.length === 0) return;
  ctx.strokeStyle = PATH_COLOR;
  ctx.lineWidth = 2 / scale;
  ctx.lineJoin = 'round';
  ctx.globalAlpha = recording ? 1 : 0.8;
  ctx.setLineDash(recording ? [6 / scale, 4 / scale] : []);
  ctx.beginPath();
  ctx.moveTo(t[0].x, t[0].y);
  for (const q of t) ctx.lineTo(q.x, q.y);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  ctx.fillStyle = PATH_COLOR;
  ctx.beginPath();
  ctx.arc(t[0].x, t[0].y, 4 / scale, 0, 2 * Math.PI);
  ctx.fill();
  const end = t[t.length - 1];
  const prev = t.findLast((q) => Math.hypot(q.x - end.x, q.y - end.y) > 8 / scale);
  if (!recording && prev) {
    // An arrowhead at the end: which way the layer goes.
    const a = Math.atan2(end.y - prev.y, end.x - prev.x);
    const h = 10 / scale;
    ctx.beginPath();
    ctx.moveTo(end.x, end.y);
    ctx.lineTo(end.x - h * Math.cos(a - 0.45), end.y - h * Math.sin(a - 0.45));
    ctx.lineTo(end.x - h * Math.cos(a + 0.45), end.y - h * Math.sin(a + 0.45));
    ctx.closePath();
    ctx.fill();
  }
}

/** The centre of a layer's drawn strokes and brush paths (where its path is drawn from). */
function layerCentre(layer: Layer): Vec {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  const add = (p: readonly number[]) => {
    minX = Math.min(minX, p[0]);
    minY = Math.min(minY, p[1]);
    maxX = Math.max(maxX, p[0]);
    maxY = Math.max(maxY, p[1]);
  };
  for (const s of layer.strokes) for (const p of s.points) add(p);
  for (const b of layer.brushes) for (const p of b.path) add(p);
  if (minX > maxX) return { x: 0, y: 0 };
  return { x: (minX + maxX) / 2, y: (minY + maxY) / 2 };
}
