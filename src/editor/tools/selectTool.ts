import { findStroke, translateStroke } from '../state/commands.ts';
import { hitStroke } from './hitStroke.ts';
import type { Vec } from './view.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';

/** How far from a line a press still takes it, screen px. */
const HIT_SLOP = 6;
const SELECTION_COLOR = '#2563eb';

type State =
  | { kind: 'idle' }
  | {
      kind: 'moving';
      id: string;
      last: Vec;
      /** The drag so far, exact, and as applied to the document (rounded to 0.01 px). */
      total: Vec;
      applied: Vec;
      key: string;
      moved: boolean;
    };

let gesture = 0;

/**
 * The Draw tool's Select mode: a press on a stroke selects it (its layer becomes
 * the active one) and dragging moves it, live, one undo step per drag; a press on
 * empty canvas deselects. The Draw toolbar then edits the selected stroke's style.
 */
export class SelectTool implements CanvasTool {
  private state: State = { kind: 'idle' };
  private over = false;

  constructor(private readonly ctx: ToolContext) {}

  down(p: ToolPointer): boolean {
    const { store, sim } = this.ctx;
    const hit = hitStroke(sim.frame(), p, HIT_SLOP / this.ctx.zoom());
    if (!hit) {
      store.getState().set({ selectedStrokeId: null });
      return false;
    }
    store.getState().set({ selectedStrokeId: hit.stroke, activeLayerId: hit.layer });
    this.state = {
      kind: 'moving',
      id: hit.stroke,
      last: { x: p.x, y: p.y },
      total: { x: 0, y: 0 },
      applied: { x: 0, y: 0 },
      key: `move-stroke:${hit.stroke}:${++gesture}`,
      moved: false,
    };
    return true;
  }

  move(p: ToolPointer): void {
    const s = this.state;
    if (s.kind !== 'moving') return;
    s.total.x += p.x - s.last.x;
    s.total.y += p.y - s.last.y;
    s.last = { x: p.x, y: p.y };
  }

  /**
   * Applies the drag so far: one merged edit per frame, however many events came,
   * by whole hundredths of a px, so the points land where the pointer went.
   */
  tick(): void {
    const s = this.state;
    if (s.kind !== 'moving') return;
    const x = Math.round(s.total.x * 100) / 100;
    const y = Math.round(s.total.y * 100) / 100;
    if (x === s.applied.x && y === s.applied.y) return;
    const dx = x - s.applied.x;
    const dy = y - s.applied.y;
    s.applied = { x, y };
    s.moved = true;
    this.ctx.store.getState().edit('Move stroke', translateStroke(s.id, dx, dy), s.key);
  }

  up(p: ToolPointer): void {
    this.move(p);
    this.tick();
    this.state = { kind: 'idle' };
  }

  cancel(): void {
    const s = this.state;
    this.state = { kind: 'idle' };
    const { store } = this.ctx;
    if (s.kind === 'moving' && s.moved && store.getState().history.past.at(-1)?.mergeKey === s.key)
      store.getState().undo();
  }

  cursor(p: ToolPointer | null): string {
    if (this.state.kind === 'moving') return 'grabbing';
    return this.over && p ? 'move' : 'default';
  }

  hover(p: ToolPointer | null): void {
    this.over =
      p !== null && hitStroke(this.ctx.sim.frame(), p, HIT_SLOP / this.ctx.zoom()) !== null;
  }

  /**
   * A box round the selected stroke as it is now, with a dot at each end: marks
   * beside the line, not over it, so its colour and width stay in plain view.
   */
  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void {
    const { selectedStrokeId, doc } = this.ctx.store.getState();
    if (selectedStrokeId === null || !findStroke(doc, selectedStrokeId)) return;
    const view = this.ctx.sim
      .frame()
      .layers.flatMap((l) => l.strokes)
      .find((s) => s.id === selectedStrokeId);
    if (!view || view.count === 0) return;
    const { xy, count } = view;
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    let wMax = 0;
    for (let i = 0; i < count; i++) {
      x0 = Math.min(x0, xy[2 * i]);
      y0 = Math.min(y0, xy[2 * i + 1]);
      x1 = Math.max(x1, xy[2 * i]);
      y1 = Math.max(y1, xy[2 * i + 1]);
      wMax = Math.max(wMax, view.width[i]);
    }
    const pad = wMax / 2 + 8 / scale;
    ctx.strokeStyle = SELECTION_COLOR;
    ctx.lineWidth = 1.25 / scale;
    ctx.setLineDash([5 / scale, 3 / scale]);
    ctx.strokeRect(x0 - pad, y0 - pad, x1 - x0 + 2 * pad, y1 - y0 + 2 * pad);
    ctx.setLineDash([]);
    ctx.fillStyle = '#ffffff';
    ctx.lineWidth = 1.5 / scale;
    const ends = view.closed ? [0] : [0, count - 1];
    for (const i of ends) {
      ctx.beginPath();
      ctx.arc(xy[2 * i], xy[2 * i + 1], wMax / 2 + 3 / scale, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
  }
}
