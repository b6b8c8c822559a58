import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { compile, frameOf, particleCount, step } from '../src/core/world.ts';
import { sceneArb } from './support/sceneArb.ts';

describe('the step under random documents', () => {
  it('never produces NaN or runaway coordinates, and stays within capacity', () => {
    let moved = 0;
    fc.assert(
      fc.property(sceneArb, (sc) => {
        const w = compile(sc);
        const before = JSON.stringify(
          frameOf(w).layers.map((l) => l.strokes.map((st) => Array.from(st.xy))),
        );
        let live = 0;
        for (let f = 0; f < 1000; f++) {
          step(w);
          live = Math.max(live, particleCount(w));
        }
        const after = JSON.stringify(
          frameOf(w).layers.map((l) => l.strokes.map((st) => Array.from(st.xy))),
        );
        if (live > 0 && after !== before) moved++;
        const frame = frameOf(w);
        for (const l of frame.layers) {
          for (const st of l.strokes) {
            for (let i = 0; i < st.xy.length; i++) {
              expect(Number.isFinite(st.xy[i])).toBe(true);
              expect(Math.abs(st.xy[i])).toBeLessThan(1e5);
            }
            const vertices = st.vertices ? st.vertices.length / 2 : st.count;
            if (st.vertices) for (const v of st.vertices) expect(Number.isFinite(v)).toBe(true);
            if (st.triangles) for (const t of st.triangles) expect(t).toBeLessThan(vertices);
          }
          for (const p of l.particles)
            expect(Number.isFinite(p.x + p.y + p.size + p.strength)).toBe(true);
        }
        for (const l of w.layers)
          for (const st of l.strokes) expect(st.count).toBeLessThanOrEqual(st.capacity);
      }),
      { numRuns: 16, endOnFailure: true },
    );
    // The documents must exercise the method, not only empty layers.
    expect(moved).toBeGreaterThan(8);
  }, 300_000);

  it('is deterministic: the same document gives the same positions', () => {
    fc.assert(
      fc.property(sceneArb, (sc) => {
        const a = compile(sc);
        const b = compile(structuredClone(sc));
        for (let f = 0; f < 150; f++) {
          step(a);
          step(b);
        }
        const fa = frameOf(a);
        const fb = frameOf(b);
        fa.layers.forEach((l, i) =>
          l.strokes.forEach((s, j) =>
            expect(Array.from(s.xy)).toEqual(Array.from(fb.layers[i].strokes[j].xy)),
          ),
        );
      }),
      { numRuns: 10 },
    );
  });
});
