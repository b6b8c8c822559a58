/**
 * Issue 23, item 3: a layer's rigidity on an even scale (rigidityScale.ts), and the
 * numbered migration that keeps version 1 files playing as they did (migrations.ts).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { compile, frameOf, loadScene, step, type Scene } from '../src/core/index.ts';
import { MIGRATIONS, migrateScene } from '../src/core/format/migrations.ts';
import {
  RIGIDITY_BIAS,
  rigidityFromStrength,
  rigidityStrength,
} from '../src/core/format/rigidityScale.ts';
import { SCENE_VERSION } from '../src/core/format/scene.ts';
import { newcomerFlag } from '../bench/newcomerScenes.ts';

const fixture = (name: string): Record<string, unknown> =>
  JSON.parse(readFileSync(new URL(`./fixtures/scenes/${name}`, import.meta.url), 'utf8'));

describe('the rigidity scale', () => {
  it('runs from no strength at 0 to full strength at 1, rising, and clamps what is outside', () => {
    expect(rigidityStrength(0)).toBe(0);
    expect(rigidityStrength(1)).toBe(1);
    expect(rigidityStrength(-0.5)).toBe(0);
    expect(rigidityStrength(3)).toBe(1);
    expect(rigidityStrength(NaN)).toBe(0);
    let last = 0;
    for (let r = 0.01; r < 1; r += 0.01) {
      const s = rigidityStrength(r);
      expect(s).toBeGreaterThan(last);
      last = s;
    }
    // The middle of the scale is the strength version 1's slider had in its first tenth.
    expect(rigidityStrength(0.5)).toBeCloseTo(1 / (RIGIDITY_BIAS + 1), 12);
  });

  it('is undone by its inverse, both ways', () => {
    for (let k = 0; k <= 100; k++) {
      const v = k / 100;
      expect(rigidityStrength(rigidityFromStrength(v))).toBeCloseTo(v, 12);
      expect(rigidityFromStrength(rigidityStrength(v))).toBeCloseTo(v, 12);
    }
  });
});

/** Mean sample motion per frame of the first layer over frames 300–900. */
function motion(scene: Scene): number {
  const world = compile(scene);
  let prev: Float64Array | null = null;
  let sum = 0;
  let frames = 0;
  for (let f = 0; f < 900; f++) {
    step(world);
    if (f < 300) continue;
    const s = frameOf(world).layers[0].strokes[0];
    const xy = s.xy.slice();
    if (prev) {
      let d = 0;
      for (let i = 0; i < xy.length; i += 2)
        d += Math.hypot(xy[i] - prev[i], xy[i + 1] - prev[i + 1]);
      sum += d / s.count;
      frames++;
    }
    prev = xy;
  }
  return sum / frames;
}

describe('a cloth against its rigidity (nothing painted: the whole mesh)', () => {
  const at = (r: number) => {
    const loaded = loadScene(newcomerFlag());
    if (!loaded.ok) throw new Error('the newcomer flag does not load');
    loaded.scene.layers[0].rigidity = r;
    return motion(loaded.scene);
  };
  const steps = [0, 0.25, 0.5, 0.75, 1];
  const moved = steps.map(at);
  const share = moved.map((m) => m / moved[0]);

  it('moves less at each step up the scale, and not at all at 1', () => {
    for (let k = 1; k < steps.length; k++) expect(share[k]).toBeLessThan(share[k - 1]);
    expect(moved[0]).toBeGreaterThan(0.1);
    expect(share[4]).toBeLessThan(0.02);
  });

  it('responds evenly: at 0.5 it keeps a quarter to three quarters of its motion, and no step takes most of it', () => {
    expect(share[2]).toBeGreaterThan(0.25);
    expect(share[2]).toBeLessThan(0.75);
    for (let k = 1; k < steps.length; k++) {
      const drop = share[k - 1] - share[k];
      expect(drop).toBeGreaterThan(0.1);
      expect(drop).toBeLessThan(0.45);
    }
  });
});

describe('version 1 files (migration 1 → 2)', () => {
  const before = fixture('v1-rigidity.before.json');
  const after = fixture('v1-rigidity.after.json');

  it('is the numbered step to this version', () => {
    expect(SCENE_VERSION).toBe(2);
    expect(MIGRATIONS.map((m) => [m.from, m.to])).toEqual([[1, 2]]);
  });

  it("re-expresses each layer's rigidity on the even scale, the rest as it was", () => {
    expect(migrateScene(before, 1)).toEqual({ ok: true, doc: after });
    const layers = after.layers as { rigidity: number }[];
    // r = K·s / (1 + (K − 1)·s): 0.1 → 20/29; 0 and 1 stay; left out, version 1's 0.6.
    expect(layers.map((l) => l.rigidity)).toEqual([
      expect.closeTo(20 / 29, 14),
      0,
      1,
      expect.closeTo(12 / 12.4, 14),
      expect.closeTo(10 / 10.5, 14),
    ]);
    expect(after.note).toBe('kept');
  });

  it('keeps the strength a version 1 file gave the constraint, so it plays as before', () => {
    const loaded = loadScene(before);
    expect(loaded.ok).toBe(true);
    if (!loaded.ok) return;
    expect(loaded.scene.version).toBe(2);
    const was = [0.1, 0, 1, 0.6, 0.5];
    loaded.scene.layers.forEach((l, i) =>
      expect(rigidityStrength(l.rigidity)).toBeCloseTo(was[i], 12),
    );
  });

  it('leaves a bad value for the loader, which names its path', () => {
    const bad = structuredClone(before) as { layers: Record<string, unknown>[] };
    bad.layers[1].rigidity = 'stiff';
    bad.layers[2].rigidity = 1.5;
    const r = loadScene(bad);
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors.map((e) => e.path)).toEqual(['layers[1].rigidity', 'layers[2].rigidity']);
  });
});
