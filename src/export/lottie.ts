import { colord, extend } from 'colord';
import namesPlugin from 'colord/plugins/names';
import type { Frame } from '../core/index.ts';

extend([namesPlugin]);

/**
 * Lottie export: the animation baked into a Lottie (bodymovin 5) JSON file. Each
 * stroke is a shape layer whose path is key-framed on every exported frame; its
 * line is a Lottie stroke, its fill a Lottie fill; the scene's background is a solid
 * layer at the bottom. Lottie interpolates a path only between key-frames of the
 * same vertex count, and our strokes are resampled as they move, so each stroke's
 * polyline is re-sampled on every frame to one count by arc length, a vertex every
 * three samples, with curves through them.
 *
 * What Lottie cannot say is left out, with a warning: a line's varying width (pen
 * pressure) becomes its mean width; textured strokes are not exported.
 */
export interface LottieOptions {
  fps: number;
  /** Output px per scene px. */
  scale: number;
  name?: string;
  /** Paint the scene's background colour (a solid layer); false leaves it transparent. */
  background?: boolean;
}

export interface LottieResult {
  json: LottieAnimation;
  warnings: string[];
}

/** The subset of the Lottie format written here. */
export interface LottieAnimation {
  v: string;
  fr: number;
  ip: number;
  op: number;
  w: number;
  h: number;
  nm: string;
  ddd: 0;
  assets: [];
  layers: LottieLayer[];
}

type LottieLayer = Record<string, unknown>;

/** Vertices per stroke at most: enough for a smooth outline, a bounded file. */
const MAX_VERTICES = 240;
/** Samples (6 px apart) per path vertex. */
const SAMPLES_PER_VERTEX = 3;
/** A turn sharper than this (cosine) keeps its corner: no curve through it. */
const CORNER_COS = 0.5;

interface Track {
  layer: string;
  id: string;
  closed: boolean;
  color: string;
  fill: string | null;
  opacity: number;
  width: number;
  /** Per frame, the polyline [x0, y0, …] in output px. */
  polylines: Float64Array[];
  maxCount: number;
}

/** Collects frames one by one (each valid only until the next step), then writes the file. */
export function createLottieBuilder(options: LottieOptions) {
  const tracks = new Map<string, Track>();
  const order: string[] = [];
  const warnings = new Set<string>();
  let frames = 0;
  let size = { width: 0, height: 0, background: '#ffffff' };

  return {
    add(frame: Frame): void {
      size = { width: frame.width, height: frame.height, background: frame.background };
      for (const layer of frame.layers) {
        if (!layer.visible) continue;
        for (const s of layer.strokes) {
          if (s.texture) {
            warnings.add(`textured stroke ${s.id} is left out: Lottie has no mesh warp`);
            continue;
          }
          const key = `${layer.id}/${s.id}`;
          let t = tracks.get(key);
          if (!t) {
            let w = 0;
            let varying = false;
            for (let i = 0; i < s.count; i++) {
              w += s.width[i];
              varying ||= s.width[i] !== s.width[0];
            }
            if (varying) warnings.add(`stroke ${s.id}: its varying width is drawn at its mean`);
            t = {
              layer: layer.id,
              id: s.id,
              closed: s.closed,
              color: s.color,
              fill: s.fill,
              opacity: s.opacity,
              width: (s.count > 0 ? w / s.count : 1) * options.scale,
              polylines: [],
              maxCount: 0,
            };
            tracks.set(key, t);
            order.push(key);
          }
          const p = new Float64Array(2 * s.count);
          for (let i = 0; i < 2 * s.count; i++) p[i] = s.xy[i] * options.scale;
          t.polylines[frames] = p;
          t.maxCount = Math.max(t.maxCount, s.count);
        }
      }
      frames++;
    },

    finish(): LottieResult {
      const w = Math.round(size.width * options.scale);
      const h = Math.round(size.height * options.scale);
      // Lottie draws its first layer on top: the last stroke drawn comes first.
      const layers: LottieLayer[] = order
        .slice()
        .reverse()
        .map((key, i) => strokeLayer(tracks.get(key)!, i + 1, frames));
      if (options.background !== false) {
        layers.push(solidLayer(layers.length + 1, w, h, size.background, frames));
      }
      return {
        json: {
          v: '5.7.4',
          fr: options.fps,
          ip: 0,
          op: frames,
          w,
          h,
          nm: options.name ?? 'Energy Brushes',
          ddd: 0,
          assets: [],
          layers,
        },
        warnings: [...warnings],
      };
    },
  };
}

function strokeLayer(t: Track, index: number, frames: number): LottieLayer {
  // A vertex every few samples, joined by curves through them (Catmull-Rom), is the
  // same line at a third of the file.
  const n = Math.max(2, Math.min(MAX_VERTICES, Math.ceil(t.maxCount / SAMPLES_PER_VERTEX) + 1));
  const keys: Record<string, unknown>[] = [];
  for (let f = 0; f < frames; f++) {
    const poly = t.polylines[f];
    if (!poly) continue;
    const v = resample(poly, n, t.closed);
    const shape = { ...smoothTangents(v, t.closed), v, c: t.closed };
    // Linear in-between, so a player at another rate moves the line evenly.
    keys.push(
      f < frames - 1
        ? { t: f, s: [shape], i: { x: [1], y: [1] }, o: { x: [0], y: [0] } }
        : { t: f, s: [shape] },
    );
  }
  const items: Record<string, unknown>[] = [{ ty: 'sh', nm: 'path', ks: { a: 1, k: keys } }];
  items.push({
    ty: 'st',
    nm: 'line',
    c: { a: 0, k: rgba(t.color) },
    o: { a: 0, k: opacityPercent(t.color, t.opacity) },
    w: { a: 0, k: round(t.width) },
    lc: 2,
    lj: 2,
    ml: 4,
  });
  if (t.fill) {
    items.push({
      ty: 'fl',
      nm: 'fill',
      c: { a: 0, k: rgba(t.fill) },
      o: { a: 0, k: opacityPercent(t.fill, t.opacity) },
      r: 1,
    });
  }
  items.push(groupTransform());
  return {
    ddd: 0,
    ind: index,
    ty: 4,
    nm: `${t.layer}/${t.id}`,
    sr: 1,
    ks: layerTransform(),
    ao: 0,
    ip: 0,
    op: frames,
    st: 0,
    bm: 0,
    shapes: [{ ty: 'gr', nm: t.id, it: items }],
  };
}

function solidLayer(index: number, w: number, h: number, color: string, frames: number) {
  return {
    ddd: 0,
    ind: index,
    ty: 1,
    nm: 'background',
    sr: 1,
    ks: layerTransform(),
    ao: 0,
    sw: w,
    sh: h,
    sc: colord(color).toHex().slice(0, 7),
    ip: 0,
    op: frames,
    st: 0,
    bm: 0,
  };
}

const still = (k: unknown) => ({ a: 0, k });

function layerTransform() {
  return {
    o: still(100),
    r: still(0),
    p: still([0, 0, 0]),
    a: still([0, 0, 0]),
    s: still([100, 100, 100]),
  };
}

function groupTransform() {
  return {
    ty: 'tr',
    p: still([0, 0]),
    a: still([0, 0]),
    s: still([100, 100]),
    r: still(0),
    o: still(100),
    sk: still(0),
    sa: still(0),
  };
}

/**
 * n points spaced evenly by arc length along the polyline (the closing segment
 * included when closed), first on the first sample, so every frame's path has
 * the same vertex count.
 */
export function resample(poly: Float64Array, n: number, closed: boolean): [number, number][] {
  const count = poly.length >> 1;
  if (count === 0) return Array.from({ length: n }, () => [0, 0]);
  const segments = closed && count > 2 ? count : count - 1;
  const cum = new Float64Array(segments + 1);
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % count;
    cum[i + 1] = cum[i] + Math.hypot(poly[2 * j] - poly[2 * i], poly[2 * j + 1] - poly[2 * i + 1]);
  }
  const total = cum[segments];
  const out: [number, number][] = [];
  // A closed path returns to its start by itself: its n points leave the last gap open.
  const steps = closed ? n : n - 1;
  let seg = 0;
  for (let k = 0; k < n; k++) {
    const d = total === 0 ? 0 : (total * k) / steps;
    while (seg < segments - 1 && cum[seg + 1] < d) seg++;
    const j = (seg + 1) % count;
    const len = cum[seg + 1] - cum[seg];
    const u = len > 0 ? (d - cum[seg]) / len : 0;
    const x = poly[2 * seg] + u * (poly[2 * j] - poly[2 * seg]);
    const y = poly[2 * seg + 1] + u * (poly[2 * j + 1] - poly[2 * seg + 1]);
    out.push([round(x, 1), round(y, 1)]);
  }
  return out;
}

/**
 * Bézier handles (relative to their vertex, as Lottie has them) for a curve through
 * the vertices: ±(next − previous)/6, Catmull-Rom's; none at an open line's ends
 * and at sharp corners.
 */
function smoothTangents(
  v: [number, number][],
  closed: boolean,
): { i: [number, number][]; o: [number, number][] } {
  const n = v.length;
  const i: [number, number][] = [];
  const o: [number, number][] = [];
  for (let k = 0; k < n; k++) {
    const a = closed ? v[(k - 1 + n) % n] : v[k - 1];
    const c = closed ? v[(k + 1) % n] : v[k + 1];
    const b = v[k];
    if (!a || !c) {
      i.push([0, 0]);
      o.push([0, 0]);
      continue;
    }
    const ux = b[0] - a[0];
    const uy = b[1] - a[1];
    const wx = c[0] - b[0];
    const wy = c[1] - b[1];
    const cos = (ux * wx + uy * wy) / (Math.hypot(ux, uy) * Math.hypot(wx, wy) || 1);
    if (cos < CORNER_COS) {
      i.push([0, 0]);
      o.push([0, 0]);
      continue;
    }
    const tx = (c[0] - a[0]) / 6;
    const ty = (c[1] - a[1]) / 6;
    o.push([round(tx, 1), round(ty, 1)]);
    i.push([round(-tx, 1), round(-ty, 1)]);
  }
  return { i, o };
}

/** A CSS colour as Lottie's [r, g, b, 1], 0..1. */
function rgba(css: string): [number, number, number, number] {
  const { r, g, b } = colord(css).toRgb();
  return [round(r / 255, 4), round(g / 255, 4), round(b / 255, 4), 1];
}

/** Opacity in percent: the stroke's, times the colour's own alpha. */
function opacityPercent(css: string, opacity: number): number {
  return round(100 * Math.max(0, Math.min(1, opacity)) * colord(css).alpha(), 2);
}

function round(v: number, digits = 2): number {
  const f = 10 ** digits;
  return Math.round(v * f) / f;
}
