import { readImageHeader } from './imageHeader.ts';
import { BUILTIN_PARTICLES, type Layer, type Scene } from '../format/scene.ts';
import { SCENE_LIMITS as L } from '../format/sceneLimits.ts';
import type { SceneError } from '../format/sceneError.ts';
import { estimateSamples } from './checkSceneConsistency.ts';
import { MAX_PARTICLES_PER_BRUSH } from '../particles/energyBrush.ts';
import { meshesFills } from '../format/materials.ts';
import { INTERIOR_PITCH } from '../strokes/meshInterior.ts';
import { MAX_GRID_CELLS } from '../particles/particleGrid.ts';
import { SAMPLE_SPACING } from '../strokes/sampleStroke.ts';
import {
  MAX_MESH_VERTICES,
  MAX_STROKE_CAPACITY,
  MIN_STROKE_CAPACITY,
  STROKE_GROWTH,
} from '../strokes/strokeState.ts';
import { compileForces } from '../sim/staticForces.ts';

/**
 * What one step of a scene costs, estimated from the document before a world is
 * built (issue 15 item 3): the quantities the step's time and memory grow with, per
 * layer, and their sum weighted by what each costs on a machine of ours.
 *
 * - samples: each stroke's drawn samples, and a mesh's interior vertices
 *   (meshInterior.ts: a lattice of pitch 9 px over the fill, at most 4,096 a mesh),
 *   a mesh's dearer per vertex the larger it is (its rigidity solve);
 * - live particles: a brush keeps about L / (speed·interval) alive (L its path's
 *   length), at most MAX_PARTICLES_PER_BRUSH: a parked brush (speed near 0) its cap;
 *   and their particle grid's entries, one per cell a particle's disk reaches;
 * - influence: every sample meets the particles whose disks reach it, counted where
 *   the brushes' paths overlap most (densestReach), since the flow carries samples
 *   onto the paths; a custom field's particle weighs CUSTOM_FIELD_WEIGHT;
 * - forces: every sample meets every force of its layer, a steady wind the segments
 *   of one cell of its path's grid (staticForces.ts), on average;
 * - memory: the sample buffers, allocated at the capacity a line may grow to (×8 its
 *   drawn samples, at least 256, at most 8,192, never below its own), the meshes'
 *   factorizations, the particles and their grid, and the wind grids.
 *
 * Time is estimated as drawn, and grown: every line of a layer with brushes or
 * forces at its capacity (lines under a swirl reach it within 45 frames), the
 * influence and forces over all those samples. Memory from the capacity, which is
 * allocated at once. The per-unit costs are calibrated by scripts/cost-calibration.ts.
 */
export interface SceneCost {
  samples: number;
  meshVertices: number;
  particles: number;
  /** Entries of the particle grids: each particle is listed in every cell its disk reaches. */
  gridItems: number;
  influence: number;
  forceChecks: number;
  /** The estimated step as drawn, split by what it is spent on, seconds. */
  terms: Record<CostTerm, number>;
  /** Estimated time of one step on this project's machines, seconds: as drawn. */
  seconds: number;
  /**
   * The same once every line has grown to its capacity (chaotic flows stretch lines
   * and resampling adds samples, up to the cap of strokeState.ts), on layers with
   * brushes or forces, which are what stretch them.
   */
  worstSeconds: number;
  /** Estimated memory of the world, bytes. */
  bytes: number;
  /** The heaviest layer (index) and what weighs most in it, as drawn. */
  heaviest: { layer: number; term: CostTerm; seconds: number } | null;
  /** The same once lines have grown (worstSeconds'): the layer a grown refusal names. */
  heaviestGrown: { layer: number; term: CostTerm; seconds: number } | null;
}

export type CostTerm = 'samples' | 'particles' | 'influence' | 'forces';

/**
 * Seconds per unit of each term: medians measured on a 2-core machine of ours shared
 * with other work (load average 3–6), rounded up by about 1.5× so that a machine
 * that much slower still steps the worst accepted scene in about a second.
 * scripts/cost-calibration.ts prints estimate against measurement per term and per
 * scene; re-run it after a change to the step. The measured ranges per term are in
 * bench/NOTES.md. A mesh vertex costs more the larger the mesh (the rigidity solve
 * grows faster than the mesh: about n^1.2 per vertex, MESH_EXPONENT).
 */
const SECONDS_PER = {
  sample: 4e-7,
  /** Per vertex of a mesh at the mesh cap (MAX_MESH_VERTICES); smaller meshes by MESH_EXPONENT. */
  meshVertex: 3e-6,
  particle: 8e-7,
  /** Per entry of the particle grid: listed, then packed with its particle's copy. */
  gridItem: 1.5e-7,
  /** Per built-in particle reaching a sample (custom ones weigh CUSTOM_FIELD_WEIGHT). */
  pair: 2e-8,
  force: 8e-9,
} as const;
const MESH_EXPONENT = 1.2;
/** A custom field's lookup in its key-frame's grid, against a built-in field's arithmetic. */
const CUSTOM_FIELD_WEIGHT = 3;
/** Both sample buffers, about 10 numbers each per sample (strokeState.ts's Samples). */
const BYTES_PER_SAMPLE = 160;
const BYTES_PER_PARTICLE = 24 * 8;
const BYTES_PER_GRID_ENTRY = 4;
/**
 * A particle grid entry: its index (Int32) and the influence loop's copy of its
 * particle (8 Float64), each array allocated at twice the entries when it grows.
 */
const BYTES_PER_PARTICLE_GRID_ITEM = 2 * (4 + 8 * 8);
/**
 * A mesh's own memory per vertex, at the mesh cap: its rigidity and stretch
 * factorizations, banded, so growing as n·√n (measured: bench/NOTES.md).
 */
const BYTES_PER_MESH_VERTEX = 2000;
/** The interior lattice's pitch (meshInterior.ts) before it grows to fit, px. */
const INTERIOR_SPACING = INTERIOR_PITCH * SAMPLE_SPACING;
/** The area of one point of that triangular lattice: (√3/2)·h². */
const INTERIOR_CELL_AREA = (Math.sqrt(3) / 2) * (INTERIOR_SPACING * INTERIOR_SPACING);

export function sceneCost(scene: Scene): SceneCost {
  const cost: SceneCost = {
    samples: 0,
    meshVertices: 0,
    particles: 0,
    gridItems: 0,
    influence: 0,
    forceChecks: 0,
    terms: { samples: 0, particles: 0, influence: 0, forces: 0 },
    seconds: 0,
    worstSeconds: 0,
    bytes: 0,
    heaviest: null,
    heaviestGrown: null,
  };
  scene.layers.forEach((layer, i) => {
    const c = layerCost(layer, scene);
    cost.samples += c.samples;
    cost.meshVertices += c.meshVertices;
    cost.particles += c.particles;
    cost.gridItems += c.gridItems;
    cost.influence += c.influence;
    cost.forceChecks += c.forceChecks;
    cost.bytes += c.bytes;
    const lines = c.samples - c.meshOutline;
    const terms: Record<CostTerm, number> = {
      samples: lines * SECONDS_PER.sample + c.meshSeconds,
      particles: c.particles * SECONDS_PER.particle + c.gridItems * SECONDS_PER.gridItem,
      influence: c.influence * SECONDS_PER.pair,
      forces: c.forceChecks * SECONDS_PER.force,
    };
    const seconds = terms.samples + terms.particles + terms.influence + terms.forces;
    for (const t of Object.keys(terms) as CostTerm[]) cost.terms[t] += terms[t];
    cost.seconds += seconds;
    // Grown: every line at its capacity (meshes keep their vertices), and the
    // influence and forces over all those samples.
    const grown = c.deforms ? c.capacity / Math.max(1, c.samples + c.meshVertices) : 1;
    const grownLines = c.deforms ? c.lineCapacity : lines;
    const grownTerms: Record<CostTerm, number> = {
      samples: grownLines * SECONDS_PER.sample + c.meshSeconds,
      particles: terms.particles,
      influence: grown * terms.influence,
      forces: grown * terms.forces,
    };
    const grownSeconds =
      grownTerms.samples + grownTerms.particles + grownTerms.influence + grownTerms.forces;
    cost.worstSeconds += grownSeconds;
    if (!cost.heaviest || seconds > cost.heaviest.seconds)
      cost.heaviest = { layer: i, term: weightiest(terms), seconds };
    if (!cost.heaviestGrown || grownSeconds > cost.heaviestGrown.seconds)
      cost.heaviestGrown = { layer: i, term: weightiest(grownTerms), seconds: grownSeconds };
  });
  cost.bytes += textureBytes(scene);
  return cost;
}

/**
 * The scene's texture images decoded (RGBA), each distinct image once, by their
 * headers: they share the world's memory (up to 256 MiB by maxTotalImagePixels), so
 * the 1 GB bound holds for the two together. An image whose header cannot be read
 * counts nothing here (the loader refuses it).
 */
function textureBytes(scene: Scene): number {
  const seen = new Set<string>();
  let bytes = 0;
  for (const layer of scene.layers)
    for (const s of layer.strokes) {
      const url = s.texture?.image;
      if (!url || seen.has(url)) continue;
      seen.add(url);
      const header = readImageHeader(url);
      if (header.ok) bytes += header.width * header.height * 4;
    }
  return bytes;
}

function weightiest(terms: Record<CostTerm, number>): CostTerm {
  return (Object.keys(terms) as CostTerm[]).reduce((a, b) => (terms[b] > terms[a] ? b : a));
}

function layerCost(layer: Layer, scene: Scene) {
  const meshFills = meshesFills(layer);
  let samples = 0;
  let meshVertices = 0;
  let meshSeconds = 0;
  let meshOutline = 0;
  let meshBytes = 0;
  let capacity = 0;
  let lineCapacity = 0;
  // The layer's reach: its strokes and its brushes' paths, each widened by its size.
  const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
  const grow = (x: number, y: number, r: number) => {
    box.x0 = Math.min(box.x0, x - r);
    box.y0 = Math.min(box.y0, y - r);
    box.x1 = Math.max(box.x1, x + r);
    box.y1 = Math.max(box.y1, y + r);
  };
  /** Each stroke's samples and mesh vertices. */
  const strokeVertices: number[] = [];
  for (const s of layer.strokes) {
    const n = estimateSamples(s.points, s.closed);
    samples += n;
    strokeVertices.push(n);
    for (const [x, y] of s.points) grow(x, y, 0);
    if ((s.texture !== null || (s.fill !== null && meshFills)) && n >= 3) {
      const interior = Math.max(
        0,
        Math.floor(Math.min(MAX_MESH_VERTICES - n, polygonArea(s.points) / INTERIOR_CELL_AREA)),
      );
      meshVertices += interior;
      strokeVertices[strokeVertices.length - 1] += interior;
      // Its rigidity solve costs more per vertex the larger the mesh (a banded
      // factor whose band widens with it): measured per vertex as below.
      const v = n + interior;
      meshSeconds += v * SECONDS_PER.meshVertex * (v / MAX_MESH_VERTICES) ** MESH_EXPONENT;
      capacity += v;
      meshBytes += v * BYTES_PER_MESH_VERTEX * Math.sqrt(v / MAX_MESH_VERTICES);
      meshOutline += n;
    } else {
      // As strokeState.ts allocates it: never below the drawn samples (a stroke longer
      // than MAX_STROKE_CAPACITY samples keeps its own count).
      const cap = Math.max(
        n,
        Math.min(MAX_STROKE_CAPACITY, Math.max(MIN_STROKE_CAPACITY, STROKE_GROWTH * n)),
      );
      capacity += cap;
      lineCapacity += cap;
    }
  }
  let particles = 0;
  /** Per brush: live particles × their field's relative cost, disk radius, path box, length. */
  const brushes: BrushReach[] = [];
  for (const b of layer.brushes) {
    let len = 0;
    const pb = [Infinity, Infinity, -Infinity, -Infinity];
    for (let i = 0; i < b.path.length; i++) {
      const [x, y] = b.path[i];
      if (i > 0) len += Math.hypot(x - b.path[i - 1][0], y - b.path[i - 1][1]);
      pb[0] = Math.min(pb[0], x);
      pb[1] = Math.min(pb[1], y);
      pb[2] = Math.max(pb[2], x);
      pb[3] = Math.max(pb[3], y);
    }
    // One particle every `interval` frames (on average, however jittered), each living
    // until it has travelled the path: length / speed frames, on average over its
    // jittered speed v·(1 ± f) (E[1/v] = ln((1 + f)/(1 − f)) / 2f, without bound at
    // f = 1: the cap), less the first frame, whose move comes before it acts.
    const f = Math.min(b.randomness.speed, 1 - 1e-9);
    const slow = f > 1e-9 ? Math.log((1 + f) / (1 - f)) / (2 * f) : 1;
    const frames = (len * slow) / b.speed - 1;
    const live = Math.min(MAX_PARTICLES_PER_BRUSH, Math.ceil(Math.max(0, frames) / b.interval));
    const r = b.size * (1 + b.randomness.size);
    particles += live;
    const custom = !BUILTIN_PARTICLES.includes(b.particle as (typeof BUILTIN_PARTICLES)[number]);
    const weighted = live * (custom ? CUSTOM_FIELD_WEIGHT : 1);
    brushes.push({
      weighted,
      live,
      r,
      box: [pb[0] - r, pb[1] - r, pb[2] + r, pb[3] + r],
      length: len,
      path: b.path,
    });
    for (const [x, y] of b.path) grow(x, y, r);
  }
  // Where a stroke can be carried: along the brushes whose bands it lies in (their
  // particles move it, and stretch drags the rest of it after), so it is counted at
  // the densest place its drawn line crosses. Static forces and a motion script move
  // samples anywhere in the layer: then every sample counts at the layer's densest.
  const reach = reachGrid(brushes, box, scene);
  const anywhere = (layer.forces ?? []).length > 0 || layer.motion !== null;
  let influence = 0;
  if (reach) {
    layer.strokes.forEach((s, i) => {
      const d = anywhere ? reach.densest : densestAlong(reach, s.points, s.closed);
      influence += strokeVertices[i] * d;
    });
  }
  const gridItems = particleGridEntries(brushes, particles);

  let perSample = 0;
  let gridEntries = 0;
  for (const f of compileForces(layer.forces)) {
    perSample += 1;
    if (f.grid) {
      perSample += f.grid.items.length / (f.grid.cols * f.grid.rows);
      gridEntries += f.grid.items.length + f.grid.start.length;
    }
  }
  const forceChecks = (samples + meshVertices) * perSample;
  const bytes =
    capacity * BYTES_PER_SAMPLE +
    meshBytes +
    particles * BYTES_PER_PARTICLE +
    gridItems * BYTES_PER_PARTICLE_GRID_ITEM +
    gridEntries * BYTES_PER_GRID_ENTRY;
  const deforms = layer.brushes.length > 0 || (layer.forces ?? []).length > 0;
  return {
    samples,
    meshVertices,
    meshSeconds,
    meshOutline,
    lineCapacity,
    particles,
    gridItems,
    influence,
    forceChecks,
    bytes,
    capacity,
    deforms,
  };
}

/** What densestReach and particleGridEntries need of a brush. */
interface BrushReach {
  /** Live particles, × CUSTOM_FIELD_WEIGHT for a custom field. */
  weighted: number;
  live: number;
  /** Disk radius (with its size jitter), px. */
  r: number;
  /** The path's box widened by r: [x0, y0, x1, y1]. */
  box: number[];
  /** The path's length, px. */
  length: number;
  path: readonly (readonly number[])[];
}

/**
 * How many entries the layer's particle grid holds (particleGrid.ts): its cells are
 * the particles' mean radius wide, or the particles' span / 256 if that is more, and
 * each particle is listed in every cell its disk reaches, about π/4·(2r/cell + 1.5)² of
 * them. A mix of huge and tiny disks makes the huge ones reach thousands of cells.
 */
function particleGridEntries(brushes: readonly BrushReach[], particles: number): number {
  if (particles === 0) return 0;
  let sumR = 0;
  const span = [Infinity, Infinity, -Infinity, -Infinity];
  for (const b of brushes) {
    if (b.live === 0) continue;
    sumR += b.live * b.r;
    span[0] = Math.min(span[0], b.box[0]);
    span[1] = Math.min(span[1], b.box[1]);
    span[2] = Math.max(span[2], b.box[2]);
    span[3] = Math.max(span[3], b.box[3]);
  }
  const w = span[2] - span[0];
  const h = span[3] - span[1];
  const cell = Math.max(sumR / particles, Math.max(w, h) / MAX_GRID_CELLS, 1e-3);
  const cells = Math.min(MAX_GRID_CELLS, w / cell + 1) * Math.min(MAX_GRID_CELLS, h / cell + 1);
  let items = 0;
  for (const b of brushes) {
    items += b.live * Math.min(cells, (Math.PI / 4) * ((2 * b.r) / cell + 1.5) ** 2);
  }
  return items;
}

/** Cells per side of the grid on which densestReach adds up the brushes' particles. */
const REACH_CELLS = 64;

/**
 * How many particles (weighted by their field's cost) can reach one sample at the
 * densest place of the layer. Each brush's live particles are spread along its path
 * (length L), so a sample on the path meets those within r of it along the path:
 * live·min(1, 2r/L). The flow carries samples along the brushes, onto their paths
 * (a custom field holding lines to its brush: 81 particles in reach a sample, where
 * evenly spread samples would meet 10), so the samples are taken to sit where the
 * brushes' paths overlap most, not spread evenly over the layer (which made custom
 * particles over lines drawn across their paths far dearer than estimated). Paths are
 * added as their boxes widened by r on a coarse grid over the layer's reach (clipped
 * to the canvas and its size again on every side), with prefix sums: one box per
 * brush, whatever its path's length.
 */
function reachGrid(
  brushes: readonly BrushReach[],
  box: { x0: number; y0: number; x1: number; y1: number },
  scene: Scene,
): ReachGrid | null {
  if (brushes.length === 0) return null;
  const x0 = Math.max(box.x0, -scene.width);
  const y0 = Math.max(box.y0, -scene.height);
  const x1 = Math.min(box.x1, 2 * scene.width);
  const y1 = Math.min(box.y1, 2 * scene.height);
  const w = Math.max(1, x1 - x0);
  const h = Math.max(1, y1 - y0);
  // The particle grid tests every particle listed in a sample's cell, at least
  // span / MAX_GRID_CELLS wide (particleGrid.ts): tiny disks cost as if they were that
  // large, half a cell in radius.
  const minR = Math.max(w, h) / (2 * MAX_GRID_CELLS);
  const G = REACH_CELLS;
  const col = (x: number) => Math.min(G - 1, Math.max(0, Math.floor(((x - x0) / w) * G)));
  const row = (y: number) => Math.min(G - 1, Math.max(0, Math.floor(((y - y0) / h) * G)));
  /** Whole boxes, as a 2D difference array (prefix sums at the end). */
  const diff = new Float64Array((G + 1) * (G + 1));
  /** Paths drawn segment by segment, each cell once per brush (`stamp`). */
  const cells = new Float64Array(G * G);
  const stamp = new Int32Array(G * G);
  for (let i = 0; i < brushes.length; i++) {
    const b = brushes[i];
    if (b.weighted === 0) continue;
    if (b.box[2] < x0 || b.box[0] > x1 || b.box[3] < y0 || b.box[1] > y1) continue;
    const r = Math.max(b.r, minR);
    const density = b.weighted * Math.min(1, (2 * r) / b.length);
    // A curving path's box holds much that its band does not (and, with many brushes,
    // boxes overlap where paths do not): draw the band by its segments' boxes, unless
    // that would visit many more cells than the whole box has.
    const p = b.path;
    let work = 0;
    for (let k = 1; k < p.length; k++) {
      const wc = col(Math.max(p[k - 1][0], p[k][0]) + r) - col(Math.min(p[k - 1][0], p[k][0]) - r);
      const hc = row(Math.max(p[k - 1][1], p[k][1]) + r) - row(Math.min(p[k - 1][1], p[k][1]) - r);
      work += (wc + 1) * (hc + 1);
    }
    const c0 = col(b.box[0]);
    const c1 = col(b.box[2]);
    const r0 = row(b.box[1]);
    const r1 = row(b.box[3]);
    if (work > 4 * (c1 - c0 + 1) * (r1 - r0 + 1) + 64) {
      diff[r0 * (G + 1) + c0] += density;
      diff[r0 * (G + 1) + c1 + 1] -= density;
      diff[(r1 + 1) * (G + 1) + c0] -= density;
      diff[(r1 + 1) * (G + 1) + c1 + 1] += density;
      continue;
    }
    for (let k = 1; k < p.length; k++) {
      const a0 = col(Math.min(p[k - 1][0], p[k][0]) - r);
      const a1 = col(Math.max(p[k - 1][0], p[k][0]) + r);
      const b0 = row(Math.min(p[k - 1][1], p[k][1]) - r);
      const b1 = row(Math.max(p[k - 1][1], p[k][1]) + r);
      for (let y = b0; y <= b1; y++) {
        for (let x = a0; x <= a1; x++) {
          const c = y * G + x;
          if (stamp[c] === i + 1) continue;
          stamp[c] = i + 1;
          cells[c] += density;
        }
      }
    }
  }
  let densest = 0;
  const sums = new Float64Array(G + 1);
  for (let y = 0; y < G; y++) {
    let run = 0;
    for (let x = 0; x < G; x++) {
      run += diff[y * (G + 1) + x];
      sums[x] += run;
      cells[y * G + x] += sums[x];
      densest = Math.max(densest, cells[y * G + x]);
    }
  }
  return { cells, x0, y0, w, h, densest };
}

/** The particles reaching a sample, per cell of a layer's reach (reachGrid). */
interface ReachGrid {
  cells: Float64Array;
  x0: number;
  y0: number;
  w: number;
  h: number;
  densest: number;
}

/**
 * The densest cell a stroke's drawn line passes through, walked in steps of half a
 * cell (at least 1 px: the samples' budget bounds the walk to 1.2 M steps a scene).
 */
function densestAlong(
  g: ReachGrid,
  points: readonly (readonly number[])[],
  closed: boolean,
): number {
  const G = REACH_CELLS;
  const stepPx = Math.max(1, Math.min(g.w, g.h) / G / 2);
  let d = 0;
  const at = (x: number, y: number) => {
    const c = Math.min(G - 1, Math.max(0, Math.floor(((x - g.x0) / g.w) * G)));
    const r = Math.min(G - 1, Math.max(0, Math.floor(((y - g.y0) / g.h) * G)));
    d = Math.max(d, g.cells[r * G + c]);
  };
  const n = points.length;
  for (let i = 0; i < n; i++) {
    const [ax, ay] = points[i];
    at(ax, ay);
    if (i === n - 1 && !closed) break;
    const [bx, by] = points[(i + 1) % n];
    const steps = Math.ceil(Math.hypot(bx - ax, by - ay) / stepPx);
    for (let k = 1; k < steps; k++) at(ax + ((bx - ax) * k) / steps, ay + ((by - ay) * k) / steps);
  }
  return d;
}

function polygonArea(points: readonly (readonly number[])[]): number {
  let a = 0;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
    a += (points[j][0] + points[i][0]) * (points[j][1] - points[i][1]);
  }
  return Math.abs(a) / 2;
}

const TERM_WORDS: Record<CostTerm, string> = {
  samples: 'its strokes’ samples and mesh vertices',
  particles: 'its brushes’ live flow particles',
  influence: 'its flow particles reaching its samples',
  forces: 'its static forces over its samples',
};

/**
 * The cost model's verdict: an error past the hard limits (a step over about
 * `maxStepSeconds` or a world over `maxWorldBytes`), a warning past the soft ones,
 * naming the heaviest layer and what makes it heavy.
 */
export function costMessages(cost: SceneCost): { errors: SceneError[]; warnings: SceneError[] } {
  const errors: SceneError[] = [];
  const warnings: SceneError[] = [];
  // The layer named is the heaviest as drawn, unless only the grown estimate is over
  // its bound: a layer of many short lines under a brush is light as drawn and refused
  // grown, and naming the drawn-heaviest layer would send the artist to the wrong one.
  const hard = cost.seconds > L.maxStepSeconds || cost.worstSeconds > L.maxGrownStepSeconds;
  const grownFirst = hard
    ? cost.seconds <= L.maxStepSeconds
    : cost.seconds <= L.softStepSeconds && cost.worstSeconds > L.softGrownStepSeconds;
  const heaviest = grownFirst ? cost.heaviestGrown : cost.heaviest;
  const where = heaviest ? `layers[${heaviest.layer}]` : 'layers';
  const why = heaviest
    ? `; most of it is layer ${heaviest.layer}’s: ${TERM_WORDS[heaviest.term]}`
    : '';
  const figures = `about ${fmt(cost.samples + cost.meshVertices)} samples, ${fmt(cost.particles)} live flow particles`;
  const time = `about ${secs(cost.seconds)} as drawn, ${secs(cost.worstSeconds)} once its lines have grown`;
  if (
    cost.seconds > L.maxStepSeconds ||
    cost.worstSeconds > L.maxGrownStepSeconds ||
    cost.bytes > L.maxWorldBytes
  ) {
    errors.push({
      path: where,
      message: `the scene is too heavy to simulate: ${figures}; a step could take ${time}, and ${mb(cost.bytes)} (at most ${secs(L.maxStepSeconds)}, ${secs(L.maxGrownStepSeconds)} and ${mb(L.maxWorldBytes)} are allowed)${why}`,
    });
  } else if (
    cost.seconds > L.softStepSeconds ||
    cost.worstSeconds > L.softGrownStepSeconds ||
    cost.bytes > L.softWorldBytes
  ) {
    warnings.push({
      path: where,
      message: `the scene is heavy: ${figures}; a step may take ${time}, and ${mb(cost.bytes)}${why}`,
    });
  }
  return { errors, warnings };
}

const fmt = (n: number) => Math.round(n).toLocaleString('en-US');
const secs = (s: number) => (s < 1 ? `${Math.round(s * 1000)} ms` : `${s.toFixed(1)} s`);
const mb = (b: number) => `${Math.round(b / 2 ** 20)} MB`;
