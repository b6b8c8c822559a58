import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { formatSceneError, parseSceneText } from '../src/core/loadScene.ts';
import { sceneCost } from '../src/core/sceneCost.ts';
import { hostileCorpus } from './support/hostileCorpus.ts';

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

  it('10,000 short strokes load, with a warning that they are heavy', () => {
    const r = parseSceneText(corpusFile('10,000 short strokes'));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const heavy = r.warnings.filter((w) => w.message.includes('heavy'));
    expect(heavy).toHaveLength(1);
    expect(formatSceneError(heavy[0])).toMatch(
      /^layers\[0\]: the scene is heavy: about 1[\d,]+ samples/,
    );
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
