/**
 * Scenes for the cost model's calibration (scripts/cost-calibration.ts) and its
 * tests (test/sceneCost.test.ts): each weighs on one term of sceneCost.ts, sized by
 * one number `k`, so that the heaviest size the model still accepts can be found
 * (`largestAccepted`) and measured. Every brush here crosses its path in 30 frames
 * (speed = path length / 30, emitting every frame), so its live particles reach the
 * model's steady state within a short warm-up instead of the 1,024 frames a parked
 * brush takes; the strokes lie across the brushes' paths, where particles reach them.
 */
import { parseSceneText } from '../../src/core/load/loadScene.ts';
import { sceneCost, type SceneCost } from '../../src/core/load/sceneCost.ts';
import type { Scene } from '../../src/core/format/scene.ts';

type Json = Record<string, unknown>;

export interface CostScene {
  name: string;
  /** The term it weighs on. */
  term: 'samples' | 'meshVertices' | 'particles' | 'influence' | 'forces' | 'bytes';
  /** The document for size k (k ≥ 1). */
  doc: (k: number) => Json;
  /** A size to calibrate at, small enough to step quickly. */
  calibrateAt: number;
  /** The largest size tried when looking for the limit. */
  maxK: number;
}

const W = 800;
const H = 600;
/** Frames a brush takes to cross its path. */
const CROSSING = 30;

function scene(layers: Json[], particles: Json[] = []): Json {
  return { format: 'energy-brushes-scene', version: 1, width: W, height: H, particles, layers };
}

function layer(id: string, strokes: Json[], brushes: Json[], over: Json = {}): Json {
  return { id, strokes, brushes, ...over };
}

/** `n` vertical lines 400 px long (67 samples each) spread over the canvas, anchored at the top. */
function lines(n: number, prefix = 's', length = 400): Json[] {
  return Array.from({ length: n }, (_, i) => {
    const x = 10 + ((i * 7.77) % (W - 20));
    const y = 100 + ((i * 3.1) % 100);
    return {
      id: `${prefix}${i}`,
      points: [
        [x, y],
        [x + 3, y + length / 2],
        [x, y + length],
      ],
      anchors: [[0, 0.02]],
    };
  });
}

/** A brush across the canvas at height y, crossing in CROSSING frames. */
function brush(id: string, y: number, over: Json = {}): Json {
  return {
    id,
    particle: 'smoke',
    path: [
      [0, y],
      [W, y],
    ],
    speed: W / CROSSING,
    interval: 1,
    size: 60,
    ...over,
  };
}

/** A custom particle at the resolution limit (64×64), 4 key-frames of a smooth field. */
function customParticle(id: string): Json {
  return {
    id,
    resolution: 64,
    keyframes: Array.from({ length: 4 }, (_, k) => ({
      lifetime: 8,
      field: Array.from({ length: 2 * 64 * 64 }, (_, i) => 0.5 * Math.sin(i * 0.01 + k)),
    })),
  };
}

export const COST_SCENES: readonly CostScene[] = [
  {
    // Lines under one swirl: stretch, bend, resampling, the turn limit per sample.
    name: 'lines: k × 1,000 lines of 67 samples, one swirl',
    term: 'samples',
    doc: (k) =>
      scene([layer('l', lines(1000 * k), [brush('b', 300, { particle: 'swirl', size: 200 })])]),
    calibrateAt: 1,
    maxK: 64,
  },
  {
    // Filled discs of radius 300 (meshed: about 4,000 vertices each, near the mesh cap;
    // a mesh's rigidity solve costs more per vertex the larger it is).
    name: 'meshes: k × 2 filled discs of radius 300',
    term: 'meshVertices',
    doc: (k) =>
      scene([
        layer(
          'l',
          Array.from({ length: 2 * k }, (_, i) => ({
            id: `m${i}`,
            closed: true,
            fill: '#8cf',
            points: Array.from({ length: 96 }, (_, j) => [
              400 + ((i * 61) % 100) + 300 * Math.cos((j / 96) * 2 * Math.PI),
              300 + ((i * 37) % 100) + 300 * Math.sin((j / 96) * 2 * Math.PI),
            ]),
          })),
          [brush('b', 300, { particle: 'swirl', size: 200 })],
        ),
      ]),
    calibrateAt: 2,
    maxK: 200,
  },
  {
    // Particles alone: 1,000 brushes a layer over k layers, no strokes.
    name: 'particles: k layers × 1,000 brushes, no strokes',
    term: 'particles',
    doc: (k) =>
      scene(
        Array.from({ length: k }, (_, l) =>
          layer(
            `l${l}`,
            [],
            Array.from({ length: 1000 }, (_, b) => brush(`b${l}_${b}`, 50 + (b % 500))),
          ),
        ),
      ),
    calibrateAt: 2,
    maxK: 64,
  },
  {
    // Built-in particles reaching lines: k × 4 smoke brushes of size 200 over 200 lines.
    name: 'influence: k × 4 smoke brushes of size 200 over 200 lines',
    term: 'influence',
    doc: (k) =>
      scene([
        layer(
          'l',
          lines(200),
          Array.from({ length: 4 * k }, (_, b) => brush(`b${b}`, 150 + (b % 300), { size: 200 })),
        ),
      ]),
    calibrateAt: 2,
    maxK: 250,
  },
  {
    // The same with custom particles at the resolution limit: a grid lookup per pair.
    name: 'custom influence: k × 4 custom brushes of size 200 over 200 lines',
    term: 'influence',
    doc: (k) =>
      scene(
        [
          layer(
            'l',
            lines(200),
            Array.from({ length: 4 * k }, (_, b) =>
              brush(`b${b}`, 150 + (b % 300), { size: 200, particle: `p${b % 4}` }),
            ),
          ),
        ],
        Array.from({ length: 4 }, (_, p) => customParticle(`p${p}`)),
      ),
    calibrateAt: 2,
    maxK: 250,
  },
  {
    // Steady winds with long paths over lines: the wind grid's segments per sample.
    name: 'forces: k × 2 winds of 1,000 points over 200 lines',
    term: 'forces',
    doc: (k) =>
      scene([
        layer('l', lines(200), [], {
          forces: Array.from({ length: 2 * k }, (_, f) => ({
            id: `w${f}`,
            kind: 'wind',
            size: 80,
            strength: 5,
            path: Array.from({ length: 1000 }, (_, i) => [
              (i * W) / 1000,
              300 + 200 * Math.sin(i / 50 + f),
            ]),
          })),
        }),
      ]),
    calibrateAt: 2,
    maxK: 50,
  },
  {
    // Memory: short lines, each allocated at the minimum capacity (256 samples).
    name: 'memory: k × 10,000 short lines',
    term: 'bytes',
    doc: (k) =>
      scene(
        Array.from({ length: k }, (_, l) =>
          layer(`l${l}`, lines(10_000, `s${l}_`, 6), [], { running: false }),
        ),
      ),
    calibrateAt: 1,
    maxK: 8,
  },
];

export type Verdict = { ok: true; scene: Scene; cost: SceneCost } | { ok: false; error: string };

/** The loader's verdict on a document. */
export function verdict(doc: Json): Verdict {
  const r = parseSceneText(JSON.stringify(doc));
  if (!r.ok) return { ok: false, error: `${r.errors[0].path}: ${r.errors[0].message}` };
  return { ok: true, scene: r.scene, cost: sceneCost(r.scene) };
}

/** The largest k ≤ maxK the loader accepts (bisection: cost grows with k), or 0. */
export function largestAccepted(s: CostScene): number {
  if (!verdict(s.doc(1)).ok) return 0;
  if (verdict(s.doc(s.maxK)).ok) return s.maxK;
  let lo = 1;
  let hi = s.maxK;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (verdict(s.doc(mid)).ok) lo = mid;
    else hi = mid;
  }
  return lo;
}
