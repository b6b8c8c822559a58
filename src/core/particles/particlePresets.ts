/**
 * Three flow particles shipped as presets (paper: "once designed, it could be reused
 * later"), among them the paper's explosion of Figure 16: each is kept as the sketch
 * a designer would draw — strokes per key-frame — and replayed through the same
 * deposit and projection as a sketch in the editor, so a preset opens in the
 * designer as raw sketch and projected field, like the user's own work.
 *
 * Local frame: +y is the particle's direction of travel, x to its side.
 */
import type { CustomParticle } from '../format/scene.ts';
import { depositStroke } from './sketchField.ts';
import { projectDivergenceFree } from '../math/projectDivergenceFree.ts';

type Pt = [number, number];

export interface PresetKeyframe {
  lifetime: number;
  /** Sketch strokes in local coordinates, each drawn from its first point to its last. */
  strokes: Pt[][];
}

export interface ParticlePreset {
  id: string;
  name: string;
  color: string;
  resolution: number;
  /** The soft radius the strokes were sketched with, local units. */
  radius: number;
  keyframes: PresetKeyframe[];
}

/** Parallel strokes from near the centre out along (dx, dy): a jet that emits one way. */
function jet(dx: number, dy: number): Pt[][] {
  const len = Math.hypot(dx, dy);
  const ux = dx / len;
  const uy = dy / len;
  return [-0.3, -0.15, 0, 0.15, 0.3].map((o) => [
    [-0.15 * ux - o * uy, -0.15 * uy + o * ux],
    [0.85 * ux - o * uy, 0.85 * uy + o * ux],
  ]);
}

/** Strokes forward (+y) that bend to one side (-1 left, +1 right): a flame leaning. */
function lean(side: number): Pt[][] {
  return [-0.4, -0.2, 0, 0.2, 0.4].map((o) =>
    Array.from({ length: 9 }, (_, k): Pt => {
      const t = k / 8;
      const y = -0.8 + 1.6 * t;
      return [o + side * 0.45 * t * t, y];
    }),
  );
}

/**
 * Bands across the particle's side, flowing forward and back in turn, shifted by
 * `phase` (0..1) of a band pair: played in turn, a stroke crossing the path ripples.
 * (A field of v(x) only is divergence-free already; the projection only trims the rim.)
 */
function bands(phase: number): Pt[][] {
  const out: Pt[][] = [];
  for (let m = -1; m <= 3; m++) {
    const x = -1 + (m + phase) * (2 / 3);
    if (Math.abs(x) > 0.9) continue;
    const s = m % 2 === 0 ? 1 : -1;
    out.push([
      [x, -0.9 * s],
      [x, 0.9 * s],
    ]);
  }
  return out;
}

export const PARTICLE_PRESETS: readonly ParticlePreset[] = [
  {
    // Figure 16: three layers emitting in different directions, each for a short lifetime.
    id: 'explosion',
    name: 'Explosion',
    color: '#e040a0',
    resolution: 24,
    radius: 0.22,
    keyframes: [
      { lifetime: 5, strokes: jet(-1, 0.35) },
      { lifetime: 5, strokes: jet(1, 0.35) },
      { lifetime: 5, strokes: jet(0, 1) },
    ],
  },
  {
    id: 'flicker',
    name: 'Flicker',
    color: '#f59e0b',
    resolution: 24,
    radius: 0.22,
    keyframes: [
      { lifetime: 4, strokes: lean(-1) },
      { lifetime: 4, strokes: lean(1) },
    ],
  },
  {
    id: 'ripple',
    name: 'Ripple',
    color: '#0ea5e9',
    resolution: 24,
    radius: 0.25,
    keyframes: [
      { lifetime: 4, strokes: bands(0) },
      { lifetime: 4, strokes: bands(1 / 3) },
      { lifetime: 4, strokes: bands(2 / 3) },
    ],
  },
];

/** A preset's raw sketch: its strokes deposited, not yet projected. */
export function presetSketch(preset: ParticlePreset): CustomParticle {
  const n = preset.resolution;
  return {
    id: preset.id,
    name: preset.name,
    color: preset.color,
    resolution: n,
    keyframes: preset.keyframes.map((k) => {
      const field = new Array<number>(2 * n * n).fill(0);
      for (const s of k.strokes) depositStroke(field, n, s, preset.radius);
      return { lifetime: k.lifetime, field };
    }),
    tint: null,
  };
}

/** A preset as a document's particle: each key-frame's sketch made divergence-free. */
export function presetParticle(preset: ParticlePreset): CustomParticle {
  const raw = presetSketch(preset);
  const n = raw.resolution;
  return {
    ...raw,
    keyframes: raw.keyframes.map((k) => ({
      lifetime: k.lifetime,
      field: roundField(projectDivergenceFree(k.field, n)),
    })),
  };
}

/**
 * A field as the document keeps it: six decimals (a saved particle is a few kB, not
 * tens), far below what the eye or the simulation's 0.1 time step can tell.
 */
export function roundField(field: ArrayLike<number>): number[] {
  return Array.from(field, (v) => Math.round(v * 1e6) / 1e6);
}
