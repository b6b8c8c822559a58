import type { Point, Range } from '../../core/index.ts';
import { sampleStroke } from '../../core/strokes/sampleStroke.ts';
import { compiledStart } from '../../core/strokes/strokeState.ts';
import { ANCHOR_COLOR, RIGID_COLOR } from '../../render/index.ts';
import { findLayer, paintConstraint } from '../state/commands.ts';
import {
  arcFractions,
  fractionRanges,
  isAtRest,
  mergeRanges,
  polylineRangesNear,
  touchedSamples,
} from './constraintRanges.ts';
import type { Vec } from './view.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';

/** Radius of the constraint brush, screen px. */
export const CONSTRAINT_BRUSH_RADIUS = 10;

export type ConstraintKind = 'anchors' | 'rigid' | 'erase';

const LABELS: Record<ConstraintKind, string> = {
  anchors: 'Anchor',
  rigid: 'Rigidity',
  erase: 'Erase constraint',
};
const ERASE_COLOR = '#64748b';

/** What the gesture has covered of one stroke so far. */
interface Touch {
  id: string;
  points: Point[];
  closed: boolean;
  /**
   * The stroke's samples as compiled from its drawn points, in the compiled order (a
   * loop starts where a run of constraints does: strokeState's loopStart), and their u.
   */
  restXY: Float64Array;
  restU: Float64Array;
  /** Half a sample spacing, as a fraction of the drawn length. */
  pad: number;
  ranges: Range[];
}

type State = { kind: 'idle' } | { kind: 'brushing'; path: Vec[]; touches: Map<string, Touch> };

/**
 * The Draw tool's Anchor, Rigidity and Erase constraint modes: brushing over the
 * active layer's strokes marks (or clears) the arc-length ranges under the brush;
 * all of them are written in one edit when the pointer is released. See
 * constraintRanges.ts for how a brushed position becomes a fraction of a stroke.
 */
export class ConstraintTool implements CanvasTool {
  private state: State = { kind: 'idle' };
  private hovering: Vec | null = null;

  constructor(
    private readonly ctx: ToolContext,
    private readonly kind: ConstraintKind,
  ) {}

  down(p: ToolPointer): boolean {
    const { doc, activeLayerId } = this.ctx.store.getState();
    const layer = activeLayerId === null ? undefined : findLayer(doc, activeLayerId);
    const touches = new Map<string, Touch>();
    for (const s of layer?.strokes ?? []) {
      const smp = sampleStroke(s.points, s.closed);
      const n = smp.u.length;
      const pairs = smp.closed ? n : n - 1;
      // A loop's compiled samples start at a constraint's edge, not at the drawn start:
      // compared sample by sample with the drawn order, a loop with constraints was
      // never at rest, and brushing a flag's pole side marked its top edge instead.
      const start = compiledStart(smp.u, s);
      const restXY = new Float64Array(n * 2);
      const restU = new Float64Array(n);
      for (let k = 0; k < n; k++) {
        const i = (k + start) % n;
        restXY[k * 2] = smp.xy[i * 2];
        restXY[k * 2 + 1] = smp.xy[i * 2 + 1];
        restU[k] = smp.u[i];
      }
      touches.set(s.id, {
        id: s.id,
        points: s.points,
        closed: s.closed,
        restXY,
        restU,
        pad: pairs > 0 ? 0.5 / pairs : 0.5,
        ranges: [],
      });
    }
    this.state = { kind: 'brushing', path: [{ x: p.x, y: p.y }], touches };
    this.paint([{ x: p.x, y: p.y }]);
    return true;
  }

  move(p: ToolPointer): void {
    this.hovering = { x: p.x, y: p.y };
    if (this.state.kind !== 'brushing') return;
    const last = this.state.path[this.state.path.length - 1];
    const next = { x: p.x, y: p.y };
    this.state.path.push(next);
    this.paint([last, next]);
  }

  up(p: ToolPointer): void {
    if (this.state.kind !== 'brushing') return;
    this.move(p);
    const { touches } = this.state;
    this.state = { kind: 'idle' };
    const runs = [...touches.values()].filter((t) => t.ranges.length > 0);
    if (runs.length === 0) return;
    this.ctx.store.getState().edit(LABELS[this.kind], (d) => {
      for (const t of runs) for (const r of t.ranges) paintConstraint(t.id, this.kind, r)(d);
    });
  }

  cancel(): void {
    this.state = { kind: 'idle' };
  }

  cursor(): string {
    return 'crosshair';
  }

  hover(p: ToolPointer | null): void {
    this.hovering = p && { x: p.x, y: p.y };
  }

  /** Adds what a piece of the pointer path covers, stroke by stroke, as the frame shows them. */
  private paint(segment: Vec[]): void {
    if (this.state.kind !== 'brushing') return;
    const radius = CONSTRAINT_BRUSH_RADIUS / this.ctx.zoom();
    for (const layer of this.ctx.sim.frame().layers) {
      for (const view of layer.strokes) {
        const t = this.state.touches.get(view.id);
        if (!t) continue;
        let found: Range[];
        if (isAtRest(view.xy, view.count, t.restXY)) {
          found = polylineRangesNear(t.points, t.closed, segment, radius, t.pad);
        } else {
          const u = drawnFractions(view, t);
          const pairs = view.closed ? view.count : view.count - 1;
          const hit = touchedSamples(view.xy, view.count, segment, radius).map((i) => u[i]);
          found = fractionRanges(hit, pairs > 0 ? 0.5 / pairs : 0.5);
        }
        if (found.length > 0) t.ranges = mergeRanges([...t.ranges, ...found]);
      }
    }
  }

  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void {
    const color =
      this.kind === 'anchors' ? ANCHOR_COLOR : this.kind === 'rigid' ? RIGID_COLOR : ERASE_COLOR;
    const radius = CONSTRAINT_BRUSH_RADIUS / this.ctx.zoom();
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    if (this.state.kind === 'brushing') {
      // The brush's footprint so far, faint, under the samples it has marked.
      const path = this.state.path;
      ctx.globalAlpha = 0.18;
      ctx.strokeStyle = color;
      ctx.lineWidth = 2 * radius;
      ctx.beginPath();
      ctx.moveTo(path[0].x, path[0].y);
      for (const q of path) ctx.lineTo(q.x, q.y);
      ctx.stroke();
      ctx.globalAlpha = 1;
      this.drawMarked(ctx, color, 3.5 / scale);
    }
    if (this.hovering) {
      ctx.strokeStyle = color;
      ctx.lineWidth = 1.5 / scale;
      ctx.beginPath();
      ctx.arc(this.hovering.x, this.hovering.y, radius, 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  /** Dots on the samples the gesture will mark, on the strokes as they are drawn now. */
  private drawMarked(ctx: CanvasRenderingContext2D, color: string, r: number): void {
    if (this.state.kind !== 'brushing') return;
    ctx.fillStyle = this.kind === 'erase' ? '#ffffff' : color;
    ctx.strokeStyle = color;
    ctx.lineWidth = r / 2.5;
    ctx.beginPath();
    for (const layer of this.ctx.sim.frame().layers) {
      for (const view of layer.strokes) {
        const t = this.state.touches.get(view.id);
        if (!t || t.ranges.length === 0) continue;
        const u = isAtRest(view.xy, view.count, t.restXY) ? t.restU : drawnFractions(view, t);
        for (let i = 0; i < view.count; i++) {
          if (!t.ranges.some(([a, b]) => u[i] >= a && u[i] <= b)) continue;
          ctx.moveTo(view.xy[2 * i] + r, view.xy[2 * i + 1]);
          ctx.arc(view.xy[2 * i], view.xy[2 * i + 1], r, 0, 2 * Math.PI);
        }
      }
    }
    ctx.fill();
    ctx.stroke();
  }
}

/**
 * The drawn arc-length fraction of each sample of a deformed stroke, from where it
 * is along the stroke now; a loop's are counted from its compiled start, whose drawn
 * fraction is restU[0].
 */
function drawnFractions(
  view: { xy: ArrayLike<number>; count: number; closed: boolean },
  t: Touch,
): Float64Array {
  const u = arcFractions(view.xy, view.count, view.closed);
  if (!view.closed || t.restU.length === 0) return u;
  const u0 = t.restU[0];
  for (let i = 0; i < u.length; i++) u[i] = (u[i] + u0) % 1;
  return u;
}
