/**
 * Deterministic benchmark scenes of a requested size: about `samples` initial samples
 * and `particles` live flow particles at steady state, on a `width`×`height` canvas.
 *
 * The canvas is tiled into one region per layer; each layer's strokes and brushes
 * stay in its region, so a sample meets as many particles as the scene's overall
 * density (particles per px²) says, whatever the layer count. Strokes are wavy lines
 * and blobs of fixed size distributions (their count, not their size, follows the
 * sample budget), so doubling the samples and the canvas area doubles the work per
 * kind of stroke instead of changing its shape.
 *
 * Every random number comes from the PRNG below, seeded from `seed`: the same spec
 * gives the same scene, byte for byte once saved.
 */
import type {
  CustomParticle,
  EnergyBrush,
  Layer,
  Point,
  Scene,
  Stroke,
} from '../src/core/index.ts';
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  projectDivergenceFree,
} from '../src/core/index.ts';

export interface BenchSceneSpec {
  /** Initial samples over all strokes (at 6 px of arc length each). */
  samples: number;
  /** Live flow particles at steady state, over all brushes. */
  particles: number;
  width?: number;
  height?: number;
  layers?: number;
  seed?: number;
}

/** Sampling distance of the core (SAMPLE_SPACING): samples ≈ length / 6. */
const SPACING = 6;
/** Live particles a brush carries, about; the brush count follows from it. */
const LIVE_PER_BRUSH = 20;
/** Brush particle radius range, px (the editor's default brush is 60). */
const SIZE_MIN = 30;
const SIZE_MAX = 60;
/** Drawn points along a stroke, px apart (a pen's rate, coarser than the samples). */
const POINT_STEP = 8;
const BRUSH_KINDS = ['wind', 'swirl', 'smoke', 'burst'] as const;
const CUSTOM_ID = 'burst';

/**
 * Stroke kinds and their share of the sample budget. Every constraint type appears:
 * anchors (ends of hair-like lines), rigid ranges (with and without an anchor), loops
 * (filled and not), and static strokes that never move.
 */
const STROKE_MIX = [
  { kind: 'free', share: 0.4 },
  { kind: 'anchored', share: 0.2 },
  { kind: 'rigid', share: 0.15 },
  { kind: 'filled', share: 0.12 },
  { kind: 'loop', share: 0.05 },
  { kind: 'static', share: 0.08 },
] as const;
type StrokeKind = (typeof STROKE_MIX)[number]['kind'];

const INK = ['#1d4ed8', '#0f766e', '#7c3aed', '#b45309', '#be123c', '#334155'];
const FILLS = ['#bfdbfe', '#99f6e4', '#ddd6fe', '#fde68a', '#fecdd3', '#e2e8f0'];

/** A scene with about `spec.samples` samples and `spec.particles` live particles. */
export function makeBenchScene(spec: BenchSceneSpec): Scene {
  const width = spec.width ?? 1280;
  const height = spec.height ?? 720;
  const layerCount = spec.layers ?? 2;
  const seed = spec.seed ?? 1;
  const rng = createPrng(seed);
  const [cols, rows] = tiling(layerCount, width, height);

  // Strength: a sample's displacement per frame stays about the same (≈ 1 px, from
  // t_g·e·r·|f| summed over the disks that overlap it) whatever the density, so the
  // strokes of a dense scene deform as much as a sparse one's instead of shredding,
  // and the sample count stays near the one asked for.
  const meanSize = (SIZE_MIN + SIZE_MAX) / 2;
  const overlap = (spec.particles * Math.PI * meanSize * meanSize) / (width * height);
  const strength = round(Math.min(1, 0.5 / Math.max(overlap, 1e-9)), 3);

  const scene = emptyScene();
  scene.width = width;
  scene.height = height;
  scene.seed = seed;
  scene.particles = [burstParticle()];

  let brushIndex = 0;
  const perLayerBrushes = Math.max(
    Math.ceil(BRUSH_KINDS.length / layerCount),
    Math.round(spec.particles / layerCount / LIVE_PER_BRUSH),
  );
  for (let l = 0; l < layerCount; l++) {
    const region: Region = {
      x: (l % cols) * (width / cols),
      y: Math.floor(l / cols) * (height / rows),
      w: width / cols,
      h: height / rows,
    };
    const layer: Layer = defaultLayer(`l${l + 1}`, `Layer ${l + 1}`);
    layer.stretch = 3 + (l % 3);
    layer.rigidity = 0.6;
    if (l === 0) layer.motion = circleMotion(8, 120);

    const budget = Math.round(spec.samples / layerCount);
    layer.strokes = makeStrokes(rng, region, budget, `l${l + 1}`, l);

    const live = spec.particles / layerCount;
    if (live > 0) {
      for (let b = 0; b < perLayerBrushes; b++) {
        const kind = BRUSH_KINDS[brushIndex % BRUSH_KINDS.length];
        layer.brushes.push(
          makeBrush(
            rng,
            region,
            kind,
            `b${brushIndex + 1}`,
            b,
            perLayerBrushes,
            live / perLayerBrushes,
            strength,
          ),
        );
        brushIndex++;
      }
    }
    scene.layers.push(layer);
  }
  return scene;
}

interface Region {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** cols×rows = n regions, choosing the factorization whose cells are closest to square. */
function tiling(n: number, width: number, height: number): [number, number] {
  let best: [number, number] = [n, 1];
  let bestScore = Infinity;
  for (let c = 1; c <= n; c++) {
    if (n % c !== 0) continue;
    const r = n / c;
    const score = Math.abs(Math.log(width / c / (height / r)));
    if (score < bestScore) {
      bestScore = score;
      best = [c, r];
    }
  }
  return best;
}

/**
 * Strokes for one layer until the sample budget is spent. The next stroke's kind is
 * the one furthest below its share, so the mix holds for small budgets too.
 */
function makeStrokes(
  rng: Prng,
  region: Region,
  budget: number,
  prefix: string,
  layer: number,
): Stroke[] {
  const used = new Map<StrokeKind, number>(STROKE_MIX.map((m) => [m.kind, 0]));
  const strokes: Stroke[] = [];
  let total = 0;
  while (total < budget) {
    let kind: StrokeKind = STROKE_MIX[0].kind;
    let lowest = Infinity;
    for (const m of STROKE_MIX) {
      const fill = used.get(m.kind)! / m.share;
      if (fill < lowest) {
        lowest = fill;
        kind = m.kind;
      }
    }
    const id = `${prefix}s${strokes.length + 1}`;
    const st = makeStroke(rng, region, kind, id, layer);
    const n = samplesOf(st);
    used.set(kind, used.get(kind)! + n);
    total += n;
    strokes.push(st);
  }
  return strokes;
}

function makeStroke(
  rng: Prng,
  region: Region,
  kind: StrokeKind,
  id: string,
  layer: number,
): Stroke {
  const closed = kind === 'filled' || kind === 'loop' || (kind === 'static' && rng() < 0.3);
  const points = closed ? blob(rng) : wavyLine(rng, 100 + rng() * 220, rng() < 0.5);
  place(rng, points, region);
  const st = defaultStroke(id, points);
  st.color = INK[(layer + Math.floor(rng() * 2)) % INK.length];
  st.width = round(2 + rng() * 2, 1);
  st.closed = closed;
  if (kind === 'filled' || (kind === 'static' && closed)) {
    st.fill = FILLS[(layer + Math.floor(rng() * 3)) % FILLS.length];
  }
  if (kind === 'static') st.dynamic = false;
  if (kind === 'anchored') {
    // Hair and grass: rooted at the start, some also held at the tip.
    st.anchors =
      rng() < 0.5
        ? [[0, 0.06]]
        : [
            [0, 0.06],
            [0.94, 1],
          ];
  }
  if (kind === 'rigid') {
    const a = round(0.15 + rng() * 0.45, 2);
    st.rigid = [[a, round(a + 0.25, 2)]];
    if (rng() < 0.5) st.anchors = [[0, 0.05]];
  }
  return st;
}

/** A line of `length` px along a random direction, with a sine wobble across it. */
function wavyLine(rng: Prng, length: number, pressure: boolean): Point[] {
  const angle = rng() * Math.PI * 2;
  const dx = Math.cos(angle);
  const dy = Math.sin(angle);
  const amp = 4 + rng() * 16;
  const wave = 40 + rng() * 80;
  const phase = rng() * Math.PI * 2;
  const n = Math.max(2, Math.round(length / POINT_STEP) + 1);
  const pts: Point[] = [];
  for (let i = 0; i < n; i++) {
    const s = (i / (n - 1)) * length;
    const off = amp * Math.sin((2 * Math.PI * s) / wave + phase);
    const x = s * dx - off * dy;
    const y = s * dy + off * dx;
    if (pressure) pts.push([x, y, round(0.4 + 0.6 * Math.sin((Math.PI * s) / length), 2)]);
    else pts.push([x, y]);
  }
  return pts;
}

/** A closed blob: a circle of radius 18–50 px with a few lobes. */
function blob(rng: Prng): Point[] {
  const radius = 18 + rng() * 32;
  const lobes = 3 + Math.floor(rng() * 4);
  const depth = 0.08 + rng() * 0.12;
  const phase = rng() * Math.PI * 2;
  const n = Math.max(8, Math.round((2 * Math.PI * radius) / POINT_STEP));
  const pts: Point[] = [];
  for (let i = 0; i < n; i++) {
    const a = (i / n) * Math.PI * 2;
    const r = radius * (1 + depth * Math.sin(lobes * a + phase));
    pts.push([r * Math.cos(a), r * Math.sin(a)]);
  }
  return pts;
}

/** Move the points to a uniformly random place whose bounding box lies in the region. */
function place(rng: Prng, pts: Point[], region: Region): void {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const p of pts) {
    minX = Math.min(minX, p[0]);
    maxX = Math.max(maxX, p[0]);
    minY = Math.min(minY, p[1]);
    maxY = Math.max(maxY, p[1]);
  }
  const freeX = Math.max(0, region.w - (maxX - minX));
  const freeY = Math.max(0, region.h - (maxY - minY));
  const ox = region.x + rng() * freeX - minX - Math.max(0, maxX - minX - region.w) / 2;
  const oy = region.y + rng() * freeY - minY - Math.max(0, maxY - minY - region.h) / 2;
  for (const p of pts) {
    p[0] = round(p[0] + ox, 1);
    p[1] = round(p[1] + oy, 1);
  }
}

/**
 * Brush `index` of `count` in a region. Smoke rises (bottom to top), spread across the
 * region's width; the others cross it left to right or back, spread over its height.
 * Interval and speed give the wanted steady-state live count:
 *   live ≈ pathLength / (speed · interval).
 */
function makeBrush(
  rng: Prng,
  region: Region,
  kind: (typeof BRUSH_KINDS)[number],
  id: string,
  index: number,
  count: number,
  live: number,
  strength: number,
): EnergyBrush {
  const vertical = kind === 'smoke';
  const along = vertical ? region.h : region.w;
  const across = vertical ? region.w : region.h;
  // Spread the brushes across the region, jittered within their lane.
  const lane = ((index + 0.25 + rng() * 0.5) / count) * across;
  const amp = 10 + rng() * 20;
  const wave = 150 + rng() * 150;
  const phase = rng() * Math.PI * 2;
  const reverse = !vertical && rng() < 0.5;
  const start = -0.05 * along;
  const end = 1.05 * along;
  const n = Math.max(2, Math.round((end - start) / 20) + 1);
  const path: [number, number][] = [];
  for (let i = 0; i < n; i++) {
    const a = start + ((end - start) * i) / (n - 1);
    const c = lane + amp * Math.sin((2 * Math.PI * a) / wave + phase);
    const x = vertical ? region.x + c : region.x + (reverse ? along - a : a);
    const y = vertical ? region.y + along - a : region.y + c;
    path.push([round(x, 1), round(y, 1)]);
  }
  const br = defaultBrush(id, path, kind);
  const length = polylineLength(path);
  let speed = 3 + rng() * 2;
  // The schema's shortest interval is 1 frame; a brush that must carry more goes slower.
  speed = Math.min(speed, length / live);
  br.speed = round(speed, 3);
  br.interval = round(Math.max(1, length / (br.speed * live)), 4);
  br.size = Math.round(SIZE_MIN + rng() * (SIZE_MAX - SIZE_MIN));
  br.strength = strength;
  br.clockwise = rng() < 0.5;
  // No randomness on speed (it would change the live count); emission times may vary,
  // their mean, and so the count, stays.
  br.randomness = { interval: 0.2, speed: 0, strength: 0.1, size: 0.1 };
  br.fade = { size: { in: 0.1, out: 0.15 }, strength: { in: 0, out: 0.1 } };
  return br;
}

/**
 * A custom particle of two key-frames: a forward jet, then a pair of counter-rotating
 * vortices. Each is the curl of a stream function windowed to vanish at r = 1, then
 * projected as the editor does when the user finishes sketching.
 */
function burstParticle(): CustomParticle {
  const n = 16;
  const jet = (x: number, y: number) => -x * Math.exp(-(x * x + y * y));
  const vortices = (x: number, y: number) => x * y * 2;
  return {
    id: CUSTOM_ID,
    name: 'Burst',
    color: '#e040a0',
    resolution: n,
    keyframes: [
      { lifetime: 30, field: curlField(jet, n) },
      { lifetime: 30, field: curlField(vortices, n) },
    ],
  };
}

function curlField(psi: (x: number, y: number) => number, n: number): number[] {
  const h = 1e-4;
  const windowed = (x: number, y: number) => {
    const w = Math.max(0, 1 - x * x - y * y);
    return psi(x, y) * w * w;
  };
  const field = new Array<number>(2 * n * n);
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const x = -1 + (2 * i) / (n - 1);
      const y = -1 + (2 * j) / (n - 1);
      field[(j * n + i) * 2] = (windowed(x, y + h) - windowed(x, y - h)) / (2 * h);
      field[(j * n + i) * 2 + 1] = -(windowed(x + h, y) - windowed(x - h, y)) / (2 * h);
    }
  }
  return Array.from(projectDivergenceFree(field, n), (v) => round(v, 4));
}

/** A looping circular sway of `radius` px over `period` frames. */
function circleMotion(radius: number, period: number): Layer['motion'] {
  const points: [number, number, number][] = [];
  for (let f = 0; f <= period; f += 10) {
    const a = (f / period) * Math.PI * 2;
    points.push([f, round(radius * Math.sin(a), 2), round(radius * (1 - Math.cos(a)), 2)]);
  }
  return { points, speed: 1 };
}

/**
 * The scene as JSON text: indented down to one line per stroke, brush and key-frame,
 * each of those compact. Half the size of `saveScene`'s point-per-line layout, which
 * matters for a 100k-sample file kept in the repository; `loadScene` reads either.
 */
export function sceneText(scene: Scene): string {
  return layout(scene, 0) + '\n';
}

function layout(v: unknown, depth: number): string {
  if (v === null || typeof v !== 'object' || depth >= 4) return JSON.stringify(v);
  const pad = '  '.repeat(depth + 1);
  const end = '  '.repeat(depth);
  if (Array.isArray(v)) {
    if (v.length === 0 || v.every((x) => x === null || typeof x !== 'object'))
      return JSON.stringify(v);
    return `[\n${v.map((x) => pad + layout(x, depth + 1)).join(',\n')}\n${end}]`;
  }
  const entries = Object.entries(v).filter(([, x]) => x !== undefined);
  return `{\n${entries.map(([k, x]) => `${pad}${JSON.stringify(k)}: ${layout(x, depth + 1)}`).join(',\n')}\n${end}}`;
}

/** The samples compile will make of a stroke (sampleStroke: a loop has no repeated end). */
export function samplesOf(st: Stroke): number {
  const pts = st.points;
  let len = polylineLength(pts.map((p) => [p[0], p[1]]));
  if (st.closed && pts.length > 1) {
    const a = pts[0];
    const b = pts[pts.length - 1];
    len += Math.hypot(a[0] - b[0], a[1] - b[1]);
  }
  const pairs = Math.max(1, Math.round(len / SPACING));
  return st.closed && pairs >= 3 ? pairs : pairs + 1;
}

function polylineLength(pts: readonly (readonly number[])[]): number {
  let len = 0;
  for (let i = 1; i < pts.length; i++) {
    len += Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
  }
  return len;
}

function round(v: number, digits: number): number {
  const k = 10 ** digits;
  return Math.round(v * k) / k;
}

type Prng = () => number;

/** mulberry32, seeded: uniform in [0, 1). The bench's own, so the core's can change freely. */
function createPrng(seed: number): Prng {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
