import type { SvgElement } from './svgTree.ts';
import { localName } from './svgTree.ts';

/** The shape elements that become strokes. */
export const SHAPES = new Set(['path', 'rect', 'circle', 'ellipse', 'line', 'polyline', 'polygon']);

/** A length attribute in user units (`12`, `12px`; other units are read as user units). */
function len(el: SvgElement, name: string, fallback = 0): number {
  const v = el.attrs[name];
  if (v === undefined) return fallback;
  const n = parseFloat(v);
  return Number.isFinite(n) ? n : fallback;
}

/** The numbers of a `points` list. */
function pointList(text: string | undefined): number[] {
  return (text ?? '')
    .split(/[\s,]+/)
    .filter(Boolean)
    .map(Number)
    .filter(Number.isFinite);
}

/**
 * A shape element's outline as SVG path data (SVG 2's equivalent paths), or null
 * for one that draws nothing (a zero-size rect, fewer than two points).
 */
export function shapePathData(el: SvgElement): string | null {
  switch (localName(el.name)) {
    case 'path':
      return el.attrs.d?.trim() || null;
    case 'rect': {
      const [x, y, w, h] = [len(el, 'x'), len(el, 'y'), len(el, 'width'), len(el, 'height')];
      if (!(w > 0 && h > 0)) return null;
      let rx = len(el, 'rx', NaN);
      let ry = len(el, 'ry', NaN);
      if (Number.isNaN(rx)) rx = Number.isNaN(ry) ? 0 : ry;
      if (Number.isNaN(ry)) ry = rx;
      rx = Math.min(Math.max(0, rx), w / 2);
      ry = Math.min(Math.max(0, ry), h / 2);
      if (rx === 0 || ry === 0) return `M${x} ${y}H${x + w}V${y + h}H${x}Z`;
      return (
        `M${x + rx} ${y}H${x + w - rx}A${rx} ${ry} 0 0 1 ${x + w} ${y + ry}` +
        `V${y + h - ry}A${rx} ${ry} 0 0 1 ${x + w - rx} ${y + h}` +
        `H${x + rx}A${rx} ${ry} 0 0 1 ${x} ${y + h - ry}` +
        `V${y + ry}A${rx} ${ry} 0 0 1 ${x + rx} ${y}Z`
      );
    }
    case 'circle':
    case 'ellipse': {
      const cx = len(el, 'cx');
      const cy = len(el, 'cy');
      const circle = localName(el.name) === 'circle';
      const rx = circle ? len(el, 'r') : len(el, 'rx');
      const ry = circle ? rx : len(el, 'ry');
      if (!(rx > 0 && ry > 0)) return null;
      return (
        `M${cx + rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy + ry}` +
        `A${rx} ${ry} 0 0 1 ${cx - rx} ${cy}A${rx} ${ry} 0 0 1 ${cx} ${cy - ry}` +
        `A${rx} ${ry} 0 0 1 ${cx + rx} ${cy}Z`
      );
    }
    case 'line':
      return `M${len(el, 'x1')} ${len(el, 'y1')}L${len(el, 'x2')} ${len(el, 'y2')}`;
    case 'polyline':
    case 'polygon': {
      const n = pointList(el.attrs.points);
      if (n.length < 4) return null;
      let d = `M${n[0]} ${n[1]}`;
      for (let i = 2; i + 1 < n.length; i += 2) d += `L${n[i]} ${n[i + 1]}`;
      return localName(el.name) === 'polygon' ? `${d}Z` : d;
    }
    default:
      return null;
  }
}
