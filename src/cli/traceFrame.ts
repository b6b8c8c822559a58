import { colord, extend } from 'colord';
import namesPlugin from 'colord/plugins/names';
import { TINT_STRIDE, type Frame, type StrokeView } from '../core/index.ts';

extend([namesPlugin]);

export interface TraceFrame {
  frame: number;
  strokes: {
    id: string;
    layer: string;
    points: [number, number][];
    /** Once particles tint the stroke: its line's shown [r, g, b] (0..255) and opacity per sample. */
    colors?: [number, number, number, number][];
  }[];
  particles: { brush: string; x: number; y: number; size: number; strength: number }[];
}

/** Decimals kept in traces: a thousandth of a pixel is far below what anyone sees. */
const DECIMALS = 3;
const FACTOR = 10 ** DECIMALS;

/**
 * One frame of a `simulate` trace: every stroke's samples, every live
 * particle; a stroke that tinting particles have touched also lists its colours.
 */
export function traceFrame(frame: Frame, index: number): TraceFrame {
  const strokes: TraceFrame['strokes'] = [];
  const particles: TraceFrame['particles'] = [];
  for (const layer of frame.layers) {
    for (const s of layer.strokes) {
      const points: [number, number][] = [];
      for (let i = 0; i < s.count; i++) points.push([round(s.xy[2 * i]), round(s.xy[2 * i + 1])]);
      const colors = sampleColors(s);
      strokes.push(
        colors
          ? { id: s.id, layer: s.layer, points, colors }
          : { id: s.id, layer: s.layer, points },
      );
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

/** The line's shown colour per sample under its colour state (frame.ts), or undefined without one. */
function sampleColors(s: StrokeView): [number, number, number, number][] | undefined {
  if (!s.tint) return undefined;
  const c = colord(s.color);
  if (!c.isValid()) return undefined;
  const own = { r: c.rgba.r / 255, g: c.rgba.g / 255, b: c.rgba.b / 255, a: c.rgba.a };
  const t = s.tint;
  const out: [number, number, number, number][] = [];
  for (let i = 0; i < s.count; i++) {
    const k = i * TINT_STRIDE;
    const m = t[k + 3];
    out.push([
      round(255 * (own.r * (1 - m) + t[k])),
      round(255 * (own.g * (1 - m) + t[k + 1])),
      round(255 * (own.b * (1 - m) + t[k + 2])),
      round(s.opacity * own.a * t[k + 4]),
    ]);
  }
  return out;
}

function round(v: number): number {
  // + 0 turns −0 into 0 so traces diff cleanly.
  return Math.round(v * FACTOR) / FACTOR + 0;
}
