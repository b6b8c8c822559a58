import type { BrushState } from './energyBrush.ts';
import type { FlowParticles } from './flowParticles.ts';
import { customParticleOf } from './influence.ts';
import type { ParticleGrid } from './particleGrid.ts';
import type { StrokeState } from '../strokes/strokeState.ts';
import { INFLUENCE_WASM } from './wasm/influenceWasm.ts';

/**
 * The influence loop of influence.ts run as WebAssembly SIMD (wasm/influence.ts),
 * two samples at a time: the same velocities to the bit, in less time. (To the bit
 * where Math.exp is fdlibm's, as in V8 (Chromium, Node) and SpiderMonkey; an engine
 * with another exp differs from V8 in its JS loop already.) Where WebAssembly or its
 * SIMD is missing, or a page's policy forbids compiling it, influenceKernel() is null
 * and the JS loop runs, with nothing said: only the speed differs. Tests and
 * benchmarks turn the kernel off with useInfluenceKernel(false) to compare.
 *
 * A layer's grid and its dynamic strokes' samples, end to end, are copied into the
 * kernel's memory, and one call sums them all: calls and copies per stroke cost more
 * than the sums of a short stroke.
 */
export interface InfluenceKernel {
  /**
   * The velocities [vx, vy, …] of the samples of the layer's dynamic strokes, end to
   * end in the strokes' order (xy[0 .. 2·vertexCount) each), 0 at anchored samples.
   * A view of the kernel's memory, valid until the next call; null if the memory
   * could not grow to hold the layer (the JS loop then sums it).
   */
  layerVelocities(
    brushes: BrushState[],
    p: FlowParticles,
    g: ParticleGrid,
    strokes: readonly StrokeState[],
  ): Float64Array | null;
}

interface Exports {
  heapBase(): number;
  memory: { buffer: ArrayBuffer; grow(pages: number): number };
  addVelocities(
    xy: number,
    skip: number,
    count: number,
    vel: number,
    minX: number,
    minY: number,
    invCell: number,
    cols: number,
    rows: number,
    start: number,
    data: number,
  ): void;
}

// The core's lib has no WebAssembly types (it is not ECMAScript): what this file uses.
declare const WebAssembly:
  | {
      validate(bytes: Uint8Array): boolean;
      Module: new (bytes: Uint8Array) => object;
      Instance: new (module: object, imports: object) => { exports: unknown };
    }
  | undefined;

const PAGE = 65536;
// A grid item in ParticleGrid.data (influence.ts's layout): 8 float64s, the kind at
// 6; the kernel's copy of a custom item holds its key-frame grid's offset at 7.
const ITEM = 8;
const STRIDE_BYTES = ITEM * 8;
const ITEM_KIND = 6;
const ITEM_FIELD = 7;

let enabled = true;
let made: InfluenceKernel | null | undefined;

/** Whether world steps use the kernel where it can run (default true). */
export function useInfluenceKernel(on: boolean): void {
  enabled = on;
}

/** The kernel, or null where it cannot run here or is turned off. */
export function influenceKernel(): InfluenceKernel | null {
  if (!enabled) return null;
  if (made === undefined) made = instantiate();
  return made;
}

function instantiate(): InfluenceKernel | null {
  if (typeof WebAssembly !== 'object' || WebAssembly === undefined) return null;
  try {
    const bytes = decodeBase64(INFLUENCE_WASM);
    // false where the engine lacks SIMD (the module then would not compile).
    if (!WebAssembly.validate(bytes)) return null;
    const exports = new WebAssembly.Instance(new WebAssembly.Module(bytes), {}).exports;
    return createKernel(exports as Exports);
  } catch {
    return null;
  }
}

function createKernel(wasm: Exports): InfluenceKernel {
  const { memory } = wasm;
  let f64 = new Float64Array(memory.buffer);
  let i32 = new Int32Array(memory.buffer);
  let u8 = new Uint8Array(memory.buffer);
  // After the kernel's own data: the grid's start and data, the custom particles'
  // key-frame grids, then the stroke of the moment.
  const start = align(wasm.heapBase());
  const fieldAt = new Map<Float64Array, number>();

  /**
   * At least `bytes` of memory; views made again if it grew. Throws a RangeError
   * where it cannot grow (layerVelocities then answers null).
   */
  function reserve(bytes: number): void {
    const have = memory.buffer.byteLength;
    if (bytes <= have) return;
    memory.grow(Math.ceil((bytes - have) / PAGE));
    f64 = new Float64Array(memory.buffer);
    i32 = new Int32Array(memory.buffer);
    u8 = new Uint8Array(memory.buffer);
  }

  /**
   * Copy the grid (after packParticleItems) from `start`: its cells' item ranges, its
   * items from `data` on, then the custom items' key-frame grids up to `free`.
   */
  function loadGrid(brushes: BrushState[], p: FlowParticles, g: ParticleGrid) {
    const cells = g.cols * g.rows;
    const items = g.start[cells];
    const data = align(start + (cells + 1) * 4);
    let free = data + items * STRIDE_BYTES;
    reserve(free);
    i32.set(g.start.subarray(0, cells + 1), start >>> 2);
    f64.set(g.data.subarray(0, items * ITEM), data >>> 3);
    // A custom item's key-frame grid: copied once a step, its offset in the item.
    fieldAt.clear();
    for (let k = 0; k < items; k++) {
      const i = customParticleOf(g, k);
      if (i < 0) continue;
      const cp = brushes[p.brush[i]]?.custom;
      const field = cp?.grids[p.keyframe[i]];
      const o = (data >>> 3) + k * ITEM;
      if (!cp || !field) {
        f64[o + ITEM_KIND] = -1; // as the JS loop: adds nothing until the move stage
        continue;
      }
      let at = fieldAt.get(field);
      if (at === undefined) {
        at = free + 16;
        free = align(at + field.length * 8);
        reserve(free);
        f64[(at >>> 3) - 1] = cp.n;
        f64.set(field, at >>> 3);
        fieldAt.set(field, at);
      }
      f64[o + ITEM_FIELD] = at;
    }
    return { data, free };
  }

  return {
    layerVelocities(brushes, p, g, strokes) {
      let count = 0;
      for (const st of strokes) if (st.dynamic) count += st.vertexCount;
      if (count === 0) return new Float64Array(0);
      try {
        return velocities(brushes, p, g, strokes, count);
      } catch (error) {
        // No room to grow (the memory's maximum, or the machine's): the JS loop sums.
        if (error instanceof RangeError) return null;
        throw error;
      }
    },
  };

  function velocities(
    brushes: BrushState[],
    p: FlowParticles,
    g: ParticleGrid,
    strokes: readonly StrokeState[],
    count: number,
  ): Float64Array {
    const cells = g.cols * g.rows;
    const { data, free: xyAt } =
      cells === 0 ? { data: start, free: start } : loadGrid(brushes, p, g);
    const velAt = xyAt + count * 16;
    const skipAt = velAt + count * 16;
    reserve(skipAt + count);
    const vel = f64.subarray(velAt >>> 3, (velAt >>> 3) + count * 2);
    if (cells === 0) return vel.fill(0);
    // Copied by hand: typed-array set() and subarray() cost more for a short stroke.
    let x = xyAt >>> 3;
    let k = skipAt;
    for (const st of strokes) {
      if (!st.dynamic) continue;
      const { xy, anchored } = st.s;
      const n = st.vertexCount;
      for (let i = 0; i < n * 2; i++) f64[x++] = xy[i];
      for (let i = 0; i < n; i++) u8[k++] = anchored[i];
    }
    const { minX, minY, invCell, cols, rows } = g;
    wasm.addVelocities(xyAt, skipAt, count, velAt, minX, minY, invCell, cols, rows, start, data);
    return vel;
  }
}

/** Up to the next multiple of 16 bytes (a v128). */
function align(bytes: number): number {
  return Math.ceil(bytes / 16) * 16;
}

const BASE64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';

/** The bytes of a base64 string (with or without padding). */
export function decodeBase64(text: string): Uint8Array {
  const digits = text.replace(/=+$/, '');
  const out = new Uint8Array(Math.floor((digits.length * 3) / 4));
  let bits = 0;
  let held = 0;
  let o = 0;
  for (let i = 0; i < digits.length; i++) {
    const v = BASE64.indexOf(digits[i]);
    if (v < 0) throw new Error(`not base64 at ${i}`);
    bits = (bits << 6) | v;
    held += 6;
    if (held >= 8) {
      held -= 8;
      out[o++] = (bits >> held) & 0xff;
    }
  }
  return out;
}
