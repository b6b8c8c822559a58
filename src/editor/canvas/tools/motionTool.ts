import { findLayer, setMotion } from '../../state/commands.ts';
import type { Vec } from '../view.ts';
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
    const frame = Math.round(((this.now() - s.t0) / 1000) * fps);
    const point: [number, number, number] = [
      frame,
      Math.round((p.x - s.start.x) * 100) / 100,
      Math.round((p.y - s.start.y) * 100) / 100,
    ];
    // Frames must increase: several events within one frame keep the latest.
    if (s.points[s.points.length - 1][0] === frame) s.points[s.points.length - 1] = point;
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
    if (this.state.kind !== 'recording') return;
    const t = this.state.trail;
    ctx.strokeStyle = PATH_COLOR;
    ctx.lineWidth = 2 / scale;
    ctx.setLineDash([6 / scale, 4 / scale]);
    ctx.beginPath();
    ctx.moveTo(t[0].x, t[0].y);
    for (const q of t) ctx.lineTo(q.x, q.y);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = PATH_COLOR;
    ctx.beginPath();
    ctx.arc(t[0].x, t[0].y, 4 / scale, 0, 2 * Math.PI);
    ctx.fill();
  }
}
