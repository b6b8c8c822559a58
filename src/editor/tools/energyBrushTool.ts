import type { ParticleKind } from '../../core/index.ts';
import { FORCE_COLORS, particleColor } from '../../render/index.ts';
import { defaultForce, type ForceKind } from '../../core/index.ts';
import {
  addBrush,
  addForce,
  findBrush,
  findForce,
  freshId,
  newBrush,
  removeBrush,
  removeForce,
  setForce,
  translateBrush,
  translateForce,
} from '../state/commands.ts';
import { brushDefaults, newBrushSettings } from '../state/brushDefaults.ts';
import { handlePosition, hitBrushHandle, hitForceHandle } from './hitBrushHandle.ts';
import { polylineLength, simplifyPoints } from './simplifyPoints.ts';
import type { Vec } from './view.ts';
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
/** The ring round a handle under the pointer: it says "this point is taken, a drag moves it". */
const HOVER_RING = 11;
const HOVER_COLOR = '#111827';

type State =
  | { kind: 'idle' }
  | { kind: 'sketching'; points: [number, number][] }
  /** Placing a static force: a steady wind's path, gravity's direction, a point. */
  | { kind: 'placing'; force: ForceKind; points: [number, number][] }
  | {
      kind: 'moving';
      /** A brush's handle, or a static force's. */
      what: 'brush' | 'force';
      /** Gravity has no place: dragging its badge turns it the way of the drag. */
      turning: boolean;
      start: Vec;
      id: string;
      last: Vec;
      /** Movement not yet applied to the document (the next tick applies it). */
      pending: Vec;
      key: string;
      moved: boolean;
      outside: boolean;
    };

let gesture = 0;

/** What the toolbar and the undo list call each kind of static force. */
export const FORCE_NAMES: Record<ForceKind, string> = {
  gravity: 'Gravity',
  wind: 'Steady wind',
  attractor: 'Attractor',
  repeller: 'Repeller',
};

const round2 = (v: number) => Math.round(v * 100) / 100;
const round3 = (v: number) => Math.round(v * 1000) / 1000;

/**
 * The Energy brush tool. Pressing on a brush's handle selects it and dragging
 * moves the whole brush, live (each move is an edit merged into one undo step,
 * so the animation follows the brush); dropping it outside the canvas, or well
 * outside the scene, deletes it instead (one undo step that restores it where it
 * was). Pressing elsewhere sketches a new brush of the chosen particle type, added
 * to the active layer and selected on release; a click without a sketch deselects.
 * A handle under the pointer is ringed and shows the move cursor; with Alt (Option)
 * held, a press there sketches a new brush instead, so that two brushes can start at
 * one point (a split).
 */
export class EnergyBrushTool implements CanvasTool {
  private state: State = { kind: 'idle' };
  /** The brush or force whose handle is under the idle pointer (it is ringed). */
  private hovered: string | null = null;

  constructor(private readonly ctx: ToolContext) {}

  down(p: ToolPointer): boolean {
    const { store, sim } = this.ctx;
    const frame = sim.frame();
    const grab = HANDLE_GRAB / this.ctx.zoom();
    // Alt: a new brush here even if a handle is here (a split starts where its trunk does).
    const force = p.alt ? null : hitForceHandle(frame, p, grab);
    const hit = force === null && !p.alt ? hitBrushHandle(frame, p, grab) : null;
    this.hovered = null;
    if (force !== null || hit !== null) {
      const id = (force ?? hit)!;
      store
        .getState()
        .set(
          force !== null
            ? { selectedForceId: id, selectedBrushId: null }
            : { selectedBrushId: id, selectedForceId: null },
        );
      const key = `move:${id}:${++gesture}`;
      const gravity =
        force !== null &&
        frame.layers.some((l) => l.forces.some((f) => f.id === id && f.kind === 'gravity'));
      this.state = {
        kind: 'moving',
        what: force !== null ? 'force' : 'brush',
        turning: gravity,
        start: { x: p.x, y: p.y },
        id,
        last: { x: p.x, y: p.y },
        pending: { x: 0, y: 0 },
        key,
        moved: false,
        outside: false,
      };
    } else {
      const placing = store.getState().forceKind;
      this.state = placing
        ? { kind: 'placing', force: placing, points: [[p.x, p.y]] }
        : { kind: 'sketching', points: [[p.x, p.y]] };
    }
    return true;
  }

  move(p: ToolPointer): void {
    const s = this.state;
    if (s.kind === 'sketching' || s.kind === 'placing') {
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
    const { edit } = this.ctx.store.getState();
    if (s.what === 'brush') edit('Move brush', translateBrush(s.id, x, y), s.key);
    else if (!s.turning) edit('Move force', translateForce(s.id, x, y), s.key);
    else {
      const dx = s.last.x - s.start.x;
      const dy = s.last.y - s.start.y;
      if (Math.hypot(dx, dy) * this.ctx.zoom() >= CLICK_LENGTH) {
        const direction: [number, number] = [round3(dx), round3(dy)];
        edit('Turn gravity', setForce(s.id, 'direction', direction), s.key);
      }
    }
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
      if (s.what === 'brush') store.getState().edit('Delete brush', removeBrush(s.id));
      else store.getState().edit('Delete force', removeForce(s.id));
      return;
    }
    if (s.kind === 'placing') {
      this.placeForce(s.force, [...s.points, [p.x, p.y]]);
      return;
    }
    if (s.kind !== 'sketching') return;
    const zoom = this.ctx.zoom();
    const path = simplifyPoints<[number, number]>(
      [...s.points, [p.x, p.y]],
      PATH_SPACING / zoom,
    ).map((q): [number, number] => [Math.round(q[0] * 100) / 100, Math.round(q[1] * 100) / 100]);
    if (path.length < 2 || polylineLength(path) * zoom < CLICK_LENGTH) {
      store.getState().set({ selectedBrushId: null, selectedForceId: null });
      return;
    }
    const { doc, brushParticle } = store.getState();
    const brush = newBrush(freshId(doc, 'b'), brushParticle, path, newBrushSettings());
    editInLayer(store, 'Add energy brush', (layerId) => addBrush(layerId, brush));
    store.getState().set({ selectedBrushId: brush.id });
  }

  /** A static force from the gesture: a wind's path, gravity's drag direction, a point. */
  private placeForce(kind: ForceKind, points: [number, number][]): void {
    const { store } = this.ctx;
    const zoom = this.ctx.zoom();
    const [x0, y0] = points[0];
    const [x1, y1] = points[points.length - 1];
    const id = freshId(store.getState().doc, 'f');
    const force = defaultForce(id, kind);
    if (kind === 'wind') {
      const path = simplifyPoints<[number, number]>(points, PATH_SPACING / zoom).map(
        (q): [number, number] => [round2(q[0]), round2(q[1])],
      );
      if (path.length < 2 || polylineLength(path) * zoom < CLICK_LENGTH) return;
      force.path = path;
      force.size = brushDefaults.getState().size;
      force.strength = 20;
    } else if (kind === 'gravity') {
      // A click pulls down; a drag, the way it went.
      if (Math.hypot(x1 - x0, y1 - y0) * zoom >= CLICK_LENGTH)
        force.direction = [round3(x1 - x0), round3(y1 - y0)];
    } else {
      force.path = [[round2(x0), round2(y0)]];
      force.size = 100;
      force.strength = 20;
    }
    const label = `Add ${FORCE_NAMES[kind].toLowerCase()}`;
    editInLayer(store, label, (layerId) => addForce(layerId, force));
    store.getState().set({ selectedForceId: id, selectedBrushId: null });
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
    return this.hovered !== null && p ? 'move' : 'crosshair';
  }

  hover(p: ToolPointer | null): void {
    if (p === null || p.alt) {
      this.hovered = null;
      return;
    }
    const frame = this.ctx.sim.frame();
    const grab = HANDLE_GRAB / this.ctx.zoom();
    this.hovered = hitForceHandle(frame, p, grab) ?? hitBrushHandle(frame, p, grab);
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
    else if (s.kind === 'placing') this.drawPlacing(ctx, s.force, s.points, scale);
    else if (s.kind === 'moving' && s.outside) this.drawDeleteMark(ctx, s.id, scale);
    else if (s.kind === 'idle' && this.hovered !== null)
      this.drawHoverRing(ctx, this.hovered, scale);
  }

  /** A dark ring with a white edge round the hovered handle, readable on any colour. */
  private drawHoverRing(ctx: CanvasRenderingContext2D, id: string, scale: number): void {
    const at = handlePosition(this.ctx.sim.frame(), id);
    if (!at) return;
    ctx.beginPath();
    ctx.arc(at.x, at.y, HOVER_RING / scale, 0, 2 * Math.PI);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 4 / scale;
    ctx.stroke();
    ctx.strokeStyle = HOVER_COLOR;
    ctx.lineWidth = 2 / scale;
    ctx.stroke();
  }

  /** The force being placed: the wind's path, gravity's arrow, or the point's reach. */
  private drawPlacing(
    ctx: CanvasRenderingContext2D,
    kind: ForceKind,
    pts: [number, number][],
    scale: number,
  ): void {
    ctx.strokeStyle = FORCE_COLORS[kind];
    ctx.fillStyle = FORCE_COLORS[kind];
    ctx.lineWidth = 2 / scale;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    const [x0, y0] = pts[0];
    if (kind === 'attractor' || kind === 'repeller') {
      ctx.beginPath();
      ctx.arc(x0, y0, 100, 0, 2 * Math.PI);
      ctx.stroke();
    } else {
      tracePath(ctx, kind === 'gravity' ? [pts[0], pts[pts.length - 1]] : pts);
      ctx.stroke();
    }
    ctx.beginPath();
    ctx.arc(x0, y0, 5 / scale, 0, 2 * Math.PI);
    ctx.fill();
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
    const { doc } = this.ctx.store.getState();
    const brush = findBrush(doc, id);
    const force = brush ? undefined : findForce(doc, id);
    const start = brush?.brush.path[0] ?? force?.force.path[0];
    if (start) {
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
    }

    const dpr = scale / this.ctx.zoom();
    const w = ctx.canvas.width;
    const h = ctx.canvas.height;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.font = `600 ${13 * dpr}px system-ui, sans-serif`;
    const text = brush ? 'Release to delete the brush' : 'Release to delete the force';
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
