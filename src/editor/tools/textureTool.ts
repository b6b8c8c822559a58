import type { Point } from '../../core/index.ts';
import { addStroke, freshId, newStroke } from '../state/commands.ts';
import { clearTextureDraft, textureDraft, type TextureDraft } from '../state/textureDraft.ts';
import { simplifyPoints } from './simplifyPoints.ts';
import { placementPart, polygonArea, resizePlacement, type Placement } from './texturePlacement.ts';
import type { Vec } from './view.ts';
import type { CanvasTool, ToolContext, ToolPointer } from './CanvasTool.ts';
import { editInLayer } from './editInLayer.ts';

/** Grab distance of the placement's handles and outline, screen px. */
const HANDLE_GRAB = 10;
/** Handle size, device px. */
const HANDLE_SIZE = 9;
const MIN_POINT_DISTANCE = 1.5;
/** A lasso enclosing less than this (screen px²) is a slip, not a region. */
const MIN_LASSO_AREA = 64;
const LASSO_COLOR = '#2563eb';

type State =
  | { kind: 'idle' }
  | { kind: 'moving'; from: Vec; start: Placement }
  | { kind: 'resizing'; start: Placement }
  | { kind: 'lassoing'; points: Point[] };

/**
 * The Draw tool's texture mode (after `Load texture`): the loaded image is shown
 * over the scene, half transparent; its corner handles move and resize it (aspect
 * kept); a lasso drawn over it becomes a closed stroke filled with that part of
 * the image, and the image being placed goes away.
 */
export class TextureTool implements CanvasTool {
  private state: State = { kind: 'idle' };

  constructor(private readonly ctx: ToolContext) {}

  down(p: ToolPointer): boolean {
    const draft = textureDraft.getState();
    if (draft.image === null) return false;
    const part = placementPart(draft, p, HANDLE_GRAB / this.ctx.zoom());
    if (part === 'resize') this.state = { kind: 'resizing', start: { ...draft } };
    else if (part === 'move')
      this.state = { kind: 'moving', from: { x: p.x, y: p.y }, start: { ...draft } };
    else this.state = { kind: 'lassoing', points: [[p.x, p.y]] };
    return true;
  }

  move(p: ToolPointer): void {
    const s = this.state;
    // The placement is not the document (no undo): it follows the pointer directly.
    if (s.kind === 'resizing') textureDraft.setState(resizePlacement(textureDraft.getState(), p));
    else if (s.kind === 'moving') {
      textureDraft.setState({ x: s.start.x + p.x - s.from.x, y: s.start.y + p.y - s.from.y });
    } else if (s.kind === 'lassoing') {
      const last = s.points[s.points.length - 1];
      if (Math.hypot(p.x - last[0], p.y - last[1]) * this.ctx.zoom() >= MIN_POINT_DISTANCE) {
        s.points.push([p.x, p.y]);
      }
    }
  }

  up(p: ToolPointer): void {
    const s = this.state;
    this.move(p);
    this.state = { kind: 'idle' };
    if (s.kind !== 'lassoing') return;
    const draft = textureDraft.getState();
    if (draft.image === null) return;
    const zoom = this.ctx.zoom();
    const points = simplifyPoints(
      [...s.points, [p.x, p.y] as Point],
      MIN_POINT_DISTANCE / zoom,
    ).map((q): Point => [Math.round(q[0] * 100) / 100, Math.round(q[1] * 100) / 100]);
    if (points.length < 3 || Math.abs(polygonArea(points)) * zoom * zoom < MIN_LASSO_AREA) return;
    const { store } = this.ctx;
    const { doc, drawStyle } = store.getState();
    const stroke = newStroke(freshId(doc, 's'), points, {
      color: drawStyle.color,
      width: drawStyle.width,
      opacity: drawStyle.opacity,
      dynamic: drawStyle.dynamic,
      rigidBody: drawStyle.rigidBody,
      fill: null,
      closed: true,
      texture: {
        image: draft.image,
        x: draft.x,
        y: draft.y,
        width: draft.width,
        height: draft.height,
      },
    });
    editInLayer(store, 'Texture stroke', (layerId) => addStroke(layerId, stroke));
    clearTextureDraft();
    // The image is used up; the next gesture draws as usual.
    store.getState().set({ drawMode: 'brush' });
  }

  cancel(): void {
    const s = this.state;
    // Esc in the middle of placing puts the image back where it was.
    if (s.kind === 'moving' || s.kind === 'resizing') textureDraft.setState(s.start);
    this.state = { kind: 'idle' };
  }

  cursor(p: ToolPointer | null): string {
    const s = this.state.kind;
    if (s === 'moving') return 'grabbing';
    if (s === 'resizing') return 'nwse-resize';
    const draft = textureDraft.getState();
    if (!p || draft.image === null) return draft.image === null ? 'default' : 'crosshair';
    const part = placementPart(draft, p, HANDLE_GRAB / this.ctx.zoom());
    return part === 'resize' ? 'nwse-resize' : part === 'move' ? 'grab' : 'crosshair';
  }

  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void {
    const draft = textureDraft.getState();
    if (draft.image !== null) drawPlacement(ctx, draft, this.ctx.image(draft.image), scale);
    if (this.state.kind === 'lassoing' && this.state.points.length > 1) {
      const pts = this.state.points;
      ctx.beginPath();
      ctx.moveTo(pts[0][0], pts[0][1]);
      for (const q of pts) ctx.lineTo(q[0], q[1]);
      ctx.globalAlpha = 0.12;
      ctx.fillStyle = LASSO_COLOR;
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = LASSO_COLOR;
      ctx.lineWidth = 2 / scale;
      ctx.lineJoin = 'round';
      ctx.lineCap = 'round';
      ctx.stroke();
      // Where the lasso will close.
      ctx.setLineDash([4 / scale, 4 / scale]);
      ctx.beginPath();
      ctx.moveTo(pts[pts.length - 1][0], pts[pts.length - 1][1]);
      ctx.lineTo(pts[0][0], pts[0][1]);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }
}

/** The image being placed: half transparent, a dashed frame, a move and a resize handle. */
function drawPlacement(
  ctx: CanvasRenderingContext2D,
  d: TextureDraft,
  image: HTMLImageElement | undefined,
  scale: number,
): void {
  if (image) {
    ctx.globalAlpha = 0.55;
    ctx.drawImage(image, d.x, d.y, d.width, d.height);
    ctx.globalAlpha = 1;
  }
  ctx.strokeStyle = '#1e293b';
  ctx.lineWidth = 1 / scale;
  ctx.setLineDash([6 / scale, 4 / scale]);
  ctx.strokeRect(d.x, d.y, d.width, d.height);
  ctx.setLineDash([]);
  const h = HANDLE_SIZE / scale;
  ctx.fillStyle = '#ffffff';
  ctx.strokeStyle = '#1e293b';
  ctx.lineWidth = 1.5 / scale;
  // Resize: a square at the bottom-right corner.
  ctx.fillRect(d.x + d.width - h / 2, d.y + d.height - h / 2, h, h);
  ctx.strokeRect(d.x + d.width - h / 2, d.y + d.height - h / 2, h, h);
  // Move: a round handle at the top-left corner with a cross in it.
  ctx.beginPath();
  ctx.arc(d.x, d.y, h * 0.7, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(d.x - h * 0.4, d.y);
  ctx.lineTo(d.x + h * 0.4, d.y);
  ctx.moveTo(d.x, d.y - h * 0.4);
  ctx.lineTo(d.x, d.y + h * 0.4);
  ctx.stroke();
}
