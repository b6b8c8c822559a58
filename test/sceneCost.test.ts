import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { formatSceneError, parseSceneText } from '../src/core/load/loadScene.ts';
import { sceneCost } from '../src/core/load/sceneCost.ts';
import { SCENE_LIMITS } from '../src/core/format/sceneLimits.ts';
import { compile, step } from '../src/core/sim/world.ts';
import { COST_SCENES, largestAccepted, verdict } from './support/costScenes.ts';
import { hostileCorpus, pngClaiming } from './support/hostileCorpus.ts';

/*
 * Issue 15 item 3: limits from a cost model. A scene whose step would take seconds or
 * whose world would take gigabytes is refused, naming its heaviest layer and why; a
 * heavy one loads with a warning saying so; the examples load as before, silently.
 */
const corpusFile = (name: string) => {
  for (const f of hostileCorpus()) if (f.name === name) return f.text();
  throw new Error(`no corpus file ${name}`);
};

describe('the cost model', () => {
  it('the examples are far below the soft limits: no warning', () => {
    for (const name of ['water', 'smoke', 'flag', 'fire', 'hair', 'torch', 'cloth', 'banner']) {
      const r = parseSceneText(
        readFileSync(new URL(`../examples/${name}.json`, import.meta.url), 'utf8'),
      );
      expect(r.ok, name).toBe(true);
      if (!r.ok) continue;
      expect(r.warnings, name).toEqual([]);
      expect(sceneCost(r.scene).seconds, name).toBeLessThan(0.02);
    }
  });

  it('counts the decoded texture images in the memory, each distinct image once', () => {
    const r = parseSceneText(
      readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8'),
    );
    if (!r.ok) throw new Error('water.json does not load');
    const png = (side: number) =>
      `data:image/png;base64,${Buffer.from(pngClaiming(side, side)).toString('base64')}`;
    const textured = (images: string[]) => {
      const scene = structuredClone(r.scene);
      images.forEach((image, i) => {
        scene.layers[0].strokes[i].texture = { image, x: 0, y: 0, width: 256, height: 256 };
      });
      return scene;
    };
    // Against the same strokes textured with tiny images (a textured stroke's own
    // arrays cost the same whatever its picture):
    const bytes = (images: string[]) => Math.round(sceneCost(textured(images)).bytes);
    const big = png(4096);
    // one 4096×4096 image, on one stroke or on two, is 64 MiB decoded;
    expect(bytes([big]) - bytes([png(1)])).toBe((4096 * 4096 - 1) * 4);
    expect(bytes([big, big]) - bytes([png(1), png(2)])).toBe((4096 * 4096 - 5) * 4);
    // two different ones count both.
    expect(bytes([big, png(1024)]) - bytes([png(1), png(2)])).toBe(
      (4096 * 4096 + 1024 * 1024 - 5) * 4,
    );
  });

  it('64 layers of 1000 parked brushes (65 M live particles) are refused, naming the particles', () => {
    const r = parseSceneText(corpusFile('64 layers × 1000 brushes, speed 0.001'));
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors).toHaveLength(1);
    expect(r.errors[0].path).toMatch(/^layers\[\d+\]$/);
    expect(formatSceneError(r.errors[0])).toMatch(
      /too heavy to simulate: about [\d,]+ samples, 65,536,000 live flow particles.*live flow particles$/,
    );
  });

  it('100 filled circles of 4096 mesh vertices each are refused, naming the meshes', () => {
    const r = parseSceneText(corpusFile('100 filled circles of radius 300 (meshes)'));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].message).toMatch(/samples and mesh vertices$/);
  });

  it('1,000 short strokes under a swirl load, with a warning that they are heavy', () => {
    const r = parseSceneText(corpusFile('1,000 strokes'));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const heavy = r.warnings.filter((w) => w.message.includes('heavy'));
    expect(heavy).toHaveLength(1);
    expect(formatSceneError(heavy[0])).toMatch(
      /^layers\[0\]: the scene is heavy: about 12,000 samples.*once its lines have grown/,
    );
  });

  it('10,000 short strokes under a swirl are refused: each may grow to 256 samples', () => {
    const r = parseSceneText(corpusFile('10,000 short strokes'));
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(formatSceneError(r.errors[0])).toMatch(
      /^layers\[0\]: the scene is too heavy to simulate: about 120,000 samples/,
    );
  });

  it('a refusal for grown lines names the layer whose lines grow, not the one heaviest as drawn', () => {
    // The 10,000 short strokes (refused once grown: 120,000 samples may become far
    // more) after a layer of parked brushes, heavier as drawn but with no line to grow.
    const doc = JSON.parse(corpusFile('10,000 short strokes'));
    const parked = {
      id: 'parked',
      strokes: [],
      brushes: Array.from({ length: 100 }, (_, b) => ({
        id: `p${b}`,
        particle: 'smoke',
        path: [
          [0, 20 + b],
          [800, 20 + b],
        ],
        speed: 0.05,
        interval: 1,
      })),
    };
    doc.layers.unshift(parked);
    const r = parseSceneText(JSON.stringify(doc));
    expect(r.ok).toBe(false);
    if (r.ok) return;
    // As drawn, the parked layer weighs more than the strokes' (whose refusal alone
    // says its as-drawn time); grown, the strokes' layer does.
    const alone = parseSceneText(JSON.stringify({ ...doc, layers: [parked] }));
    expect(alone.ok).toBe(true);
    if (!alone.ok) return;
    const strokesAlone = parseSceneText(corpusFile('10,000 short strokes'));
    expect(strokesAlone.ok).toBe(false);
    if (strokesAlone.ok) return;
    const drawnMs = /about (\d+) ms as drawn/.exec(strokesAlone.errors[0].message);
    expect(drawnMs).not.toBeNull();
    expect(sceneCost(alone.scene).seconds * 1000).toBeGreaterThan(Number(drawnMs![1]));
    expect(formatSceneError(r.errors[0])).toMatch(
      /^layers\[1\]: the scene is too heavy to simulate: .*most of it is layer 1’s: /,
    );
  });

  it('custom particles at the field limit (2.3 s a step, measured) are refused, naming their reach', () => {
    const r = parseSceneText(corpusFile('4 particles, 61 key-frames of 64×64 each'));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].message).toMatch(/its flow particles reaching its samples$/);
  });

  it('the bench scenes load; only stress warns', () => {
    for (const name of ['paper', 'medium', 'stress']) {
      const r = parseSceneText(
        readFileSync(new URL(`../bench/scenes/${name}.json`, import.meta.url), 'utf8'),
      );
      expect(r.ok, name).toBe(true);
      if (r.ok) expect(r.warnings.length, name).toBe(name === 'stress' ? 1 : 0);
    }
  });

  it('the estimate grows with what a step does: particles, their reach, samples, wind segments', () => {
    const base = (over: Record<string, unknown>) => {
      const doc = JSON.parse(
        readFileSync(new URL('../examples/smoke.json', import.meta.url), 'utf8'),
      );
      Object.assign(doc.layers[0].brushes[0], over);
      const r = parseSceneText(JSON.stringify(doc));
      if (!r.ok) throw new Error(formatSceneError(r.errors[0]));
      return sceneCost(r.scene);
    };
    const plain = base({});
    expect(base({ interval: 1 }).particles).toBeGreaterThan(plain.particles);
    expect(base({ speed: 0.01 }).particles).toBeGreaterThan(base({}).particles);
    expect(base({ size: 400 }).influence).toBeGreaterThan(plain.influence);
  });
});

/*
 * The bound itself. The scenes of costScenes.ts each weigh on one term; the largest
 * size of each that the model accepts was stepped by scripts/cost-calibration.ts here
 * (2 cores, load 4.7) in 38–325 ms at its steady state (up to 1.2 s at load 5.6, when
 * others' work took the caches too), and at most 0.7 GB. These
 * hold that the model still refuses the next size up, and that the largest accepted
 * sizes stay at or under those measured, so a change to the model that lets heavier
 * scenes in fails here (re-run the script, and update the ceilings with its figures).
 * On the model and on counts only: no timing (the machine may be busy).
 */
const CEILINGS: Record<string, number> = {
  lines: 2,
  meshes: 37,
  particles: 15,
  influence: 9,
  'custom influence': 3,
  forces: 6,
  memory: 2,
};

describe('the worst accepted scenes', () => {
  for (const s of COST_SCENES) {
    const kind = s.name.split(':')[0];
    it(`${kind}: the largest size accepted is at most the one measured, the next is refused`, () => {
      const k = largestAccepted(s);
      expect(k, s.name).toBeGreaterThanOrEqual(1);
      expect(k, s.name).toBeLessThanOrEqual(CEILINGS[kind]);
      const at = verdict(s.doc(k));
      expect(at.ok, s.name).toBe(true);
      if (at.ok) {
        expect(at.cost.worstSeconds).toBeLessThanOrEqual(SCENE_LIMITS.maxGrownStepSeconds);
        expect(at.cost.bytes).toBeLessThanOrEqual(SCENE_LIMITS.maxWorldBytes);
      }
      const over = verdict(s.doc(k + 1));
      expect(over.ok, s.name).toBe(false);
      // Refused by the cost model, or (lines) by the sample budget first.
      if (!over.ok) expect(over.error).toMatch(/: (the scene is too heavy|the strokes need about)/);
    }, 60_000);
  }

  it('the counts the model weighs are those of the world it builds', () => {
    // Particles and their grid entries, at the steady state (brushes cross in 30 frames).
    const particles = COST_SCENES.find((s) => s.name.startsWith('particles'))!;
    const v = verdict(particles.doc(1));
    if (!v.ok) throw new Error(v.error);
    const world = compile(v.scene);
    for (let i = 0; i < 35; i++) step(world);
    const live = world.layers.reduce((n, l) => n + l.particles.count, 0);
    const entries = world.layers.reduce(
      (n, l) => n + (l.grid.cols ? l.grid.start[l.grid.cols * l.grid.rows] : 0),
      0,
    );
    expect(live / v.cost.particles).toBeGreaterThan(0.95);
    expect(live / v.cost.particles).toBeLessThan(1.1);
    // The grid estimate may be high (a disk's corner cells), never low.
    expect(entries / v.cost.gridItems).toBeGreaterThan(0.6);
    expect(entries / v.cost.gridItems).toBeLessThanOrEqual(1);

    // Samples, and the capacity they may grow to (8× a line's drawn samples).
    const lines = COST_SCENES.find((s) => s.name.startsWith('lines'))!;
    const l = verdict(lines.doc(1));
    if (!l.ok) throw new Error(l.error);
    const w = compile(l.scene);
    const drawn = w.layers[0].strokes.reduce((n, st) => n + st.count, 0);
    const capacity = w.layers[0].strokes.reduce((n, st) => n + st.capacity, 0);
    expect(Math.abs(drawn - l.cost.samples) / l.cost.samples).toBeLessThan(0.02);
    expect(capacity).toBe(8 * drawn);
  });

  it('a stroke longer than a line may grow to keeps its own samples as its capacity', () => {
    const doc = JSON.parse(
      readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8'),
    );
    doc.layers[0].strokes[3].points[5][1] *= 1000; // 73,000 samples, over MAX_STROKE_CAPACITY
    const r = parseSceneText(JSON.stringify(doc));
    if (!r.ok) throw new Error(formatSceneError(r.errors[0]));
    const c = sceneCost(r.scene);
    expect(c.worstSeconds).toBeGreaterThan(c.seconds);
    expect(c.bytes).toBeGreaterThan(73_000 * 160);
  });
});
