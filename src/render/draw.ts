import type { Frame } from '../core/index.ts';
import type { Canvas2D, DrawableImage, ImageLookup } from './Canvas2D.ts';
import { drawBrushes } from './drawBrushes.ts';
import { drawConstraints } from './drawConstraints.ts';
import { drawField } from './drawField.ts';
import { drawForces } from './drawForces.ts';
import { drawFill } from './drawFill.ts';
import { drawMesh } from './drawMesh.ts';
import { drawParticles } from './drawParticles.ts';
import { drawStroke } from './drawStroke.ts';

/** What to draw and how; every field is optional (see `DEFAULT_DRAW_OPTIONS`). */
export interface DrawOptions<Image = unknown> {
  /** Device pixels per scene px; the renderer sets the transform itself. */
  scale?: number;
  /** Paint the frame's background colour first; false leaves the canvas transparent. */
  background?: boolean;
  showFill?: boolean;
  showParticles?: boolean;
  showField?: boolean;
  /** Anchored samples as red dots, rigid samples as green ones. */
  showConstraints?: boolean;
  /**
   * Opacity of the constraint marks, 0..1 (default 1): the editor shows them faintly
   * outside the Draw tool, where they are seen but not edited.
   */
  constraintAlpha?: number;
  /** Brush paths with their direction and a handle at their start, and static forces. */
  showBrushes?: boolean;
  /** Id of the brush to highlight. */
  selectedBrush?: string | null;
  /** Id of the static force to highlight. */
  selectedForce?: string | null;
  /** Decoded textures by data URL; textures not in it are not drawn (yet). */
  images?: ImageLookup<Image> | null;
  /**
   * Where the scene's origin lands on the canvas, in device px (default 0, 0): the
   * editor's pan. Only the scene's rectangle is cleared and painted.
   */
  offset?: { x: number; y: number };
  /** Field view grid spacing, scene px. */
  fieldSpacing?: number;
  /**
   * Field arrow length in scene px per unit of velocity. The default, 0.3, draws
   * each arrow as the displacement over 3 steps (3·t_g·|v|, t_g = 0.1); null fits
   * each layer's strongest arrow to a cell instead. Arrows are capped at a cell.
   */
  fieldScale?: number | null;
  /**
   * How far, in device px, a line's edge may move so that it can be drawn with fewer
   * samples (see simplifyLine); 0, the default, draws every sample. The editor's live
   * view allows a quarter pixel: under the anti-aliasing's resolution, and a third
   * fewer edges to rasterize. Exports and the command line draw every sample.
   */
  tolerance?: number;
  /**
   * Lines at most this wide, in device px, are drawn as hairlines: one device px
   * wide, or their own width if thinner (fainter then), pen pressure left out. 0, the
   * default, draws every line at its width. Software rasterization fills a hairline
   * much faster than a line of 2–4 px (the stroker and the coverage of a thick path
   * are what cost); the editor's draft playback uses it.
   */
  hairline?: number;
}

export const DEFAULT_DRAW_OPTIONS = {
  scale: 1,
  background: true,
  showFill: true,
  showParticles: false,
  showField: false,
  showConstraints: false,
  constraintAlpha: 1,
  showBrushes: false,
  selectedBrush: null,
  selectedForce: null,
  images: null,
  offset: { x: 0, y: 0 },
  fieldSpacing: 24,
  fieldScale: 0.3,
  tolerance: 0,
  hairline: 0,
} as const satisfies Required<DrawOptions>;

/**
 * Draws a frame: per visible layer, in order, fills, textured meshes and stroke
 * lines; then, over all layers, the overlays that are switched on (velocity
 * field, brushes, constraints, particle icons). The same code serves the editor,
 * the player and the command line. A stroke's opacity applies to its fill and
 * texture as well as its line. Leaves the context's state as it found it.
 */
export function draw<Image>(
  ctx: Canvas2D<Image>,
  frame: Frame,
  // Image comes from the context alone; the lookup's images must also have a size.
  options: DrawOptions<NoInfer<Image> & DrawableImage> = {},
): void {
  const {
    scale = DEFAULT_DRAW_OPTIONS.scale,
    background = DEFAULT_DRAW_OPTIONS.background,
    showFill = DEFAULT_DRAW_OPTIONS.showFill,
    showParticles = DEFAULT_DRAW_OPTIONS.showParticles,
    showField = DEFAULT_DRAW_OPTIONS.showField,
    showConstraints = DEFAULT_DRAW_OPTIONS.showConstraints,
    constraintAlpha = DEFAULT_DRAW_OPTIONS.constraintAlpha,
    showBrushes = DEFAULT_DRAW_OPTIONS.showBrushes,
    selectedBrush = DEFAULT_DRAW_OPTIONS.selectedBrush,
    selectedForce = DEFAULT_DRAW_OPTIONS.selectedForce,
    images = DEFAULT_DRAW_OPTIONS.images,
    fieldSpacing = DEFAULT_DRAW_OPTIONS.fieldSpacing,
    fieldScale = DEFAULT_DRAW_OPTIONS.fieldScale,
    offset = DEFAULT_DRAW_OPTIONS.offset,
    tolerance = DEFAULT_DRAW_OPTIONS.tolerance,
    hairline = DEFAULT_DRAW_OPTIONS.hairline,
  } = options;
  // A bad scale would make every later transform singular; fall back to 1.
  const s = Number.isFinite(scale) && scale > 0 ? scale : 1;

  const ox = Number.isFinite(offset.x) ? offset.x : 0;
  const oy = Number.isFinite(offset.y) ? offset.y : 0;
  // In scene px, the lines' coordinates; a bad tolerance draws every sample.
  const lineTolerance = Number.isFinite(tolerance) && tolerance > 0 ? tolerance / s : 0;
  const lines = {
    tolerance: lineTolerance,
    hairline: Number.isFinite(hairline) && hairline > 0 ? hairline / s : 0,
    pixel: 1 / s,
  };

  ctx.save();
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.globalAlpha = 1;
  ctx.clearRect(ox, oy, Math.ceil(frame.width * s), Math.ceil(frame.height * s));
  ctx.setTransform(s, 0, 0, s, ox, oy);
  if (background) {
    ctx.fillStyle = frame.background;
    ctx.fillRect(0, 0, frame.width, frame.height);
  }

  const visible = frame.layers.filter((layer) => layer.visible);
  for (const layer of visible) {
    if (showFill) for (const stroke of layer.strokes) drawFill(ctx, stroke);
    if (images) {
      for (const stroke of layer.strokes) {
        const image = stroke.texture && images.get(stroke.texture.image);
        if (image) drawMesh(ctx, stroke, image, s, ox, oy);
      }
    }
    for (const stroke of layer.strokes) drawStroke(ctx, stroke, lines);
  }

  if (showField) {
    drawField(ctx, frame, { spacing: fieldSpacing, lengthPerVelocity: fieldScale, scale: s });
  }
  if (showBrushes) {
    for (const layer of visible) {
      drawForces(ctx, layer.forces, s, selectedForce);
      drawBrushes(ctx, layer.brushes, s, selectedBrush);
    }
  }
  if (showConstraints) {
    for (const layer of visible) drawConstraints(ctx, layer.strokes, s, constraintAlpha);
  }
  if (showParticles) {
    for (const layer of visible) drawParticles(ctx, layer.particles, s, ox, oy);
  }
  ctx.restore();
}
