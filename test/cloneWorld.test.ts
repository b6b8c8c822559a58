/**
 * cloneWorld, what checkpoints keep: a world's state copied, its documents shared.
 * It must be structuredClone's copy in all but the documents, and step on its own.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { isDeepStrictEqual } from 'node:util';
import { describe, expect, it } from 'vitest';
import { cloneWorld, compile, parseSceneText, step, type World } from '../src/core/index.ts';

const examples = readdirSync(new URL('../examples/', import.meta.url)).filter((f) =>
  f.endsWith('.json'),
);

function worldOf(file: string, frames: number): World {
  const r = parseSceneText(readFileSync(new URL(`../examples/${file}`, import.meta.url), 'utf8'));
  if (!r.ok) throw new Error(`${file} does not load`);
  const world = compile(r.scene);
  for (let f = 0; f < frames; f++) step(world);
  return world;
}

describe('cloneWorld', () => {
  it('has examples to copy (meshes, textures, tints, rigid runs, custom particles among them)', () => {
    expect(examples.length).toBeGreaterThanOrEqual(9);
  });

  for (const file of examples) {
    it(`${file}: equals structuredClone's copy, shares the documents, and steps on its own`, () => {
      const world = worldOf(file, 45);
      const copy = cloneWorld(world);
      expect(isDeepStrictEqual(copy, structuredClone(world))).toBe(true);
      expect(copy.scene).toBe(world.scene);
      copy.layers.forEach((l, i) => {
        expect(l).not.toBe(world.layers[i]);
        expect(l.doc).toBe(world.layers[i].doc);
        l.strokes.forEach((st, k) => {
          expect(st.doc).toBe(world.layers[i].strokes[k].doc);
          expect(st.s.xy).not.toBe(world.layers[i].strokes[k].s.xy);
          // The samples' arrays still share one buffer, as in the world.
          expect(st.s.xy.buffer).toBe(st.s.home.buffer);
        });
      });
      // Stepping the copy leaves the world as it was; stepped alike, they agree.
      const before = structuredClone(world);
      for (let f = 0; f < 30; f++) step(copy);
      expect(isDeepStrictEqual(world, before)).toBe(true);
      for (let f = 0; f < 30; f++) step(world);
      expect(isDeepStrictEqual(copy, world)).toBe(true);
    });
  }

  it('refuses what it cannot copy rather than losing it', () => {
    const world = worldOf('smoke.json', 1);
    (world.layers[0] as unknown as { extra: Set<number> }).extra = new Set([1]);
    expect(() => cloneWorld(world)).toThrow(/cannot copy a Set/);
  });
});
