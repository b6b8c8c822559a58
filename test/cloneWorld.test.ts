/**
 * cloneWorld, what checkpoints keep: a world's state copied, its documents shared,
 * its samples as far as they are used. It must be structuredClone's copy in all
 * else, and step on its own; a trimmed copy, made whole again, too.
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

/** Numbers per sample in each array of a stroke's sample buffer. */
const PER_SAMPLE: Record<string, number> = { xy: 2, home: 2, uv: 2 };

/**
 * The world as structuredClone copies it, with each stroke's samples cut to the used
 * ones (as plain arrays), and its spare and its solvers left out (copies share the
 * solvers, whose scratch any of them writes): what must agree between copies.
 */
function usedState(world: World): unknown {
  const c = structuredClone(world) as unknown as {
    layers: { strokes: Record<string, unknown>[] }[];
  };
  for (const l of c.layers) {
    for (const st of l.strokes) {
      const n = Math.max(st.count as number, st.vertexCount as number);
      const s = st.s as Record<string, unknown>;
      const xyBuffer = (s.xy as Float64Array).buffer;
      const cut: Record<string, unknown> = {};
      for (const [k, v] of Object.entries(s)) {
        cut[k] =
          ArrayBuffer.isView(v) && v.buffer === xyBuffer
            ? Array.from((v as Float64Array).subarray(0, n * (PER_SAMPLE[k] ?? 1)))
            : v;
      }
      st.s = cut;
      st.spare = null;
      st.mesh = null;
      st.segments = null;
    }
  }
  return c;
}

describe('cloneWorld', () => {
  it('has examples to copy (meshes, textures, tints, rigid runs, custom particles among them)', () => {
    expect(examples.length).toBeGreaterThanOrEqual(9);
  });

  for (const file of examples) {
    it(`${file}: equals structuredClone's copy, shares the documents, and steps on its own`, () => {
      const world = worldOf(file, 45);
      const copy = cloneWorld(world);
      expect(isDeepStrictEqual(usedState(copy), usedState(world))).toBe(true);
      expect(copy.scene).toBe(world.scene);
      copy.layers.forEach((l, i) => {
        expect(l).not.toBe(world.layers[i]);
        expect(l.doc).toBe(world.layers[i].doc);
        l.strokes.forEach((st, k) => {
          expect(st.doc).toBe(world.layers[i].strokes[k].doc);
          expect(st.s.xy).not.toBe(world.layers[i].strokes[k].s.xy);
          // The samples' arrays still share one buffer, as in the world, with room to grow.
          expect(st.s.xy.buffer).toBe(st.s.home.buffer);
          expect(st.s.xy.length).toBe(2 * st.capacity);
          expect(st.spare.width.length).toBe(st.capacity);
          // Made at compile and never changed: shared.
          expect(st.mesh).toBe(world.layers[i].strokes[k].mesh);
          expect(st.drawn).toBe(world.layers[i].strokes[k].drawn);
        });
      });
      // Stepping the copy leaves the world as it was; stepped alike, they agree.
      const before = usedState(world);
      for (let f = 0; f < 30; f++) step(copy);
      expect(isDeepStrictEqual(usedState(world), before)).toBe(true);
      for (let f = 0; f < 30; f++) step(world);
      expect(isDeepStrictEqual(usedState(copy), usedState(world))).toBe(true);
    });

    it(`${file}: a trimmed copy keeps only the used samples, and made whole steps as the world`, () => {
      const world = worldOf(file, 45);
      const kept = cloneWorld(world, true);
      expect(isDeepStrictEqual(usedState(kept), usedState(world))).toBe(true);
      kept.layers.forEach((l) =>
        l.strokes.forEach((st) => {
          expect(st.s.width.length).toBe(Math.max(st.count, st.vertexCount));
          expect(st.spare.width.length).toBe(0);
        }),
      );
      const whole = cloneWorld(kept);
      whole.layers.forEach((l) =>
        l.strokes.forEach((st) => expect(st.s.xy.length).toBe(2 * st.capacity)),
      );
      for (let f = 0; f < 30; f++) {
        step(whole);
        step(world);
      }
      expect(isDeepStrictEqual(usedState(whole), usedState(world))).toBe(true);
    });
  }

  it('refuses what it cannot copy rather than losing it', () => {
    const world = worldOf('smoke.json', 1);
    (world.layers[0] as unknown as { extra: Set<number> }).extra = new Set([1]);
    expect(() => cloneWorld(world)).toThrow(/cannot copy a Set/);
  });
});
