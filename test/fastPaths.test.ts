/**
 * The step's fast paths against the code they replace (issue 13, item 2): each must
 * give the same bits, so the example hashes stay and the reference keeps its meaning.
 */
import { describe, expect, it } from 'vitest';
import { compileStroke, type StrokeState } from '../src/core/strokes/strokeState.ts';
import { applyBend, applyBendJacobi } from '../src/core/strokes/bend.ts';
import type { Point } from '../src/core/index.ts';
import { stroke } from './support/makeScene.ts';

/** A seeded generator in [0, 1). */
function rng(seed: number): () => number {
  let s = seed;
  return () => (s = (s * 16807) % 2147483647) / 2147483647;
}

/** An open stroke of `n` drawn points, jittered, some anchored, then moved off its drawn shape. */
function wobbly(seed: number, n: number, closed = false): StrokeState {
  const r = rng(seed);
  const points: Point[] = [];
  for (let k = 0; k < n; k++) points.push([100 + 7 * k, 100 + 20 * Math.sin(k * r()) + r()]);
  const anchors: [number, number][] = r() < 0.5 ? [[0, 0.1 * r()]] : [];
  if (r() < 0.5) anchors.push([0.4, 0.4 + 0.2 * r()]);
  const st = compileStroke(stroke({ points, anchors, closed }));
  const { xy } = st.s;
  for (let i = 0; i < st.count * 2; i++) xy[i] += (r() - 0.5) * 8;
  // A straight run (bend's zero-length case): three samples on a line.
  if (st.count > 6) {
    xy[8] = (xy[6] + xy[10]) / 2;
    xy[9] = (xy[7] + xy[11]) / 2;
  }
  return st;
}

describe('applyBend on open strokes equals applyBendJacobi, bit for bit', () => {
  it('on random strokes, anchored and free, over repeated passes', () => {
    for (let seed = 1; seed <= 60; seed++) {
      const a = wobbly(seed, 3 + (seed % 40));
      const b = wobbly(seed, 3 + (seed % 40));
      for (let pass = 0; pass < 5; pass++) {
        applyBend(a);
        applyBendJacobi(b);
        expect(Array.from(a.s.xy.subarray(0, a.count * 2)), `seed ${seed}`).toEqual(
          Array.from(b.s.xy.subarray(0, b.count * 2)),
        );
      }
    }
  });
});
