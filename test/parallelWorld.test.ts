/**
 * Layers stepped on two threads (src/parallel, issue 13 item 3) land where one world
 * stepping them all puts them, bit for bit.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { compile, parseSceneText, step, type Scene } from '../src/core/index.ts';
import { createParallelWorld } from '../src/parallel/parallelWorld.ts';
import { splitLayers } from '../src/parallel/splitLayers.ts';

function load(path: string): Scene {
  const r = parseSceneText(readFileSync(path, 'utf8'));
  if (!r.ok) throw new Error(`${path} does not load`);
  return r.scene;
}

describe('layers on two threads', () => {
  for (const [path, frames] of [
    ['examples/hair.json', 200],
    ['examples/fire.json', 120],
    ['bench/scenes/medium.json', 60],
  ] as const) {
    it(`${path}: ${frames} steps give every layer's positions of one world`, async () => {
      const scene = load(path);
      const one = compile(scene);
      const two = await createParallelWorld(scene);
      try {
        for (let i = 0; i < frames; i++) {
          step(one);
          two.step();
        }
        const got = await two.positions();
        expect(got.map((l) => l.id)).toEqual(one.layers.map((l) => l.doc.id));
        one.layers.forEach((l, i) => {
          const want = l.strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2));
          expect(got[i].strokes, `layer ${l.doc.id}`).toEqual(want);
        });
      } finally {
        await two.close();
      }
    });
  }

  it('splits layers by cost, keeping their order within each group', () => {
    const scene = load('bench/scenes/medium.json');
    const [a, b] = splitLayers(scene);
    expect([...a, ...b].sort()).toEqual([0, 1, 2, 3]);
    expect(a.length).toBe(2);
    expect(a).toEqual([...a].sort());
    // A layer that does not run costs nothing: the other three are shared out.
    scene.layers[0] = { ...scene.layers[0], running: false };
    const [c, d] = splitLayers(scene);
    expect(Math.abs(c.filter((i) => i > 0).length - d.filter((i) => i > 0).length)).toBe(1);
  });
});
