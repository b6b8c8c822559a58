import type { Frame } from '../../core/index.ts';
import { DEFAULT_DRAW_OPTIONS } from '../../render/index.ts';

/**
 * A frame as plain data: its own copies of the arrays (a frame views the world's,
 * which the next step overwrites), the lazy triangles resolved, so it can be kept
 * or posted between threads. The velocity field is a function of the live world's
 * particles and does not travel; it is the one part of a frame left out.
 */
export type FrameSnapshot = Omit<Frame, 'velocityAt'>;

/**
 * The velocity field where the field view draws its arrows: each layer's velocity at
 * the centre of each `spacing` px cell, [vx, vy, …] row by row (null for a layer the
 * view skips: hidden, or without particles). The field is a function of the live
 * world, so the scene worker samples it for the painter.
 */
export interface FieldSamples {
  spacing: number;
  cols: number;
  rows: number;
  layers: (Float64Array | null)[];
}

/** Samples the frame's field on the field view's grid (drawField's, at its default spacing). */
export function sampleField(
  frame: Frame,
  spacing = DEFAULT_DRAW_OPTIONS.fieldSpacing,
): FieldSamples {
  const cols = Math.max(1, Math.floor(frame.width / spacing));
  const rows = Math.max(1, Math.floor(frame.height / spacing));
  const v = { x: 0, y: 0 };
  const layers = frame.layers.map((layer, index) => {
    if (!layer.visible || layer.particles.length === 0) return null;
    const out = new Float64Array(2 * cols * rows);
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < cols; c++) {
        v.x = 0;
        v.y = 0;
        frame.velocityAt(index, (c + 0.5) * spacing, (r + 0.5) * spacing, v);
        out[2 * (r * cols + c)] = v.x;
        out[2 * (r * cols + c) + 1] = v.y;
      }
    }
    return out;
  });
  return { spacing, cols, rows, layers };
}

/**
 * A copy as a frame the renderer can draw. Its velocity field is `field`'s samples
 * (the value of the cell a point falls in), or zero without them: exports that show
 * no field, and the painter when the field view is off.
 */
export function drawableFrame(copy: FrameSnapshot, field: FieldSamples | null = null): Frame {
  return {
    ...copy,
    velocityAt(layer, x, y, out) {
      out.x = 0;
      out.y = 0;
      const v = field?.layers[layer];
      if (!field || !v) return;
      const c = Math.floor(x / field.spacing);
      const r = Math.floor(y / field.spacing);
      if (c < 0 || r < 0 || c >= field.cols || r >= field.rows) return;
      out.x = v[2 * (r * field.cols + c)];
      out.y = v[2 * (r * field.cols + c) + 1];
    },
  };
}

/** The buffers of a copy's typed arrays (each once), to transfer rather than clone between threads. */
export function frameBuffers(frame: FrameSnapshot): ArrayBufferLike[] {
  const out = new Set<ArrayBufferLike>();
  for (const l of frame.layers) {
    for (const s of l.strokes) {
      for (const a of [s.xy, s.width, s.anchored, s.rigid]) out.add(a.buffer);
      if (s.vertices) out.add(s.vertices.buffer);
      if (s.texture) out.add(s.texture.uv.buffer);
      if (s.tint) out.add(s.tint.buffer);
      if (s.triangles) out.add(s.triangles.buffer);
    }
    for (const b of l.brushes) out.add(b.path.buffer);
    for (const f of l.forces) out.add(f.path.buffer);
  }
  return [...out];
}

/** A frame with nothing in it: what a worker's tools see before its first copy arrives. */
export function emptyFrame(width: number, height: number): FrameSnapshot {
  return { frame: 0, width, height, background: '#ffffff', layers: [] };
}

/**
 * With `strokes` false, the layers' strokes are left out (for a brush handle's hit test).
 * The copy's arrays are views on three buffers, one per element type: a copy is then
 * 3 allocations and, posted, 3 transfers, not one of each per stroke
 * (bench/NOTES.md).
 */
export function copyFrame(frame: Frame, strokes = true): FrameSnapshot {
  const kept = frame.layers.map((layer) => (strokes ? layer.strokes : []));
  let doubles = 0;
  let bytes = 0;
  let words = 0;
  frame.layers.forEach((layer, i) => {
    for (const s of kept[i]) {
      doubles += 3 * s.count + (s.vertices?.length ?? 0) + (s.texture?.uv.length ?? 0);
      doubles += s.tint?.length ?? 0;
      bytes += s.count + s.rigid.length;
      words += s.triangles?.length ?? 0;
    }
    for (const b of layer.brushes) doubles += b.path.length;
    for (const f of layer.forces) doubles += f.path.length;
  });
  const f64 = packer(new Float64Array(doubles));
  const u8 = packer(new Uint8Array(bytes));
  const u32 = packer(new Uint32Array(words));
  return {
    frame: frame.frame,
    width: frame.width,
    height: frame.height,
    background: frame.background,
    layers: frame.layers.map((layer, i) => ({
      id: layer.id,
      name: layer.name,
      visible: layer.visible,
      running: layer.running,
      strokes: kept[i].map((s) => ({
        id: s.id,
        layer: s.layer,
        dynamic: s.dynamic,
        closed: s.closed,
        count: s.count,
        xy: f64(s.xy, 2 * s.count),
        width: f64(s.width, s.count),
        anchored: u8(s.anchored, s.count),
        rigid: u8(s.rigid, s.rigid.length),
        color: s.color,
        opacity: s.opacity,
        fill: s.fill,
        vertices: s.vertices && f64(s.vertices),
        texture: s.texture && { image: s.texture.image, uv: f64(s.texture.uv) },
        tint: s.tint && f64(s.tint),
        triangles: s.triangles && u32(s.triangles),
      })),
      brushes: layer.brushes.map((b) => ({ ...b, path: f64(b.path) })),
      particles: layer.particles.map((p) => ({ ...p })),
      forces: layer.forces.map((f) => ({ ...f, path: f64(f.path) })),
    })),
  };
}

type Packed = Float64Array | Uint8Array | Uint32Array;
interface Source {
  length: number;
  subarray(begin: number, end: number): ArrayLike<number>;
}

/** Copies arrays one after another into `into`, each returned as its own view. */
function packer<T extends Packed>(into: T): (from: Source, length?: number) => T {
  let at = 0;
  return (from, length = from.length) => {
    const view = into.subarray(at, at + length) as T;
    view.set(from.subarray(0, length));
    at += length;
    return view;
  };
}
