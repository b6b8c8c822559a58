import { SaxesParser } from 'saxes';

/** An SVG element as the importer reads it: its name, attributes and child elements. */
export interface SvgElement {
  name: string;
  attrs: Record<string, string>;
  children: SvgElement[];
  /** Text and CDATA inside it (kept for <style> only). */
  text: string;
}

/**
 * Bounds on what an SVG file may make the importer do. A drawing from a vector
 * editor is far inside them; past them a file is refused before it costs memory.
 */
export const SVG_LIMITS = {
  /** Characters of the file. */
  maxChars: 16 * 1024 * 1024,
  /** Elements in all. */
  maxElements: 200_000,
  /** Nesting depth of elements. */
  maxDepth: 256,
} as const;

/** A file the importer refuses, with the reason in words for the user. */
export class SvgError extends Error {}

/**
 * Parse SVG text into a tree of elements, with an XML parser (saxes) that keeps
 * the limits as it goes. Entity declarations are refused (an internal subset can
 * expand a few bytes into gigabytes); nothing is ever fetched: external references
 * are just attribute text here.
 */
export function parseSvgTree(text: string): SvgElement {
  if (text.length > SVG_LIMITS.maxChars)
    throw new SvgError(
      `the file is ${(text.length / 1024 / 1024).toFixed(1)} MB; SVG import reads at most ${SVG_LIMITS.maxChars / 1024 / 1024} MB`,
    );
  const parser = new SaxesParser({ xmlns: false, position: true });
  const stack: SvgElement[] = [];
  let root: SvgElement | null = null;
  let elements = 0;
  let failure: SvgError | null = null;
  const fail = (message: string) => {
    failure ??= new SvgError(message);
  };
  parser.on('doctype', (doctype) => {
    if (/<!ENTITY/i.test(doctype))
      fail('it declares entities (<!ENTITY …>), which SVG import does not expand');
  });
  parser.on('opentag', (tag) => {
    if (failure) return;
    if (++elements > SVG_LIMITS.maxElements)
      return fail(`it has more than ${SVG_LIMITS.maxElements.toLocaleString('en')} elements`);
    if (stack.length >= SVG_LIMITS.maxDepth)
      return fail(`its elements nest more than ${SVG_LIMITS.maxDepth} deep`);
    const attrs: Record<string, string> = {};
    for (const [k, v] of Object.entries(tag.attributes)) attrs[k] = String(v);
    const el: SvgElement = { name: tag.name, attrs, children: [], text: '' };
    const parent = stack.at(-1);
    if (parent) parent.children.push(el);
    else root ??= el;
    if (!tag.isSelfClosing) stack.push(el);
  });
  parser.on('closetag', (tag) => {
    if (!tag.isSelfClosing) stack.pop();
  });
  const addText = (t: string) => {
    const el = stack.at(-1);
    if (el && el.name === 'style') el.text += t;
  };
  parser.on('text', addText);
  parser.on('cdata', addText);
  parser.on('error', (e) => fail(`it is not well-formed XML: ${e.message}`));
  try {
    parser.write(text).close();
  } catch (e) {
    fail(`it is not well-formed XML: ${(e as Error).message}`);
  }
  if (failure) throw failure;
  const top = root as SvgElement | null;
  if (!top) throw new SvgError('it has no elements: this is not an SVG file');
  if (localName(top.name) !== 'svg')
    throw new SvgError(`its root element is <${top.name}>, not <svg>: this is not an SVG file`);
  return top;
}

/** An element's name without its namespace prefix (`svg:path` → `path`). */
export function localName(name: string): string {
  const i = name.indexOf(':');
  return i < 0 ? name : name.slice(i + 1);
}
