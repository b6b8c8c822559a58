import type { ParticleKind } from '../../../core/index.ts';
import { particleColor } from '../../../render/index.ts';
import {
  addBrush,
  findBrush,
  freshId,
  newBrush,
  removeBrush,
  translateBrush,
} from '../../state/commands.ts';
import { brushDefaults, newBrushSettings } from '../../ui/brushDefaults.ts';
import { hitBrushHandle } from '../hitBrushHandle.ts';
import { polylineLength, simplifyPoints } from '../simplifyPoints.ts';
import type { Vec } from '../view.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';
import { editInLayer } from './editInLayer.ts';

/** Grab distance of a brush's handle, screen px. */
export const HANDLE_GRAB = 10;
/** Spacing of a sketched brush path's points, screen px: a path, not a drawing. */
const PATH_SPACING = 8;
/** A sketch shorter than this (screen px) is a click on empty canvas: it deselects. */
const CLICK_LENGTH = 10;
/** Dropping a brush this far (screen px) outside the scene deletes it, as outside the canvas. */
export const DELETE_MARGIN = 40;
const DELETE_COLOR = '#dc2626';

type State =
  | { kind: 'idle' }
  | { kind: 'sketching'; points: [number, number][] }
  | {
      kind: 'moving';
      id: string;
      last: Vec;
      /** Movement not yet applied to the document (the next tick applies it). */
      pending: Vec;
      key: string;
      moved: boolean;
      outside: boolean;
    };

let gesture = 0;

/**
 * The Energy brush tool. Pressing on a brush's handle selects it and dragging
 * moves the whole brush, live (each move is an edit merged into one undo step,
 * so the animation follows the brush); dropping it outside the canvas, or well
 * outside the scene, deletes it instead (one undo step that restores it where it
 * was). Pressing elsewhere sketches a new brush of the chosen particle type, added
 * to the active layer and selected on release; a click without a sketch deselects.
 */
export class EnergyBrushTool implements CanvasTool {
  private state: State = { kind: 'idle' };
  private overHandle = false;

  constructor(private readonly ctx: ToolContext) {}

  down(p: ToolPointer): boolean {
    const { store, sim } = this.ctx;
    const hit = hitBrushHandle(sim.frame(), p, HANDLE_GRAB / this.ctx.zoom());
    if (hit !== null) {
      store.getState().set({ selectedBrushId: hit });
      const key = `move:${hit}:${++gesture}`;
      this.state = {
        kind: 'moving',
        id: hit,
        last: { x: p.x, y: p.y },
        pending: { x: 0, y: 0 },
        key,
        moved: false,
        outside: false,
      };
    } else {
      this.state = { kind: 'sketching', points: [[p.x, p.y]] };
    }
    return true;
  }

  move(p: ToolPointer): void {
    const s = this.state;
    if (s.kind === 'sketching') {
      const last = s.points[s.points.length - 1];
      if (Math.hypot(p.x - last[0], p.y - last[1]) * this.ctx.zoom() >= PATH_SPACING) {
        s.points.push([p.x, p.y]);
      }
    } else if (s.kind === 'moving') {
      s.pending.x += p.x - s.last.x;
      s.pending.y += p.y - s.last.y;
      s.last = { x: p.x, y: p.y };
      s.outside = this.isDropOutside(p);
    }
  }

  /** Applies the drag so far: one merged edit per frame, however many events came. */
  tick(): void {
    const s = this.state;
    if (s.kind !== 'moving' || (s.pending.x === 0 && s.pending.y === 0)) return;
    const { x, y } = s.pending;
    s.pending = { x: 0, y: 0 };
    s.moved = true;
    this.ctx.store.getState().edit('Move brush', translateBrush(s.id, x, y), s.key);
  }

  up(p: ToolPointer): void {
    this.move(p);
    this.tick();
    const s = this.state;
    this.state = { kind: 'idle' };
    const { store } = this.ctx;
    if (s.kind === 'moving') {
      if (!this.isDropOutside(p)) return;
      // One undo step "Delete brush" that brings it back where the drag began:
      // take back the live moves first, then remove it.
      if (s.moved && store.getState().history.past.at(-1)?.mergeKey === s.key)
        store.getState().undo();
      store.getState().edit('Delete brush', removeBrush(s.id));
      return;
    }
    if (s.kind !== 'sketching') return;
    const zoom = this.ctx.zoom();
    const path = simplifyPoints<[number, number]>(
      [...s.points, [p.x, p.y]],
      PATH_SPACING / zoom,
    ).map((q): [number, number] => [Math.round(q[0] * 100) / 100, Math.round(q[1] * 100) / 100]);
    if (path.length < 2 || polylineLength(path) * zoom < CLICK_LENGTH) {
      store.getState().set({ selectedBrushId: null });
      return;
    }
    const { doc, brushParticle } = store.getState();
    const brush = newBrush(freshId(doc, 'b'), brushParticle, path, newBrushSettings());
    editInLayer(store, 'Add energy brush', (layerId) => addBrush(layerId, brush));
    store.getState().set({ selectedBrushId: brush.id });
  }

  cancel(): void {
    const s = this.state;
    this.state = { kind: 'idle' };
    // A cancelled drag puts the brush back.
    const { store } = this.ctx;
    if (
      s.kind === 'moving' &&
      s.moved &&
      store.getState().history.past.at(-1)?.mergeKey === s.key
    ) {
      store.getState().undo();
    }
  }

  cursor(p: ToolPointer | null): string {
    if (this.state.kind === 'moving') return this.state.outside ? 'no-drop' : 'grabbing';
    if (this.state.kind === 'sketching') return 'crosshair';
    return this.overHandle && p ? 'grab' : 'crosshair';
  }

  hover(p: ToolPointer | null): void {
    this.overHandle =
      p !== null && hitBrushHandle(this.ctx.sim.frame(), p, HANDLE_GRAB / this.ctx.zoom()) !== null;
  }

  private isDropOutside(p: ToolPointer): boolean {
    if (!p.inCanvas) return true;
    const { doc } = this.ctx.store.getState();
    const m = DELETE_MARGIN / this.ctx.zoom();
    return p.x < -m || p.y < -m || p.x > doc.width + m || p.y > doc.height + m;
  }

  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void {
    const s = this.state;
    if (s.kind === 'sketching') this.drawSketch(ctx, s.points, scale);
    else if (s.kind === 'moving' && s.outside) this.drawDeleteMark(ctx, s.id, scale);
  }

  private drawSketch(ctx: CanvasRenderingContext2D, pts: [number, number][], scale: number): void {
    if (pts.length < 1) return;
    const { doc, brushParticle } = this.ctx.store.getState();
    const custom = doc.particles.find((q) => q.id === brushParticle);
    const kind: ParticleKind = custom ? 'custom' : (brushParticle as ParticleKind);
    const color = particleColor(kind, custom?.color ?? '#000000');
    const size = brushDefaults.getState().size;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.strokeStyle = color;
    // The reach of the particles it will emit, faint, as the renderer draws brushes.
    ctx.globalAlpha = 0.1;
    ctx.lineWidth = 2 * size;
    tracePath(ctx, pts);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.lineWidth = 2 / scale;
    tracePath(ctx, pts);
    ctx.stroke();
    ctx.fillStyle = color;
    ctx.beginPath();
    ctx.arc(pts[0][0], pts[0][1], 5 / scale, 0, 2 * Math.PI);
    ctx.fill();
  }

  /**
   * Dropping here deletes the brush: a red ring and cross on its handle (when the
   * handle is still on the canvas) and, at the bottom of the canvas, a red label
   * that says so, since a brush dragged off the canvas cannot be seen.
   */
  private drawDeleteMark(ctx: CanvasRenderingContext2D, id: string, scale: number): void {
    const found = findBrush(this.ctx.store.getState().doc, id);
    const start = found?.brush.path[0];
    if (!start) return;
    const [x, y] = start;
    const r = 12 / scale;
    ctx.strokeStyle = DELETE_COLOR;
    ctx.lineWidth = 2.5 / scale;
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    ctx.moveTo(x - r * 0.6, y - r * 0.6);
    ctx.lineTo(x + r * 0.6, y + r * 0.6);
    ctx.moveTo(x + r * 0.6, y - r * 0.6);
    ctx.lineTo(x - r * 0.6, y + r * 0.6);
    ctx.stroke();

    const dpr = scale / this.ctx.zoom();
    const w = ctx.canvas.width;
    const h = ctx.canvas.height;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.font = `600 ${13 * dpr}px system-ui, sans-serif`;
    const text = 'Release to delete the brush';
    const tw = ctx.measureText(text).width;
    const pw = tw + 28 * dpr;
    const ph = 30 * dpr;
    const px = (w - pw) / 2;
    const py = h - ph - 16 * dpr;
    ctx.fillStyle = DELETE_COLOR;
    ctx.beginPath();
    ctx.roundRect(px, py, pw, ph, ph / 2);
    ctx.fill();
    ctx.fillStyle = '#ffffff';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, px + 14 * dpr, py + ph / 2);
    ctx.restore();
  }
}

function tracePath(ctx: CanvasRenderingContext2D, pts: readonly [number, number][]): void {
  ctx.beginPath();
  ctx.moveTo(pts[0][0], pts[0][1]);
  for (const q of pts) ctx.lineTo(q[0], q[1]);
}
