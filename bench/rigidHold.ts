/**
 * Does painted rigidity hold (issue 23, items 1 and 2)? Two scenes and their figures:
 *
 * - V under a swirl: a line with a V drawn into it, anchored at its start, the first
 *   45 % (the V) painted rigid, a swirl of strength 0.1 and size 150 passing over it
 *   for 150 frames. Figure: the largest change of a pairwise distance inside the rigid
 *   run, |d′ᵢⱼ − dᵢⱼ| / dᵢⱼ over all pairs and frames, at layer rigidity 0, 0.5 and 1.
 * - Flag: the cloth of qualityScenes.ts (wind, Cloth material) with its pole-side
 *   quarter painted rigid (the outline ranges there), against the same flag with
 *   nothing painted. Figures: the region's distortion — the RMS distance of its
 *   vertices from the best rigid placement of their rest shape (2-D Procrustes), mean
 *   over frames 60–300 — and the free part's motion (mean vertex distance from rest).
 *
 *   npx tsx bench/rigidHold.ts
 */
import { pathToFileURL } from 'node:url';
import {
  compile,
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  step,
  type Scene,
  type World,
} from '../src/core/index.ts';
import { FLAG, flagScene } from './qualityScenes.ts';

/** The V's outline: two 100 px legs, then 244 px straight on, so the V is 45 % of it. */
export const V_POINTS: [number, number][] = [
  [300, 360],
  [360, 440],
  [420, 360],
  [664, 360],
];

/**
 * Scene of the V under a swirl at layer rigidity `rigidity`, anchored along its first
 * 3 % (several samples: the rigid run is welded to them, so it cannot turn) or, with
 * `pinned`, at its first sample only (the run turns about it).
 */
export function vSwirlScene(rigidity: number, pinned = false): Scene {
  const line = defaultStroke('v', V_POINTS);
  line.anchors = [[0, pinned ? 0 : 0.03]];
  line.rigid = [[0, 0.45]];
  const swirl = defaultBrush(
    'swirl',
    [
      [200, 400],
      [800, 400],
    ],
    'swirl',
  );
  swirl.strength = 0.1;
  swirl.size = 150;
  const layer = { ...defaultLayer('l', 'Line'), rigidity };
  layer.strokes = [line];
  layer.brushes = [swirl];
  return { ...emptyScene(), layers: [layer] };
}

/** Largest relative change of a pairwise distance inside the first rigid run, over `frames`. */
export function rigidRunDistortion(world: World, frames: number): number {
  const st = world.layers[0].strokes[0];
  const idx = (): number[] => {
    const out: number[] = [];
    for (let i = 0; i < st.count; i++) if (st.s.group[i] === 0) out.push(i);
    return out;
  };
  const rest = positions(st.s.xy, idx());
  let worst = 0;
  for (let f = 0; f < frames; f++) {
    step(world);
    const now = positions(st.s.xy, idx());
    if (now.length !== rest.length) return Infinity; // rigid samples are never resampled
    for (let a = 0; a < rest.length; a += 2) {
      for (let b = a + 2; b < rest.length; b += 2) {
        const d0 = Math.hypot(rest[b] - rest[a], rest[b + 1] - rest[a + 1]);
        const d = Math.hypot(now[b] - now[a], now[b + 1] - now[a + 1]);
        if (d0 > 1e-9) worst = Math.max(worst, Math.abs(d - d0) / d0);
      }
    }
  }
  return worst;
}

function positions(xy: Float64Array, idx: number[]): number[] {
  const out: number[] = [];
  for (const i of idx) out.push(xy[i * 2], xy[i * 2 + 1]);
  return out;
}

/** The flag's pole-side quarter as arc-length ranges of its outline (pole, bottom, top). */
export function poleQuarterRanges(): [number, number][] {
  const perimeter = 2 * (FLAG.width + FLAG.height);
  const quarter = FLAG.width / 4;
  return [
    [0, (FLAG.height + quarter) / perimeter],
    [(perimeter - quarter) / perimeter, 1],
  ];
}

/**
 * The cloth flag, its pole-side quarter painted rigid or not, at rigidity 0.7 (strength 0.1; the
 * Cloth recipe has none: with nothing painted it stiffens the whole cloth; an artist
 * who paints a region rigid raises it).
 */
export function paintedFlagScene(painted: boolean): Scene {
  const scene = flagScene();
  scene.layers[0].rigidity = 0.7;
  if (painted) scene.layers[0].strokes[0].rigid = poleQuarterRanges();
  return scene;
}

export interface FlagFigures {
  /** Mean RMS distance (px) of the quarter's vertices from their best rigid fit. */
  regionDistortion: number;
  /** Mean distance (px) of the other vertices from their rest places. */
  freeMotion: number;
}

/** Run a flag for `frames`, measuring over the frames after `from`. */
export function flagFigures(scene: Scene, frames = 300, from = 60): FlagFigures {
  const world = compile(scene);
  const st = world.layers[0].strokes[0];
  const home = st.s.home;
  const region: number[] = [];
  const rest: number[] = [];
  for (let i = 0; i < st.vertexCount; i++) {
    if (home[i * 2] <= FLAG.x + FLAG.width / 4) region.push(i);
    else rest.push(i);
  }
  let distortion = 0;
  let motion = 0;
  let n = 0;
  for (let f = 1; f <= frames; f++) {
    step(world);
    if (f <= from) continue;
    distortion += procrustesRms(home, st.s.xy, region);
    let m = 0;
    for (const i of rest)
      m += Math.hypot(st.s.xy[i * 2] - home[i * 2], st.s.xy[i * 2 + 1] - home[i * 2 + 1]);
    motion += m / rest.length;
    n++;
  }
  return { regionDistortion: distortion / n, freeMotion: motion / n };
}

/** RMS distance of xy[idx] from the rigid motion of rest[idx] that fits them best. */
export function procrustesRms(rest: Float64Array, xy: Float64Array, idx: number[]): number {
  let px = 0;
  let py = 0;
  let qx = 0;
  let qy = 0;
  for (const i of idx) {
    px += rest[i * 2];
    py += rest[i * 2 + 1];
    qx += xy[i * 2];
    qy += xy[i * 2 + 1];
  }
  px /= idx.length;
  py /= idx.length;
  qx /= idx.length;
  qy /= idx.length;
  let a = 0;
  let b = 0;
  for (const i of idx) {
    const x = rest[i * 2] - px;
    const y = rest[i * 2 + 1] - py;
    const u = xy[i * 2] - qx;
    const v = xy[i * 2 + 1] - qy;
    a += x * u + y * v;
    b += x * v - y * u;
  }
  const len = Math.hypot(a, b) || 1;
  const c = a / len;
  const s = b / len;
  let sum = 0;
  for (const i of idx) {
    const x = rest[i * 2] - px;
    const y = rest[i * 2 + 1] - py;
    const dx = qx + c * x - s * y - xy[i * 2];
    const dy = qy + s * x + c * y - xy[i * 2 + 1];
    sum += dx * dx + dy * dy;
  }
  return Math.sqrt(sum / idx.length);
}

function main(): void {
  const pct = (x: number) => `${(x * 100).toFixed(1)} %`;
  console.log('V under a swirl, 150 frames: largest pairwise-distance change in the rigid run');
  for (const pinned of [false, true]) {
    console.log(pinned ? '  pinned at its first sample:' : '  anchored along its first 3 %:');
    for (const r of [0, 0.5, 1]) {
      const d = rigidRunDistortion(compile(vSwirlScene(r, pinned)), 150);
      console.log(`    rigidity ${r}: ${pct(d)}`);
    }
  }
  console.log('Flag (Cloth), frames 60–300: pole-side quarter distortion, free-part motion');
  const plain = flagFigures(paintedFlagScene(false));
  const painted = flagFigures(paintedFlagScene(true));
  for (const [name, f] of [
    ['unpainted', plain],
    ['painted', painted],
  ] as const) {
    console.log(
      `  ${name}: distortion ${f.regionDistortion.toFixed(3)} px, free motion ${f.freeMotion.toFixed(2)} px`,
    );
  }
  console.log(
    `  painted/unpainted: distortion ${(painted.regionDistortion / plain.regionDistortion).toFixed(2)}, ` +
      `motion ${(painted.freeMotion / plain.freeMotion).toFixed(2)}`,
  );
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) main();
