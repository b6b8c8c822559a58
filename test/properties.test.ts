import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { compile, frameOf, particleCount, step } from '../src/core/sim/world.ts';
import type { Scene } from '../src/core/format/scene.ts';
import { sceneArb } from './support/sceneArb.ts';

const fraction = fc.double({ min: 0, max: 1, noNaN: true });

/**
 * sceneArb's documents with the swing, fold and gust extensions set at random in
 * 0..1 on every layer and brush (1 itself now and then: no damping, all fold).
 */
const livelySceneArb: fc.Arbitrary<Scene> = sceneArb.chain((sc) =>
  fc
    .record({
      layers: fc.array(fc.record({ swing: fc.oneof(fraction, fc.constant(1)), fold: fraction }), {
        minLength: sc.layers.length,
        maxLength: sc.layers.length,
      }),
      gusts: fc.array(fraction, { minLength: 8, maxLength: 8 }),
    })
    .map(({ layers, gusts }) => ({
      ...sc,
      layers: sc.layers.map((l, i) => ({
        ...l,
        ...layers[i],
        brushes: l.brushes.map((b, k) => ({ ...b, gust: gusts[k % gusts.length] })),
      })),
    })),
);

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

  it('with swing, fold and gust: no NaN or runaway coordinates or velocities, anchors in place', () => {
    let swinging = 0;
    fc.assert(
      fc.property(livelySceneArb, (sc) => {
        const w = compile(sc);
        for (let f = 0; f < 200; f++) step(w);
        for (const l of w.layers) {
          const { x: ox, y: oy } = l.offset;
          for (const st of l.strokes) {
            const { xy, vel, home, anchored } = st.s;
            for (let i = 0; i < st.vertexCount * 2; i++) {
              expect(Number.isFinite(xy[i])).toBe(true);
              expect(Math.abs(xy[i])).toBeLessThan(1e5);
              if (vel) expect(Number.isFinite(vel[i])).toBe(true);
            }
            if (vel) swinging++;
            if (!st.dynamic) continue;
            for (let i = 0; i < st.vertexCount; i++) {
              if (!anchored[i]) continue;
              expect(xy[i * 2]).toBe(home[i * 2] + ox);
              expect(xy[i * 2 + 1]).toBe(home[i * 2 + 1] + oy);
            }
          }
          for (let i = 0; i < l.particles.count; i++)
            expect(Number.isFinite(l.particles.strength[i])).toBe(true);
        }
      }),
      { numRuns: 12, endOnFailure: true },
    );
    // The documents must exercise inertia, not only layers that never swing.
    expect(swinging).toBeGreaterThan(6);
  }, 120_000);
});
