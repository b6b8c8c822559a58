import type { Point, StrokeView } from '../../core/index.ts';
import { drawFill } from '../../render/drawFill.ts';
import { drawStroke } from '../../render/drawStroke.ts';
import { addStroke, freshId, newStroke } from '../state/commands.ts';
import { simplifyPoints } from './simplifyPoints.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';
import { editInLayer } from './editInLayer.ts';

/** Points closer than this (screen px) to the last one kept add nothing a viewer could see. */
const MIN_POINT_DISTANCE = 1.5;
/** A gesture shorter than this (screen px) is a click, which draws nothing. */
const CLICK_DISTANCE = 2;

type State = { kind: 'idle' } | { kind: 'drawing'; points: Point[] };

/**
 * The Draw tool's Brush mode: idle → drawing on press; pointer positions are kept
 * unless closer than 1.5 screen px to the last kept; on release they become one
 * stroke of the active layer with the current draw style.
 */
export class StrokeTool implements CanvasTool {
  private state: State = { kind: 'idle' };

  constructor(private readonly ctx: ToolContext) {}

  down(p: ToolPointer): boolean {
    this.state = { kind: 'drawing', points: [toPoint(p)] };
    return true;
  }

  move(p: ToolPointer): void {
    if (this.state.kind !== 'drawing') return;
    // Simplify as we go, so the preview never traces near-duplicate points.
    const points = this.state.points;
    const last = points[points.length - 1];
    if (Math.hypot(p.x - last[0], p.y - last[1]) * this.ctx.zoom() >= MIN_POINT_DISTANCE) {
      points.push(toPoint(p));
    }
  }

  up(p: ToolPointer): void {
    if (this.state.kind !== 'drawing') return;
    const raw = this.state.points;
    raw.push(toPoint(p));
    this.state = { kind: 'idle' };
    const zoom = this.ctx.zoom();
    const points = simplifyPoints(raw, MIN_POINT_DISTANCE / zoom).map(roundPoint);
    if (points.length < 2 || extent(points) * zoom < CLICK_DISTANCE) return;
    const { store } = this.ctx;
    const { doc, drawStyle } = store.getState();
    const stroke = newStroke(freshId(doc, 's'), points, {
      color: drawStyle.color,
      width: drawStyle.width,
      opacity: drawStyle.opacity,
      dynamic: drawStyle.dynamic,
      rigidBody: drawStyle.rigidBody,
      fill: drawStyle.fill,
      closed: drawStyle.fill !== null,
    });
    editInLayer(store, 'Draw stroke', (layerId) => addStroke(layerId, stroke));
  }

  cancel(): void {
    this.state = { kind: 'idle' };
  }

  cursor(): string {
    return 'crosshair';
  }

  drawOverlay(ctx: CanvasRenderingContext2D): void {
    if (this.state.kind !== 'drawing' || this.state.points.length < 2) return;
    const style = this.ctx.store.getState().drawStyle;
    const view = strokePreview(this.state.points, style.width, style.color, style.opacity);
    if (style.fill !== null) drawFill(ctx, { ...view, fill: style.fill, closed: true });
    drawStroke(ctx, view);
  }
}

function toPoint(p: ToolPointer): Point {
  return p.pressure === undefined ? [p.x, p.y] : [p.x, p.y, p.pressure];
}

/** Two decimals of a scene px are finer than any screen: shorter files, same shape. */
function roundPoint(p: Point): Point {
  const r = (v: number) => Math.round(v * 100) / 100;
  return p.length === 3 ? [r(p[0]), r(p[1]), r(p[2])] : [r(p[0]), r(p[1])];
}

/** Largest distance of any point from the first: how far the pointer went. */
function extent(points: readonly Point[]): number {
  let d = 0;
  for (const p of points) d = Math.max(d, Math.hypot(p[0] - points[0][0], p[1] - points[0][1]));
  return d;
}

/**
 * The points as the renderer's stroke view, so the line being drawn looks like the
 * line it becomes (same ink outline, pressure-scaled width as the core computes it).
 */
export function strokePreview(
  points: readonly Point[],
  width: number,
  color: string,
  opacity: number,
): StrokeView {
  const n = points.length;
  const xy = new Float64Array(2 * n);
  const widths = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    xy[2 * i] = points[i][0];
    xy[2 * i + 1] = points[i][1];
    widths[i] = width * Math.max(0.1, points[i][2] ?? 1);
  }
  return {
    id: 'preview',
    layer: 'preview',
    dynamic: true,
    closed: false,
    count: n,
    xy,
    width: widths,
    anchored: new Uint8Array(n),
    rigid: new Uint8Array(n),
    color,
    opacity,
    fill: null,
    vertices: null,
    texture: null,
    triangles: null,
    tint: null,
  };
}
