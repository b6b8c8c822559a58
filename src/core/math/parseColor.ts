/** A colour as sRGB channels 0..1 and alpha 0..1. */
export interface Rgba {
  r: number;
  g: number;
  b: number;
  a: number;
}

/** `#rgb`, `#rgba`, `#rrggbb` or `#rrggbbaa`: the colours a tint's stops are written in. */
export const HEX_COLOR = /^#(?:[0-9a-f]{3,4}|[0-9a-f]{6}|[0-9a-f]{8})$/i;

/**
 * The channels of a hex colour, or null when it is not one. The core reads only
 * hex (a colour picker's own format), so it needs no CSS colour parser; renderers
 * that must read any CSS colour let their canvas normalize it first.
 */
export function parseHexColor(text: string): Rgba | null {
  if (!HEX_COLOR.test(text)) return null;
  let h = text.slice(1);
  if (h.length <= 4) h = [...h].map((c) => c + c).join('');
  const v = (i: number) => parseInt(h.slice(i, i + 2), 16) / 255;
  return { r: v(0), g: v(2), b: v(4), a: h.length === 8 ? v(6) : 1 };
}
