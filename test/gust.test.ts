/**
 * Gust (energyBrush.ts, gustFactor): a brush's particles are emitted with their
 * strength scaled by 1 + gust·(0.6·sin(φ₀ + ω₀t) + 0.4·sin(φ₁ + ω₁t)), two swells of
 * 2.9 s and 4.7 s whose phases come from the brush's id and the scene's seed.
 */
import { describe, expect, it } from 'vitest';
import {
  compile,
  frameOf,
  loadScene,
  step,
  type EnergyBrush,
  type Scene,
  type World,
} from '../src/core/index.ts';
import { compileBrush, gustFactor, type BrushState } from '../src/core/particles/energyBrush.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

/** A wind brush along a 2000 px path (no particle reaches its end in 600 frames). */
function longWind(over: Partial<EnergyBrush> = {}): EnergyBrush {
  return brush({
    path: [
      [0, 200],
      [2000, 200],
    ],
    ...over,
  });
}

function windScene(brushes: EnergyBrush[], over: Partial<Scene> = {}): Scene {
  return scene({
    width: 800,
    height: 400,
    layers: [
      layer({
        strokes: [stroke({ points: line(100, 700, 200), anchors: [[0, 0.05]] })],
        brushes,
      }),
    ],
    ...over,
  });
}

/** A brush compiled for a scene of `seed` and `fps`. */
function compiled(id: string, seed = 1, fps = 60, over: Partial<EnergyBrush> = {}): BrushState {
  return compileBrush(scene({ seed, fps }), longWind({ id, ...over }), new Map());
}

/** The factor over frames 0 … frames − 1. */
function factors(br: BrushState, gust: number, frames: number): Float64Array {
  const out = new Float64Array(frames);
  for (let t = 0; t < frames; t++) out[t] = gustFactor(br, gust, t);
  return out;
}

/** The first index at which two arrays of doubles differ in their bits, or −1. */
function firstDifference(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return Math.min(a.length, b.length);
  const ua = new Uint32Array(a.buffer, a.byteOffset, a.length * 2);
  const ub = new Uint32Array(b.buffer, b.byteOffset, b.length * 2);
  for (let i = 0; i < ua.length; i++) if (ua[i] !== ub[i]) return i >> 1;
  return -1;
}

/** Stroke positions and the live particles' state, end to end. */
function state(w: World): Float64Array {
  const out: number[] = [];
  for (const l of w.layers) {
    for (const st of l.strokes) out.push(...st.s.xy.subarray(0, st.count * 2));
    const p = l.particles;
    for (let i = 0; i < p.count; i++)
      out.push(p.x[i], p.y[i], p.strength[i], p.speed[i], p.size[i]);
  }
  return Float64Array.from(out);
}

describe('gustFactor', () => {
  const ids = ['b1', 'b2', 'wind', 'gust', 'a much longer brush id'];

  it('stays within [1 − gust, 1 + gust] and swings over most of it within two minutes', () => {
    for (const id of ids) {
      const br = compiled(id);
      for (const gust of [0.1, 0.5, 1]) {
        const f = factors(br, gust, 2 * 60 * 60);
        let lo = Infinity;
        let hi = -Infinity;
        for (const v of f) {
          lo = Math.min(lo, v);
          hi = Math.max(hi, v);
        }
        expect(lo, `${id} ${gust}`).toBeGreaterThanOrEqual(1 - gust - 1e-12);
        expect(hi, `${id} ${gust}`).toBeLessThanOrEqual(1 + gust + 1e-12);
        // Both swells come near their peaks together at some time, and their troughs.
        expect(hi, `${id} ${gust}`).toBeGreaterThan(1 + 0.8 * gust);
        expect(lo, `${id} ${gust}`).toBeLessThan(1 - 0.8 * gust);
      }
    }
  });

  it('is 1 throughout with gust 0', () => {
    const f = factors(compiled('b1'), 0, 1000);
    expect(f.every((v) => v === 1)).toBe(true);
  });

  it('averages to 1 over a long window, and changes smoothly from frame to frame', () => {
    const gust = 0.8;
    // The fastest the swell can change per frame: gust·(0.6·ω₀ + 0.4·ω₁).
    const steepest =
      gust * (0.6 * ((2 * Math.PI) / (2.9 * 60)) + 0.4 * ((2 * Math.PI) / (4.7 * 60)));
    for (const id of ids) {
      const f = factors(compiled(id), gust, 100_000);
      let sum = 0;
      let jump = 0;
      for (let t = 0; t < f.length; t++) {
        sum += f[t];
        if (t > 0) jump = Math.max(jump, Math.abs(f[t] - f[t - 1]));
      }
      expect(Math.abs(sum / f.length - 1), id).toBeLessThan(0.002);
      expect(jump, id).toBeLessThanOrEqual(steepest * (1 + 1e-9));
      expect(jump, id).toBeGreaterThan(0.5 * steepest);
    }
  });

  it('swells over seconds, not frames: at 30 fps frame k is frame 2k at 60', () => {
    const at60 = compiled('b1', 1, 60);
    const at30 = compiled('b1', 1, 30);
    for (let k = 0; k < 2000; k += 7)
      expect(gustFactor(at30, 0.6, k)).toBeCloseTo(gustFactor(at60, 0.6, 2 * k), 10);
  });

  it('takes its phases from the brush’s id and the scene’s seed, nothing else', () => {
    const a = compiled('b1');
    const again = compiled('b1', 1, 60, {
      particle: 'swirl',
      path: [
        [5, 5],
        [60, 90],
      ],
      strength: -2,
      interval: 3,
    });
    expect(Array.from(again.gustPhase)).toEqual(Array.from(a.gustPhase));
    expect(firstDifference(factors(again, 0.7, 3000), factors(a, 0.7, 3000))).toBe(-1);
    // Another seed, the same id: other phases.
    const reseeded = compiled('b1', 2);
    expect(Array.from(reseeded.gustPhase)).not.toEqual(Array.from(a.gustPhase));
    // Twenty ids: twenty different pairs of phases, and different gusts over time.
    const many = Array.from({ length: 20 }, (_, i) => compiled(`brush-${i}`));
    const keys = new Set(many.map((b) => `${b.gustPhase[0]},${b.gustPhase[1]}`));
    expect(keys.size).toBe(20);
    for (const b of many) {
      expect(b.gustPhase[0]).toBeGreaterThanOrEqual(0);
      expect(b.gustPhase[0]).toBeLessThan(2 * Math.PI);
      expect(b.gustPhase[1]).toBeGreaterThanOrEqual(0);
      expect(b.gustPhase[1]).toBeLessThan(2 * Math.PI);
    }
    const f1 = factors(compiled('wind'), 0.7, 600);
    const f2 = factors(compiled('wind 2'), 0.7, 600);
    let apart = 0;
    for (let t = 0; t < 600; t++) apart = Math.max(apart, Math.abs(f1[t] - f2[t]));
    expect(apart).toBeGreaterThan(0.5);
  });

  // BUG (src/core/particles/energyBrush.ts, gustSwells): the phases are the bare FNV-1a hash of
  // the id, whose last character only reaches the high bits through one multiply, so
  // ids that differ in their last character, as the editor's b1, b2, b3 … do
  // (freshId), get phases a few hundredths of a turn apart: a scene's brushes gust
  // almost in unison (b1 and b2 at gust 0.7 differ by at most 0.07 over 10 s).
  // Marked as failing until the hash is mixed; then drop `.fails`.
  it('gives the editor’s ids b1, b2, … phases that look unrelated', () => {
    const turn = (a: number, b: number) => {
      const d = Math.abs(a - b) / (2 * Math.PI);
      return Math.min(d, 1 - d);
    };
    let sum = 0;
    let pairs = 0;
    for (let k = 1; k < 20; k++) {
      const a = compiled(`b${k}`);
      const b = compiled(`b${k + 1}`);
      for (const s of [0, 1]) {
        sum += turn(a.gustPhase[s], b.gustPhase[s]);
        pairs++;
      }
    }
    // Unrelated phases are on average a quarter of a turn apart (0.25 ± 0.02 over 38).
    expect(sum / pairs).toBeGreaterThan(0.15);
  });
});

describe('gust in a run', () => {
  it('at 0 leaves the run bit for bit as a brush without the field', () => {
    const jittery = { randomness: { interval: 0.3, speed: 0.3, strength: 0.3, size: 0.3 } };
    const doc = (gust: number | undefined) =>
      windScene([
        longWind({ id: 'w1', gust, ...jittery }),
        longWind({ id: 'w2', gust, path: line(0, 2000, 240, 500), strength: 0.6 }),
      ]);
    const without = compile(doc(undefined));
    const zero = compile(doc(0));
    const some = compile(doc(0.01));
    expect(without.layers[0].brushes[0].doc.gust).toBeUndefined();
    for (let f = 0; f < 300; f++) {
      step(without);
      step(zero);
      step(some);
    }
    expect(without.layers[0].particles.count).toBeGreaterThan(30);
    expect(firstDifference(state(zero), state(without))).toBe(-1);
    // The comparison would see a gust of 0.01.
    expect(firstDifference(state(some), state(without))).not.toBe(-1);
  });

  it('scales each particle’s strength by the factor at its emission, and draws nothing from the random stream', () => {
    const gust = 0.7;
    const jittery = { randomness: { interval: 0, speed: 0.4, strength: 0.4, size: 0.4 } };
    const calm = compile(windScene([longWind({ ...jittery, strength: 2 })]));
    const gusty = compile(windScene([longWind({ ...jittery, strength: 2, gust })]));
    for (let f = 0; f < 300; f++) {
      step(calm);
      step(gusty);
    }
    const p = gusty.layers[0].particles;
    const q = calm.layers[0].particles;
    const br = gusty.layers[0].brushes[0];
    // Emitted every 12 frames from frame 0, none gone yet: particle k left at frame 12k.
    expect(p.count).toBe(25);
    expect(q.count).toBe(25);
    const drawn = frameOf(gusty).layers[0].particles;
    for (let k = 0; k < p.count; k++) {
      expect(p.speed[k]).toBe(q.speed[k]);
      expect(p.size[k]).toBe(q.size[k]);
      expect(p.strength[k]).toBe(q.strength[k] * gustFactor(br, gust, 12 * k));
      // What a renderer sees: the brush's strength times the particle's.
      expect(drawn[k].strength).toBeCloseTo(2 * p.strength[k], 12);
    }
    // The gusts did change strengths (else the above would hold trivially).
    const ratios = Array.from({ length: p.count }, (_, k) => p.strength[k] / q.strength[k]);
    expect(Math.max(...ratios) - Math.min(...ratios)).toBeGreaterThan(0.3);
  });

  it('is deterministic: the same document gives the same strengths and positions', () => {
    const doc = windScene([longWind({ id: 'g', gust: 0.9, strength: 3 })]);
    const a = compile(doc);
    const b = compile(structuredClone(doc));
    for (let f = 0; f < 300; f++) {
      step(a);
      step(b);
    }
    expect(firstDifference(state(a), state(b))).toBe(-1);
  });
});

describe('gust in the file', () => {
  const doc = (gust?: unknown) => ({
    format: 'energy-brushes-scene',
    version: 1,
    width: 400,
    height: 300,
    layers: [
      {
        strokes: [],
        brushes: [
          {
            path: [
              [0, 0],
              [100, 0],
            ],
            ...(gust === undefined ? {} : { gust }),
          },
        ],
      },
    ],
  });

  it('defaults to 0 and keeps a value in 0..1', () => {
    const ok = loadScene(doc());
    expect(ok.ok && ok.scene.layers[0].brushes[0].gust).toBe(0);
    const some = loadScene(doc(0.5));
    expect(some.ok && some.scene.layers[0].brushes[0].gust).toBe(0.5);
  });

  it('is refused at its path when not a number in 0..1', () => {
    for (const gust of [NaN, Infinity, -Infinity, -0.1, 1.5, 'a', null]) {
      const bad = loadScene(doc(gust));
      expect(bad.ok, String(gust)).toBe(false);
      if (!bad.ok) expect(bad.errors.map((e) => e.path)).toEqual(['layers[0].brushes[0].gust']);
    }
  });
});
