import { BUILTIN_PARTICLES, type Layer, type Scene } from './scene.ts';
import { SCENE_LIMITS as L } from './sceneLimits.ts';
import type { SceneError } from './sceneError.ts';
import { estimateSamples } from './checkSceneConsistency.ts';
import { MAX_PARTICLES_PER_BRUSH } from './energyBrush.ts';
import { meshesFills } from './materials.ts';
import {
  MAX_MESH_VERTICES,
  MAX_STROKE_CAPACITY,
  MIN_STROKE_CAPACITY,
  STROKE_GROWTH,
} from './strokeState.ts';
import { compileForces } from './staticForces.ts';

/**
 * What one step of a scene costs, estimated from the document before a world is
 * built (issue 15 item 3): the quantities the step's time and memory grow with, per
 * layer, and their sum weighted by what each costs on a machine of ours.
 *
 * - samples: each stroke's drawn samples, and a mesh's interior vertices
 *   (meshInterior.ts: a lattice of pitch 9 px over the fill, at most 4,096 a mesh);
 * - live particles: a brush keeps about L / (speed·interval) alive (L its path's
 *   length), at most MAX_PARTICLES_PER_BRUSH: a parked brush (speed near 0) its cap;
 * - influence: every sample meets the particles whose disks reach it; with the
 *   layer's particles spread over its reach, that is samples × particles × the share
 *   of the reach one disk covers (at most 1);
 * - forces: every sample meets every force of its layer, a steady wind the segments
 *   of one cell of its path's grid (staticForces.ts), on average;
 * - memory: the sample buffers, allocated at the capacity a line may grow to (×8 its
 *   drawn samples, at least 256, at most 8,192), the particles, and the wind grids.
 *
 * Time is estimated from the drawn samples (a line that grows costs more later; its
 * growth is capped), memory from the capacity, which is allocated at once.
 */
export interface SceneCost {
  samples: number;
  meshVertices: number;
  particles: number;
  influence: number;
  forceChecks: number;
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
  /** The heaviest layer (index) and what weighs most in it. */
  heaviest: { layer: number; term: CostTerm; seconds: number } | null;
}

export type CostTerm = 'samples' | 'particles' | 'influence' | 'forces';

/**
 * Seconds per unit of each term, measured on a 2-core machine of ours while others
 * used it too (scripts/hostile-corpus.ts and its scenes; rounded up): a line's
 * sample (stretch, rigidity, resampling: bench's medium scene, 42 ms a step), a mesh
 * vertex (its as-rigid-as-possible solve: 100 filled circles of 4,096 vertices, 4.3 s),
 * a live particle (moving it and listing it in the grid), a sample meeting a particle
 * (one field evaluation), a sample meeting a wind's segment or a force.
 */
const SECONDS_PER = {
  samples: 2e-6,
  meshVertices: 1e-5,
  particles: 2.5e-6,
  influence: 1e-8,
  forces: 2e-8,
} as const;
/** Both sample buffers, about 10 numbers each per sample (strokeState.ts's Samples). */
const BYTES_PER_SAMPLE = 160;
const BYTES_PER_PARTICLE = 24 * 8;
const BYTES_PER_GRID_ENTRY = 4;

export function sceneCost(scene: Scene): SceneCost {
  const cost: SceneCost = {
    samples: 0,
    meshVertices: 0,
    particles: 0,
    influence: 0,
    forceChecks: 0,
    seconds: 0,
    worstSeconds: 0,
    bytes: 0,
    heaviest: null,
  };
  scene.layers.forEach((layer, i) => {
    const c = layerCost(layer, scene);
    cost.samples += c.samples;
    cost.meshVertices += c.meshVertices;
    cost.particles += c.particles;
    cost.influence += c.influence;
    cost.forceChecks += c.forceChecks;
    cost.bytes += c.bytes;
    const terms: Record<CostTerm, number> = {
      samples: c.samples * SECONDS_PER.samples + c.meshVertices * SECONDS_PER.meshVertices,
      particles: c.particles * SECONDS_PER.particles,
      influence: c.influence * SECONDS_PER.influence,
      forces: c.forceChecks * SECONDS_PER.forces,
    };
    const seconds = terms.samples + terms.particles + terms.influence + terms.forces;
    cost.seconds += seconds;
    const grown = c.deforms ? c.capacity / Math.max(1, c.samples + c.meshVertices) : 1;
    cost.worstSeconds += grown * (terms.samples + terms.influence + terms.forces) + terms.particles;
    const term = (Object.keys(terms) as CostTerm[]).reduce((a, b) => (terms[b] > terms[a] ? b : a));
    if (!cost.heaviest || seconds > cost.heaviest.seconds)
      cost.heaviest = { layer: i, term, seconds };
  });
  return cost;
}

function layerCost(layer: Layer, scene: Scene) {
  const meshFills = meshesFills(layer);
  let samples = 0;
  let meshVertices = 0;
  let capacity = 0;
  // The layer's reach: its strokes and its brushes' paths, each widened by its size.
  const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
  const grow = (x: number, y: number, r: number) => {
    box.x0 = Math.min(box.x0, x - r);
    box.y0 = Math.min(box.y0, y - r);
    box.x1 = Math.max(box.x1, x + r);
    box.y1 = Math.max(box.y1, y + r);
  };
  for (const s of layer.strokes) {
    const n = estimateSamples(s.points, s.closed);
    samples += n;
    for (const [x, y] of s.points) grow(x, y, 0);
    if ((s.texture !== null || (s.fill !== null && meshFills)) && n >= 3) {
      const interior = Math.min(
        MAX_MESH_VERTICES - n,
        polygonArea(s.points) / ((Math.sqrt(3) / 2) * 81),
      );
      meshVertices += Math.max(0, Math.floor(interior));
      capacity += n + Math.max(0, interior);
    } else {
      capacity += Math.min(MAX_STROKE_CAPACITY, Math.max(MIN_STROKE_CAPACITY, STROKE_GROWTH * n));
    }
  }
  let particles = 0;
  /** Per brush: live particles × their field's relative cost, and disk radius. */
  const reaches: [number, number][] = [];
  for (const b of layer.brushes) {
    let len = 0;
    for (let i = 1; i < b.path.length; i++) {
      len += Math.hypot(b.path[i][0] - b.path[i - 1][0], b.path[i][1] - b.path[i - 1][1]);
    }
    const live = Math.min(MAX_PARTICLES_PER_BRUSH, Math.ceil(len / (b.speed * b.interval)) + 1);
    const r = b.size * (1 + b.randomness.size);
    particles += live;
    // A custom particle's field is a bilinear lookup in its key-frame's grid: measured
    // about 3× a built-in field's cost (4 custom particles at the field limit, 2.3 s a
    // step at frame 150), so its particles count thrice.
    const weight = BUILTIN_PARTICLES.includes(b.particle as (typeof BUILTIN_PARTICLES)[number])
      ? 1
      : 3;
    reaches.push([weight * live, r]);
    for (const [x, y] of b.path) grow(x, y, r);
  }
  // Clipped to the canvas and its size again on every side: far-off strokes warn
  // (strokesFarOutside.ts) and must not make the layer look sparse.
  const w = Math.min(box.x1, 2 * scene.width) - Math.max(box.x0, -scene.width);
  const h = Math.min(box.y1, 2 * scene.height) - Math.max(box.y0, -scene.height);
  const area = Math.max(1, w) * Math.max(1, h);
  // Each particle reaches the share of the reach its disk covers, at most all of it.
  let reached = 0;
  for (const [weighted, r] of reaches) reached += weighted * Math.min(1, (Math.PI * r * r) / area);
  const influence = (samples + meshVertices) * reached;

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
    particles * BYTES_PER_PARTICLE +
    gridEntries * BYTES_PER_GRID_ENTRY;
  const deforms = layer.brushes.length > 0 || (layer.forces ?? []).length > 0;
  return { samples, meshVertices, particles, influence, forceChecks, bytes, capacity, deforms };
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
  const where = cost.heaviest ? `layers[${cost.heaviest.layer}]` : 'layers';
  const why = cost.heaviest
    ? `; most of it is layer ${cost.heaviest.layer}’s: ${TERM_WORDS[cost.heaviest.term]}`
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
