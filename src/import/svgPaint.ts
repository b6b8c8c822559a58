import { isCssColor } from '../core/format/isCssColor.ts';
import { localName, type SvgElement } from './svgTree.ts';
import type { SvgWarnings } from './svgWarnings.ts';

/** The painting properties the importer keeps, as an element has them after inheritance. */
export interface Paint {
  fill: string;
  stroke: string;
  strokeWidth: number;
  strokeOpacity: number;
  fillOpacity: number;
  /** The product of the element's and its ancestors' `opacity`. */
  opacity: number;
  color: string;
  hidden: boolean;
}

/** SVG's initial values: shapes are filled black and not stroked. */
export const INITIAL_PAINT: Paint = {
  fill: '#000000',
  stroke: 'none',
  strokeWidth: 1,
  strokeOpacity: 1,
  fillOpacity: 1,
  opacity: 1,
  color: '#000000',
  hidden: false,
};

const PROPERTIES = new Set([
  'fill',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'fill-opacity',
  'opacity',
  'color',
  'display',
  'visibility',
]);

type Declarations = Map<string, string>;

/** `a: b; c: d` → declarations, properties we keep only. */
function declarations(text: string): Declarations {
  const out: Declarations = new Map();
  for (const part of text.split(';')) {
    const i = part.indexOf(':');
    if (i < 0) continue;
    const name = part.slice(0, i).trim().toLowerCase();
    const value = part
      .slice(i + 1)
      .replace(/!important/i, '')
      .trim();
    if (PROPERTIES.has(name) && value) out.set(name, value);
  }
  return out;
}

/**
 * The rules of the drawing's <style> elements, for the simple selectors vector
 * editors write (Illustrator's `.cls-1 { fill: … }`): a class, an id or an element
 * name, alone or in a list. Other selectors are counted as unsupported.
 */
export class StyleSheet {
  private readonly rules: { kind: '.' | '#' | ''; name: string; decls: Declarations }[] = [];

  constructor(styleTexts: string[], warn: SvgWarnings) {
    for (const css of styleTexts) {
      const text = css.replace(/\/\*[\s\S]*?\*\//g, '');
      for (const m of text.matchAll(/([^{}]+)\{([^{}]*)\}/g)) {
        const decls = declarations(m[2]);
        for (const raw of m[1].split(',')) {
          const sel = raw.trim();
          const simple = /^([.#]?)(-?[A-Za-z_][\w-]*)$/.exec(sel);
          if (!simple) {
            if (sel && !sel.startsWith('@')) warn.add('CSS selector', sel);
            continue;
          }
          this.rules.push({ kind: simple[1] as '.' | '#' | '', name: simple[2], decls });
        }
      }
    }
  }

  /** The declarations that apply to `el`, later rules over earlier ones. */
  match(el: SvgElement): Declarations {
    const out: Declarations = new Map();
    if (this.rules.length === 0) return out;
    const classes = new Set((el.attrs.class ?? '').split(/\s+/).filter(Boolean));
    const tag = localName(el.name);
    for (const r of this.rules) {
      const hit =
        r.kind === '.'
          ? classes.has(r.name)
          : r.kind === '#'
            ? el.attrs.id === r.name
            : tag === r.name;
      if (hit) for (const [k, v] of r.decls) out.set(k, v);
    }
    return out;
  }
}

/**
 * An element's paint from its parent's: presentation attributes, then the style
 * sheet's rules, then its `style` attribute (SVG's order of precedence).
 */
export function paintOf(el: SvgElement, parent: Paint, sheet: StyleSheet): Paint {
  const d: Declarations = new Map();
  for (const name of PROPERTIES) if (el.attrs[name] !== undefined) d.set(name, el.attrs[name]);
  for (const [k, v] of sheet.match(el)) d.set(k, v);
  if (el.attrs.style) for (const [k, v] of declarations(el.attrs.style)) d.set(k, v);

  const p: Paint = { ...parent };
  const value = (name: string) => {
    const v = d.get(name);
    return v === undefined || v === 'inherit' ? undefined : v;
  };
  p.fill = value('fill') ?? parent.fill;
  p.stroke = value('stroke') ?? parent.stroke;
  p.color = value('color') ?? parent.color;
  const number = (name: string, fallback: number) => {
    const v = value(name);
    if (v === undefined) return fallback;
    const n = v.endsWith('%') ? parseFloat(v) / 100 : parseFloat(v);
    return Number.isFinite(n) ? n : fallback;
  };
  p.strokeWidth = Math.max(0, number('stroke-width', parent.strokeWidth));
  p.strokeOpacity = clamp01(number('stroke-opacity', parent.strokeOpacity));
  p.fillOpacity = clamp01(number('fill-opacity', parent.fillOpacity));
  // Opacity is not inherited: it composes, group by group.
  p.opacity = parent.opacity * clamp01(number('opacity', 1));
  p.hidden = parent.hidden || value('display') === 'none' || value('visibility') === 'hidden';
  return p;
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, x));
}

/** First stop colour of each gradient, by id, following `href`s to gradients that hold the stops. */
export function gradientColors(
  root: SvgElement,
): Map<string, { kind: string; color: string | null }> {
  const byId = new Map<string, SvgElement>();
  const visit = (el: SvgElement) => {
    if (el.attrs.id) byId.set(el.attrs.id, el);
    el.children.forEach(visit);
  };
  visit(root);
  const out = new Map<string, { kind: string; color: string | null }>();
  for (const [id, el] of byId) {
    const kind = localName(el.name);
    if (kind !== 'linearGradient' && kind !== 'radialGradient' && kind !== 'pattern') continue;
    let g: SvgElement | undefined = el;
    let color: string | null = null;
    for (let hops = 0; g && hops < 8 && color === null; hops++) {
      const stop = g.children.find((c) => localName(c.name) === 'stop');
      if (stop) {
        const style = stop.attrs.style ? /stop-color\s*:\s*([^;]+)/.exec(stop.attrs.style) : null;
        color = (style?.[1] ?? stop.attrs['stop-color'] ?? '#000000').trim();
        break;
      }
      const href: string | undefined = g.attrs.href ?? g.attrs['xlink:href'];
      g = href?.startsWith('#') ? byId.get(href.slice(1)) : undefined;
    }
    out.set(id, { kind: kind === 'pattern' ? 'pattern' : 'gradient', color });
  }
  return out;
}

/**
 * A paint value as a colour the scene format takes, or null for none: a gradient
 * becomes its first stop's colour, a pattern black; each conversion is counted.
 */
export function resolveColor(
  value: string,
  paint: Paint,
  gradients: Map<string, { kind: string; color: string | null }>,
  warn: SvgWarnings,
): string | null {
  const v = value.trim();
  if (v === 'none' || v === 'transparent') return null;
  if (v === 'currentColor')
    return resolveColor(paint.color, { ...paint, color: '#000000' }, gradients, warn);
  const url = /^url\(\s*['"]?#([^)'"]+)['"]?\s*\)(.*)$/.exec(v);
  if (url) {
    const g = gradients.get(url[1]);
    if (g?.kind === 'gradient' && g.color && isCssColor(g.color)) {
      warn.add('gradient', 'filled with its first stop’s colour');
      return g.color;
    }
    warn.add(g?.kind ?? 'paint server', 'filled with black');
    const fallback = url[2].trim();
    return fallback && isCssColor(fallback) ? fallback : '#000000';
  }
  if (isCssColor(v)) return v;
  warn.add('colour', v);
  return '#000000';
}
