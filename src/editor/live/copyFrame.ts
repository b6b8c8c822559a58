import type { Frame } from '../../core/index.ts';

/**
 * A frame as plain data: its own copies of the arrays (a frame views the world's,
 * which the next step overwrites), the lazy triangles resolved, so it can be kept
 * or posted between threads. The velocity field is a function of the live world's
 * particles and does not travel; it is the one part of a frame left out.
 */
export type FrameSnapshot = Omit<Frame, 'velocityAt'>;

/**
 * A copy as a frame the renderer can draw, for exports that show no velocity field:
 * the field stays with the live world, so it reads as zero here.
 */
export function drawableFrame(copy: FrameSnapshot): Frame {
  return {
    ...copy,
    velocityAt(_layer, _x, _y, out) {
      out.x = 0;
      out.y = 0;
    },
  };
}

/** The typed arrays of a copy, to transfer rather than clone between threads. */
export function frameBuffers(frame: FrameSnapshot): ArrayBufferLike[] {
  const out: ArrayBufferLike[] = [];
  for (const l of frame.layers) {
    for (const s of l.strokes) {
      out.push(s.xy.buffer, s.width.buffer, s.anchored.buffer, s.rigid.buffer);
      if (s.vertices) out.push(s.vertices.buffer);
      if (s.texture) out.push(s.texture.uv.buffer);
      if (s.tint) out.push(s.tint.buffer);
      if (s.triangles) out.push(s.triangles.buffer);
    }
    for (const b of l.brushes) out.push(b.path.buffer);
    for (const f of l.forces) out.push(f.path.buffer);
  }
  return out;
}

/** A frame with nothing in it: what a worker's tools see before its first copy arrives. */
export function emptyFrame(width: number, height: number): FrameSnapshot {
  return { frame: 0, width, height, background: '#ffffff', layers: [] };
}

/** With `strokes` false, the layers' strokes are left out (for a brush handle's hit test). */
export function copyFrame(frame: Frame, strokes = true): FrameSnapshot {
  return {
    frame: frame.frame,
    width: frame.width,
    height: frame.height,
    background: frame.background,
    layers: frame.layers.map((layer) => ({
      id: layer.id,
      name: layer.name,
      visible: layer.visible,
      running: layer.running,
      strokes: (strokes ? layer.strokes : []).map((s) => ({
        id: s.id,
        layer: s.layer,
        dynamic: s.dynamic,
        closed: s.closed,
        count: s.count,
        xy: s.xy.slice(0, 2 * s.count),
        width: s.width.slice(0, s.count),
        anchored: s.anchored.slice(0, s.count),
        rigid: s.rigid.slice(0, s.count),
        color: s.color,
        opacity: s.opacity,
        fill: s.fill,
        vertices: s.vertices && s.vertices.slice(),
        texture: s.texture && { image: s.texture.image, uv: s.texture.uv.slice() },
        tint: s.tint && s.tint.slice(),
        triangles: s.triangles && s.triangles.slice(),
      })),
      brushes: layer.brushes.map((b) => ({ ...b, path: b.path.slice() })),
      particles: layer.particles.map((p) => ({ ...p })),
      forces: layer.forces.map((f) => ({ ...f, path: f.path.slice() })),
    })),
  };
}
