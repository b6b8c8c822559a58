import { parseHexColor, type Frame, type StrokeView } from '../core/index.ts';
import { traceInkContour } from '../render/traceInkContour.ts';
import { traceInkOutline } from '../render/traceInkOutline.ts';
import type { PathSink } from '../render/Canvas2D.ts';

/**
 * A frame as an SVG document that a vector editor opens: the background, one group
 * per visible layer (labelled for Inkscape, named for Illustrator), and per stroke
 * its fill, then its line, as the renderer paints them. A line of one width is a
 * stroked path with round caps and joins; one whose width varies (pen pressure) is
 * its filled ink outline, traced by the renderer's own code. A tinted stroke takes
 * the mean of its samples' shown colours and opacities (SVG has no colour per
 * point). Textures are not carried (a fill colour is); `skipped` counts them.
 */
export function svgFrame(frame: Frame): { svg: string; skipped: { textures: number } } {
  const { width, height } = frame;
  const out: string[] = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}">`,
    // Marked, so that an import makes it the scene's background again, not a stroke.
    `  <rect width="${width}" height="${height}" fill="${attr(frame.background)}" data-role="background"/>`,
  ];
  let textures = 0;
  for (const layer of frame.layers) {
    if (!layer.visible) continue;
    out.push(
      `  <g id="${attr(layer.id)}" inkscape:groupmode="layer" inkscape:label="${attr(layer.name)}" data-name="${attr(layer.name)}">`,
    );
    for (const s of layer.strokes) {
      if (s.texture) textures++;
      out.push(...strokeElements(s).map((e) => `    ${e}`));
    }
    out.push('  </g>');
  }
  out.push('</svg>', '');
  return { svg: out.join('\n'), skipped: { textures } };
}

function strokeElements(s: StrokeView): string[] {
  if (s.count === 0) return [];
  const [lineColor, alpha] = shown(s, s.color);
  const opacity = clamp01(s.opacity) * alpha;
  const els: string[] = [];
  const o = opacity < 1 ? ` opacity="${num(opacity)}"` : '';
  if (s.fill && s.closed && s.count >= 3) {
    const [fill] = shown(s, s.fill);
    const d = polyline(s.xy, s.count, true);
    // The fill and its outline keep one id, so an import makes them one stroke again.
    const line = lineOf(s);
    if (line?.kind === 'stroke')
      return [
        `<path id="${attr(s.id)}" d="${d}" fill="${fill}" stroke="${lineColor}" stroke-width="${num(line.width)}" stroke-linecap="round" stroke-linejoin="round"${o}/>`,
      ];
    els.push(`<path id="${attr(s.id)}" d="${d}" fill="${fill}"${o}/>`);
    if (line) els.push(`<path d="${line.d}" fill="${lineColor}"${o}/>`);
    return els;
  }
  const line = lineOf(s);
  if (!line) return [];
  if (line.kind === 'stroke')
    return [
      `<path id="${attr(s.id)}" d="${line.d}" fill="none" stroke="${lineColor}" stroke-width="${num(line.width)}" stroke-linecap="round" stroke-linejoin="round"${o}/>`,
    ];
  return [`<path id="${attr(s.id)}" d="${line.d}" fill="${lineColor}"${o}/>`];
}

/** The line as a stroked polyline (one width) or a filled ink outline (varying width). */
function lineOf(
  s: StrokeView,
): { kind: 'stroke'; d: string; width: number } | { kind: 'outline'; d: string } | null {
  const w = s.width[0];
  let uniform = w > 0;
  for (let i = 1; i < s.count && uniform; i++) uniform = s.width[i] === w;
  if (uniform) return { kind: 'stroke', d: polyline(s.xy, s.count, s.closed), width: w };
  const rec = new PathRecorder();
  if (!traceInkContour(rec, s.xy, s.width, s.count, s.closed))
    traceInkOutline(rec, s.xy, s.width, s.count, s.closed);
  return rec.d ? { kind: 'outline', d: rec.d } : null;
}

function polyline(xy: ArrayLike<number>, n: number, closed: boolean): string {
  let d = `M${num(xy[0])} ${num(xy[1])}`;
  for (let i = 1; i < n; i++) d += `L${num(xy[2 * i])} ${num(xy[2 * i + 1])}`;
  return closed ? `${d}Z` : d;
}

/**
 * The colour a stroke shows for `own` (its line's or fill's colour), and an opacity
 * factor: with tint, the mean over its samples of own·(1 − m) + q and of o.
 */
function shown(s: StrokeView, own: string): [string, number] {
  if (!s.tint) return [attr(own), 1];
  const base = parseHexColor(own);
  if (!base) return [attr(own), 1];
  let [r, g, b, o] = [0, 0, 0, 0];
  for (let i = 0; i < s.count; i++) {
    const t = s.tint.subarray(5 * i, 5 * i + 5);
    const keep = 1 - t[3];
    r += (base.r / 255) * keep + t[0];
    g += (base.g / 255) * keep + t[1];
    b += (base.b / 255) * keep + t[2];
    o += t[4];
  }
  const hex = (v: number) =>
    Math.round(clamp01(v / s.count) * 255)
      .toString(16)
      .padStart(2, '0');
  return [`#${hex(r)}${hex(g)}${hex(b)}`, clamp01(o / s.count)];
}

/**
 * The path calls the ink outline tracers make, recorded as SVG path data: an arc
 * becomes one or two SVG arc commands from the current point.
 */
class PathRecorder implements PathSink {
  d = '';

  moveTo(x: number, y: number): void {
    this.d += `M${num(x)} ${num(y)}`;
  }

  lineTo(x: number, y: number): void {
    this.d += `L${num(x)} ${num(y)}`;
  }

  closePath(): void {
    this.d += 'Z';
  }

  arc(cx: number, cy: number, r: number, a0: number, a1: number, ccw = false): void {
    const sx = cx + r * Math.cos(a0);
    const sy = cy + r * Math.sin(a0);
    // As canvas does: a line from the current point to the arc's start.
    this.d += this.d ? `L${num(sx)} ${num(sy)}` : `M${num(sx)} ${num(sy)}`;
    let sweep = ccw ? a0 - a1 : a1 - a0;
    if (sweep < 0) sweep += 2 * Math.PI * Math.ceil(-sweep / (2 * Math.PI));
    sweep = Math.min(sweep, 2 * Math.PI);
    // Two halves, so that a full circle (start = end) is drawn.
    const flag = ccw ? 0 : 1;
    for (const k of [0.5, 1]) {
      const a = a0 + (ccw ? -1 : 1) * sweep * k;
      const x = cx + r * Math.cos(a);
      const y = cy + r * Math.sin(a);
      this.d += `A${num(r)} ${num(r)} 0 0 ${flag} ${num(x)} ${num(y)}`;
    }
  }
}

function num(x: number): string {
  return String(Math.round(x * 100) / 100);
}

function clamp01(v: number): number {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}

/** Text for an attribute value in double quotes. */
function attr(text: string): string {
  return text
    .replace(/&/g, '&amp;')
    .replace(/"/g, '&quot;')
    .replace(/</g, '&lt;')
    .replace(/>/g, '&gt;');
}
