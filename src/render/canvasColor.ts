// Not core/index.ts, which brings the scene loader into the render worker.
import { parseHexColor, type Rgba } from '../core/math/parseColor.ts';
import type { Canvas2D } from './Canvas2D.ts';

const RGBA = /^rgba?\(\s*([\d.]+)\s*,\s*([\d.]+)\s*,\s*([\d.]+)\s*(?:,\s*([\d.]+)\s*)?\)$/;
const cache = new Map<string, Rgba | null>();

/**
 * The channels of any CSS colour the canvas accepts. The canvas itself parses it:
 * a colour assigned to fillStyle reads back serialized as `#rrggbb`, or as
 * `rgba(r, g, b, a)` when translucent (HTML's rule; @napi-rs/canvas does the same),
 * so the renderer carries no colour parser of its own. Cached by text.
 */
export function canvasColor(ctx: Canvas2D, css: string): Rgba | null {
  const hit = cache.get(css);
  if (hit !== undefined) return hit;
  const before = ctx.fillStyle;
  ctx.fillStyle = css;
  const text = String(ctx.fillStyle);
  ctx.fillStyle = before;
  let c = parseHexColor(text);
  const m = c ? null : RGBA.exec(text);
  if (m) {
    c = { r: +m[1] / 255, g: +m[2] / 255, b: +m[3] / 255, a: m[4] === undefined ? 1 : +m[4] };
  }
  if (cache.size > 1024) cache.clear();
  cache.set(css, c);
  return c;
}
