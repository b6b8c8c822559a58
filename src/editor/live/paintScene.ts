import type { Frame } from '../../core/index.ts';
import { draw, type DrawableImage, type ImageLookup } from '../../render/index.ts';
import type { PlaybackQuality } from '../state/playbackQuality.ts';

/** The neutral grey around the scene: the page the artwork lies on. */
export const PASTEBOARD = '#dfe1e5';

/**
 * How far (device px) a line's edge may move when the live view leaves out samples
 * to rasterize fewer edges (draw's `tolerance`): a quarter pixel is under what the
 * anti-aliasing resolves. Exports draw every sample.
 */
export const LIVE_TOLERANCE = 0.25;

/**
 * A draft (draftPlayback.ts) draws lines up to this many device px of its half-size
 * canvas wide (4 px of the full one) as hairlines: a seventh of their raster time in
 * software, and blown up to about 2 px, near the 2–4 px of most drawn lines.
 */
export const DRAFT_HAIRLINE = 2;

/** What the scene canvas shows besides the frame: the view and the overlays switched on. */
export interface ScenePaint {
  /** CSS px per scene px, and where the scene's origin is, in CSS px. */
  view: { zoom: number; x: number; y: number };
  dpr: number;
  showFill: boolean;
  showParticles: boolean;
  showField: boolean;
  showBrushes: boolean;
  showConstraints: boolean;
  /** Opacity of the constraint marks (faint outside the Draw tool). */
  constraintAlpha: number;
  selectedBrush: string | null;
  selectedForce: string | null;
  /** Draft playback (draftPlayback.ts): read by the scene worker, which paints the drafts. */
  quality?: PlaybackQuality;
}

/**
 * Paints the whole scene canvas (device px): the pasteboard, the scene lifted
 * off it by a soft shadow, the frame by the renderer, and a veil over what lies
 * outside the scene. The same code runs on the main thread and in the worker.
 */
export function paintScene(
  ctx: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D,
  frame: Frame,
  paint: ScenePaint,
  images: ImageLookup<CanvasImageSource & DrawableImage> | null,
  draft = false,
): void {
  const { canvas } = ctx;
  if (canvas.width === 0 || canvas.height === 0) return;
  const scale = paint.view.zoom * paint.dpr;
  const offset = { x: paint.view.x * paint.dpr, y: paint.view.y * paint.dpr };
  const w = frame.width * scale;
  const h = frame.height * scale;

  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.fillStyle = PASTEBOARD;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  // A soft shadow lifts the scene off the pasteboard; the renderer paints over its inside.
  ctx.save();
  ctx.shadowColor = 'rgba(15, 23, 42, 0.22)';
  ctx.shadowBlur = 14 * paint.dpr;
  ctx.shadowOffsetY = 2 * paint.dpr;
  ctx.fillStyle = frame.background;
  ctx.fillRect(offset.x, offset.y, w, h);
  ctx.restore();

  draw<CanvasImageSource>(ctx, frame, {
    scale,
    offset,
    showFill: paint.showFill,
    showParticles: paint.showParticles,
    showField: paint.showField,
    showBrushes: paint.showBrushes,
    showConstraints: paint.showConstraints,
    constraintAlpha: paint.constraintAlpha,
    selectedBrush: paint.selectedBrush,
    selectedForce: paint.selectedForce,
    images,
    tolerance: LIVE_TOLERANCE,
    hairline: draft ? DRAFT_HAIRLINE : 0,
  });

  // What lies outside the scene is not in the picture: veil it, still visible.
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 0.55;
  ctx.fillStyle = PASTEBOARD;
  ctx.beginPath();
  ctx.rect(0, 0, canvas.width, canvas.height);
  ctx.rect(offset.x, offset.y, w, h);
  ctx.fill('evenodd');
  ctx.globalAlpha = 1;
}
