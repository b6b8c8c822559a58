import { allocSamples, type Samples, type StrokeState } from '../strokes/strokeState.ts';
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
 * snapshot's time, a hitch every time the editor kept one (bench/NOTES.md).
 *
 * A stroke's samples are copied only as far as they are used: its arrays have room
 * to grow (STROKE_GROWTH), and its spare buffer is written, by resampling, before it
 * is read. `trimmed` keeps just the used part (and no spare): a snapshot to keep, not
 * to step, which a later cloneWorld makes whole again. The room is most of a world's
 * sample memory, and allocating it was most of what was left of a snapshot's time.
 */
export function cloneWorld(world: World, trimmed = false): World {
  return copy(world, { seen: new Map(), buffers: new Map(), trimmed }) as World;
}

interface Copying {
  seen: Map<object, unknown>;
  buffers: Map<ArrayBufferLike, ArrayBuffer>;
  trimmed: boolean;
}

function copy(x: unknown, c: Copying): unknown {
  const { seen, buffers } = c;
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
    for (let i = 0; i < x.length; i++) a[i] = copy(x[i], c);
    return a;
  } else if (x instanceof Map) {
    const m = new Map();
    seen.set(x, m);
    for (const [k, v] of x) m.set(k, copy(v, c));
    return m;
  } else {
    // Anything else (a Set, a class) would need a branch of its own: said, not lost.
    const proto = Object.getPrototypeOf(x);
    if (proto !== Object.prototype && proto !== null) {
      throw new Error(`cloneWorld: cannot copy a ${String(proto?.constructor?.name)}`);
    }
    const o: Record<string, unknown> = {};
    seen.set(x, o);
    const stroke = isStrokeState(x) ? x : null;
    for (const [k, v] of Object.entries(x)) {
      if (k === 'doc' || k === 'scene' || (stroke && MADE_AT_COMPILE.has(k))) o[k] = v;
      else if (stroke && k === 's') o[k] = copySamples(stroke, stroke.s, true, c);
      else if (stroke && k === 'spare') o[k] = copySamples(stroke, stroke.spare, false, c);
      else o[k] = copy(v, c);
    }
    return o;
  }
  seen.set(x, out);
  return out;
}

/**
 * What a stroke is given when compiled and never changes after, shared as the
 * documents are: its drawn shape, and the solvers of its mesh and rigid segments
 * (factorized once; their scratch arrays are written before they are read in every
 * solve, so worlds stepped in turn may share them). Copying the meshes' solvers was a
 * large share of a snapshot's time.
 */
const MADE_AT_COMPILE = new Set<string>(['drawn', 'drawnArc', 'mesh', 'segments']);

function isStrokeState(x: object): x is StrokeState {
  return 's' in x && 'spare' in x && 'capacity' in x && 'vertexCount' in x;
}

/**
 * A stroke's samples, whose arrays are views on one buffer: whole (room for
 * `capacity` samples, the used ones copied when `used`), or trimmed to the used ones
 * (none for the spare). The source may be either.
 */
function copySamples(st: StrokeState, from: Samples, used: boolean, c: Copying): Samples {
  const n = used ? Math.max(st.count, st.vertexCount) : 0;
  const textured = from.uv !== null;
  const to = c.trimmed ? allocSamples(n, textured) : allocSamples(st.capacity, textured);
  // Per sample, each array holds length / capacity numbers (2 for positions).
  const room = c.trimmed ? n : st.capacity;
  for (const k of Object.keys(to) as (keyof Samples)[]) {
    const a = to[k] as TypedArray | null;
    const b = from[k] as TypedArray | null;
    if (a && b && a.buffer === to.xy.buffer && room > 0) {
      a.set(b.subarray(0, n * (a.length / room)));
    } else if (a === null) {
      (to as unknown as Record<string, unknown>)[k] = copy(b, c);
    }
  }
  return to;
}
