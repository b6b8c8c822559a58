import { defaultLayer, defaultStroke, emptyScene } from '../core/format/sceneDefaults.ts';
import { isCssColor } from '../core/format/isCssColor.ts';
import { SCENE_LIMITS } from '../core/format/sceneLimits.ts';
import { SAMPLE_SPACING } from '../core/strokes/sampleStroke.ts';
import type { Layer, Scene, Stroke } from '../core/format/scene.ts';
import { flattenPath, transformScale } from './flattenPath.ts';
import {
  gradientColors,
  INITIAL_PAINT,
  paintOf,
  resolveColor,
  StyleSheet,
  type Paint,
} from './svgPaint.ts';
import { SHAPES, shapePathData } from './svgShapes.ts';
import { localName, parseSvgTree, SvgError, type SvgElement } from './svgTree.ts';
import { SvgWarnings } from './svgWarnings.ts';

export { SvgError } from './svgTree.ts';

export interface SvgImportOptions {
  /** Scene size in px; by default the drawing's own size (its viewBox), else 1280×720. */
  width?: number;
  height?: number;
  /** Curves are sampled at most this far apart, px (default SAMPLE_SPACING, the paper's 6 px). */
  spacing?: number;
}

export interface SvgImport {
  /** A scene holding the drawing: one layer per top-level group. */
  scene: Scene;
  /** What was converted or left out, one line per kind. */
  warnings: string[];
}

/** Elements that draw something the scene format cannot hold: skipped, and said. */
const UNSUPPORTED: Record<string, string> = {
  text: 'skipped (convert text to paths to animate it)',
  image: 'skipped (lasso a raster texture in the editor instead)',
  use: 'skipped (unlink clones to animate them)',
  foreignObject: 'skipped',
  switch: 'skipped',
  audio: 'skipped',
  video: 'skipped',
  iframe: 'skipped',
  script: 'ignored (never run)',
};
/** Elements whose children are definitions or metadata, not drawing. */
const DEFINITIONS = new Set([
  'defs',
  'symbol',
  'linearGradient',
  'radialGradient',
  'pattern',
  'mask',
  'clipPath',
  'filter',
  'marker',
  'style',
  'metadata',
  'title',
  'desc',
  'namedview',
]);
/** Attributes that apply definitions the importer does not, and what it says of them. */
const REFERENCES: Record<string, [string, string]> = {
  mask: ['mask', 'ignored: the masked shapes are imported whole'],
  'clip-path': ['clip path', 'ignored: the clipped shapes are imported whole'],
  filter: ['filter', 'ignored'],
  'marker-start': ['marker', 'ignored'],
  'marker-mid': ['marker', 'ignored'],
  'marker-end': ['marker', 'ignored'],
};

/**
 * Turns an SVG drawing into a scene: every shape a stroke (curves flattened,
 * transforms applied, colour, width and opacity kept, a fill for closed shapes),
 * every subpath its own stroke, every top-level group a layer (named from its
 * Inkscape label, Illustrator data-name or id). The viewBox fits the scene,
 * centred, its aspect kept. All strokes are dynamic and unconstrained. Throws
 * SvgError for a file it refuses.
 */
export function importSvg(text: string, options: SvgImportOptions = {}): SvgImport {
  const root = parseSvgTree(text);
  const warn = new SvgWarnings();
  const styles: string[] = [];
  collect(root, (el) => localName(el.name) === 'style' && styles.push(el.text));
  const sheet = new StyleSheet(styles, warn);
  const gradients = gradientColors(root);

  const box = viewBox(root);
  const [width, height, drawn] = sceneSize(root, box, options);
  if (drawn) {
    warn.add(
      'size',
      `the drawing is ${drawn[0]}×${drawn[1]} px, scaled to ${width}×${height} so that the samples (6 px apart) and brushes (80 px) suit it; --width or --height sets another size`,
    );
  }
  const spacing = options.spacing ?? SAMPLE_SPACING;
  if (!(spacing > 0)) throw new SvgError('the sampling spacing must be above 0');
  // Fit the viewBox in the scene, centred, aspect kept.
  let fit = '';
  if (box && box.w > 0 && box.h > 0) {
    const k = Math.min(width / box.w, height / box.h);
    const ox = (width - box.w * k) / 2;
    const oy = (height - box.h * k) / 2;
    fit = `translate(${ox} ${oy}) scale(${k}) translate(${-box.x} ${-box.y})`;
  }
  // Outermost first: the fit, then the root's own transform.
  const base = `${fit} ${root.attrs.transform ?? ''}`;

  const layers: Layer[] = [];
  const ids = new Set<string>();
  let loose: Layer | null = null;
  let background: string | null = null;
  let points = 0;
  const rootPaint = paintOf(root, INITIAL_PAINT, sheet);

  const newLayer = (el: SvgElement | null, hidden: boolean): Layer => {
    const label = el && (el.attrs['inkscape:label'] ?? el.attrs['data-name'] ?? el.attrs.id);
    const name = (label?.trim() || `Layer ${layers.length + 1}`).slice(0, 200);
    const id = uniqueId(slug(name) || 'layer', ids);
    const layer = defaultLayer(id, name);
    layer.visible = !hidden;
    layers.push(layer);
    return layer;
  };

  /** Adds the strokes of `el` and what it holds to `layer`. */
  const walk = (el: SvgElement, parent: Paint, transform: string, layer: Layer): void => {
    const tag = localName(el.name);
    if (DEFINITIONS.has(tag)) return;
    if (UNSUPPORTED[tag]) return warn.add(tag, UNSUPPORTED[tag]);
    for (const [attr, [kind, what]] of Object.entries(REFERENCES))
      if (el.attrs[attr] && el.attrs[attr] !== 'none') warn.add(kind, what);
    const paint = paintOf(el, parent, sheet);
    const t = el.attrs.transform ? `${transform} ${el.attrs.transform}` : transform;
    if (SHAPES.has(tag)) {
      if (!paint.hidden) addShape(el, paint, t, layer);
      return;
    }
    if (tag !== 'g' && tag !== 'svg' && tag !== 'a') {
      // Editors' own elements (sodipodi:…, inkscape:…) carry no drawing.
      if (!el.name.includes(':')) warn.add(`<${tag}>`, 'skipped');
      return;
    }
    // A nested <svg> would need its own viewport: its content is placed as a group.
    for (const c of el.children) walk(c, paint, t, layer);
  };

  const addShape = (el: SvgElement, paint: Paint, transform: string, layer: Layer) => {
    const d = shapePathData(el);
    if (!d) return;
    const fill = resolveColor(paint.fill, paint, gradients, warn);
    const stroke =
      paint.strokeWidth > 0 ? resolveColor(paint.stroke, paint, gradients, warn) : null;
    if (!fill && !stroke) {
      warn.add('invisible shape', 'skipped (no fill and no stroke)');
      return;
    }
    const scale = transformScale(transform);
    const maxPoints = SCENE_LIMITS.maxPointsPerStroke;
    let subpaths;
    try {
      subpaths = flattenPath(d, transform, spacing, maxPoints);
    } catch {
      warn.add('unreadable path', 'skipped');
      return;
    }
    for (const sub of subpaths) {
      if (layer.strokes.length >= SCENE_LIMITS.maxStrokesPerLayer) {
        warn.add(
          'stroke over the layer limit',
          `skipped (a layer holds at most ${SCENE_LIMITS.maxStrokesPerLayer})`,
        );
        return;
      }
      if (points + sub.points.length > SCENE_LIMITS.maxTotalPoints) {
        warn.add('stroke over the scene’s point limit', 'skipped');
        return;
      }
      // SVG fills an open subpath as if closed: such a shape is kept as a closed one.
      const filled = fill !== null && sub.points.length >= 3;
      const id = uniqueId(el.attrs.id ? slug(el.attrs.id) || 'stroke' : `${layer.id}-stroke`, ids);
      const s: Stroke = defaultStroke(
        id,
        sub.points.map(([x, y]) => [round(x), round(y)]),
      );
      s.closed = sub.closed || filled;
      s.fill = filled ? fill : null;
      s.color = stroke ?? fill ?? '#000000';
      // A fill without a stroke keeps a hairline of its own colour as its outline.
      s.width = stroke ? clampWidth(paint.strokeWidth * scale) : 1;
      s.opacity = round(paint.opacity * (stroke ? paint.strokeOpacity : paint.fillOpacity), 1e3);
      if (stroke && filled && paint.fillOpacity !== paint.strokeOpacity)
        warn.add('fill opacity', 'the stroke’s opacity is used for its fill too');
      layer.strokes.push(s);
      points += sub.points.length;
    }
  };

  for (const c of root.children) {
    const tag = localName(c.name);
    if (tag === 'g') {
      if (layers.length >= SCENE_LIMITS.maxLayers) {
        warn.add(
          'top-level group over the layer limit',
          `merged into the last layer (a scene holds ${SCENE_LIMITS.maxLayers})`,
        );
        walk(c, rootPaint, base, layers[layers.length - 1]);
        continue;
      }
      // A hidden layer is imported as a hidden layer, its shapes as if shown.
      const paint = paintOf(c, rootPaint, sheet);
      const layer = newLayer(c, paint.hidden);
      const t = `${base} ${c.attrs.transform ?? ''}`;
      for (const child of c.children) walk(child, { ...paint, hidden: false }, t, layer);
      continue;
    }
    if (DEFINITIONS.has(tag)) continue;
    // The background an SVG frame of ours carries: the scene's, not a stroke.
    if (tag === 'rect' && c.attrs['data-role'] === 'background') {
      const color = c.attrs.fill;
      if (color && isCssColor(color)) background = color;
      continue;
    }
    loose ??= newLayer(null, false);
    walk(c, rootPaint, base, loose);
  }
  const kept = layers.filter((l) => l.strokes.length > 0);
  if (kept.length === 0) warn.add('drawing', 'nothing to import: no shapes were found');
  const scene: Scene = {
    ...emptyScene(),
    width,
    height,
    ...(background ? { background } : {}),
    layers: kept.length > 0 ? kept : [defaultLayer('layer', 'Layer 1')],
  };
  return { scene, warnings: warn.lines() };
}

function collect(el: SvgElement, f: (el: SvgElement) => unknown): void {
  f(el);
  for (const c of el.children) collect(c, f);
}

/** CSS px per unit of an absolute length (SVG's 96 px to the inch). */
const UNITS: Record<string, number> = {
  '': 1,
  px: 1,
  in: 96,
  cm: 96 / 2.54,
  mm: 96 / 25.4,
  pt: 96 / 72,
  pc: 16,
};

/** A root width or height in px, or NaN when relative (%, em) or missing. */
function absoluteLength(text: string | undefined): number {
  const m = /^\s*([\d.eE+-]+)\s*([a-z]*)\s*$/.exec(text ?? '');
  const unit = m ? UNITS[m[2]] : undefined;
  return m && unit !== undefined ? parseFloat(m[1]) * unit : NaN;
}

/**
 * A drawing smaller than this on its longer side (an icon, an emoji) is scaled up to
 * SMALL_DRAWING_SIDE: the method works in scene px (samples 6 px apart, brushes 80 px
 * wide), and at 128 px a shape has too few samples and one brush covers it all.
 */
const MIN_DRAWING_SIDE = 400;
/** The bundled examples' width. */
const SMALL_DRAWING_SIDE = 800;

/**
 * The scene size: as asked, else the drawing's own size in px (its width and
 * height, else its viewBox), scaled to SMALL_DRAWING_SIDE on its longer side when
 * that is under MIN_DRAWING_SIDE, or to 1280 px when over the canvas limit; else
 * 1280×720. The third value is the drawing's own size when it was scaled up.
 */
function sceneSize(
  root: SvgElement,
  box: { w: number; h: number } | null,
  options: SvgImportOptions,
): [number, number, [number, number] | null] {
  let w = absoluteLength(root.attrs.width);
  let h = absoluteLength(root.attrs.height);
  if (!(w > 0 && h > 0) && box) [w, h] = [box.w, box.h];
  if (!(w > 0 && h > 0)) [w, h] = [1280, 720];
  const longer = Math.max(w, h);
  const sized = options.width !== undefined || options.height !== undefined;
  let drawn: [number, number] | null = null;
  if (longer < MIN_DRAWING_SIDE && !sized) {
    drawn = [Math.round(w), Math.round(h)];
    [w, h] = [(w * SMALL_DRAWING_SIDE) / longer, (h * SMALL_DRAWING_SIDE) / longer];
  } else if (longer > SCENE_LIMITS.maxCanvasSize)
    [w, h] = [(w * 1280) / longer, (h * 1280) / longer];
  if (options.width !== undefined && options.height === undefined)
    [w, h] = [options.width, (h * options.width) / w];
  else if (options.height !== undefined && options.width === undefined)
    [w, h] = [(w * options.height) / h, options.height];
  else if (options.width !== undefined && options.height !== undefined)
    [w, h] = [options.width, options.height];
  return [clampSize(w), clampSize(h), drawn];
}

/** The root's viewBox, else its width and height from 0, else null. */
function viewBox(root: SvgElement): { x: number; y: number; w: number; h: number } | null {
  const v = (root.attrs.viewBox ?? '')
    .split(/[\s,]+/)
    .filter(Boolean)
    .map(Number);
  if (v.length === 4 && v.every(Number.isFinite) && v[2] > 0 && v[3] > 0)
    return { x: v[0], y: v[1], w: v[2], h: v[3] };
  const w = parseFloat(root.attrs.width ?? '');
  const h = parseFloat(root.attrs.height ?? '');
  if (w > 0 && h > 0 && !/%$/.test(root.attrs.width ?? '') && !/%$/.test(root.attrs.height ?? ''))
    return { x: 0, y: 0, w, h };
  return null;
}

function clampSize(n: number): number {
  if (!Number.isFinite(n)) throw new SvgError('the scene size must be a number');
  return Math.min(SCENE_LIMITS.maxCanvasSize, Math.max(SCENE_LIMITS.minCanvasSize, Math.round(n)));
}

function clampWidth(w: number): number {
  return Math.min(SCENE_LIMITS.maxStrokeWidth, Math.max(0.1, round(w, 100)));
}

function round(x: number, k = 100): number {
  return Math.round(x * k) / k;
}

function slug(text: string): string {
  return text
    .toLowerCase()
    .replace(/[^a-z0-9_-]+/g, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 60);
}

function uniqueId(base: string, taken: Set<string>): string {
  let id = base;
  for (let k = 2; taken.has(id); k++) id = `${base}-${k}`;
  taken.add(id);
  return id;
}
