import { printable } from './printable.ts';
import { SCENE_LIMITS } from './sceneLimits.ts';

/** One thing wrong with a document, at a JSON path such as `layers[0].strokes[2].width`. */
export interface SceneError {
  path: string;
  message: string;
}

const IDENTIFIER = /^[A-Za-z_$][\w$]*$/;

/** `['layers', 0, 'strokes', 2, 'width']` → `layers[0].strokes[2].width`. */
export function formatPath(path: readonly PropertyKey[]): string {
  let out = '';
  for (const seg of path) {
    if (typeof seg === 'number') out += `[${seg}]`;
    else {
      const key = String(seg);
      if (IDENTIFIER.test(key)) out += out ? `.${key}` : key;
      // A hostile key could be megabytes long; the path only has to point at it.
      else out += `[${printable(JSON.stringify(key.length > 80 ? key.slice(0, 80) + '…' : key))}]`;
    }
  }
  return out;
}

/**
 * One error per path (the first found: later ones at the same place are usually its
 * consequences), and at most `SCENE_LIMITS.maxErrors` of them plus a last one
 * saying how many more there were.
 */
export function capErrors(errors: readonly SceneError[], more = 0): SceneError[] {
  const seen = new Set<string>();
  const out: SceneError[] = [];
  let dropped = more;
  for (const e of errors) {
    if (seen.has(e.path)) continue;
    seen.add(e.path);
    if (out.length < SCENE_LIMITS.maxErrors) out.push(e);
    else dropped++;
  }
  if (dropped > 0) out.push({ path: '', message: `…and ${dropped} more` });
  return out;
}

/** `a string`, `null`, `an array`: what a wrong value was, for messages. */
export function describeValue(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  switch (typeof v) {
    case 'string':
      return 'a string';
    case 'number':
      return 'a number';
    case 'boolean':
      return v ? 'true' : 'false';
    case 'object':
      return 'an object';
    case 'undefined':
      return 'undefined';
    default:
      return `a ${typeof v}`;
  }
}
