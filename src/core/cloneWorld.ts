import type { World } from './world.ts';

type TypedArray =
  | Float64Array
  | Float32Array
  | Int32Array
  | Uint32Array
  | Int16Array
  | Uint16Array
  | Int8Array
  | Uint8Array
  | Uint8ClampedArray;
type TypedArrayOf = new (buffer: ArrayBuffer, byteOffset: number, length: number) => TypedArray;

/**
 * A copy of a world that steps on its own, what checkpoints keep: the same as
 * `structuredClone(world)` (typed arrays with their shared buffers, arrays, maps and
 * plain objects; what the world shares stays shared in the copy), except that the
 * documents (`scene`, and every `doc`) are the world's own objects, not copies.
 *
 * Why: the world never changes a document, it replaces it (patchWorld), and copying
 * the documents, tens of thousands of small arrays of points, was most of a
 * snapshot's time: 200–290 ms for the medium bench scene, a hitch every time the
 * editor kept one (each 60 frames).
 */
export function cloneWorld(world: World): World {
  return copy(world, new Map(), new Map()) as World;
}

function copy(
  x: unknown,
  seen: Map<object, unknown>,
  buffers: Map<ArrayBufferLike, ArrayBuffer>,
): unknown {
  if (typeof x !== 'object' || x === null) return x;
  const known = seen.get(x);
  if (known !== undefined) return known;
  let out: unknown;
  if (ArrayBuffer.isView(x)) {
    const v = x as TypedArray;
    let buffer = buffers.get(v.buffer);
    if (!buffer) {
      buffer = (v.buffer as ArrayBuffer).slice(0);
      buffers.set(v.buffer, buffer);
    }
    out = new (v.constructor as TypedArrayOf)(buffer, v.byteOffset, v.length);
  } else if (Array.isArray(x)) {
    const a: unknown[] = new Array(x.length);
    seen.set(x, a);
    for (let i = 0; i < x.length; i++) a[i] = copy(x[i], seen, buffers);
    return a;
  } else if (x instanceof Map) {
    const m = new Map();
    seen.set(x, m);
    for (const [k, v] of x) m.set(k, copy(v, seen, buffers));
    return m;
  } else {
    // Anything else (a Set, a class) would need a branch of its own: said, not lost.
    const proto = Object.getPrototypeOf(x);
    if (proto !== Object.prototype && proto !== null) {
      throw new Error(`cloneWorld: cannot copy a ${String(proto?.constructor?.name)}`);
    }
    const o: Record<string, unknown> = {};
    seen.set(x, o);
    for (const [k, v] of Object.entries(x)) {
      o[k] = k === 'doc' || k === 'scene' ? v : copy(v, seen, buffers);
    }
    return o;
  }
  seen.set(x, out);
  return out;
}
