import type { Frame } from '../core/index.ts';

export interface TraceFrame {
  frame: number;
  strokes: { id: string; layer: string; points: [number, number][] }[];
  particles: { brush: string; x: number; y: number; size: number; strength: number }[];
}

/** Decimals kept in traces: a thousandth of a pixel is far below what anyone sees. */
const DECIMALS = 3;
const FACTOR = 10 ** DECIMALS;

/** One frame of a `simulate` trace (DESIGN §4): every stroke's samples, every live particle. */
export function traceFrame(frame: Frame, index: number): TraceFrame {
  const strokes: TraceFrame['strokes'] = [];
  const particles: TraceFrame['particles'] = [];
  for (const layer of frame.layers) {
    for (const s of layer.strokes) {
      const points: [number, number][] = [];
      for (let i = 0; i < s.count; i++) points.push([round(s.xy[2 * i]), round(s.xy[2 * i + 1])]);
      strokes.push({ id: s.id, layer: s.layer, points });
    }
    for (const p of layer.particles) {
      particles.push({
        brush: p.brush,
        x: round(p.x),
        y: round(p.y),
        size: round(p.size),
        strength: round(p.strength),
      });
    }
  }
  return { frame: index, strokes, particles };
}

function round(v: number): number {
  // + 0 turns −0 into 0 so traces diff cleanly.
  return Math.round(v * FACTOR) / FACTOR + 0;
}
