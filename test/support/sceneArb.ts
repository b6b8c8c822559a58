/** Random valid scene documents for property tests (built directly, not through the loader). */
import fc from 'fast-check';
import type { EnergyBrush, Scene, StaticForce, Stroke, Tint } from '../../src/core/format/scene.ts';
import { brush, layer, scene, stroke } from './makeScene.ts';

// Mostly ordinary coordinates, sometimes fast-check's extreme doubles (denormals, exact
// repeats), which once made a degenerate fill hang the triangulation.
const coord = fc.oneof(
  { weight: 9, arbitrary: fc.integer({ min: 0, max: 4000 }).map((v) => v / 10) },
  { weight: 1, arbitrary: fc.double({ min: 0, max: 400, noNaN: true }) },
);
const pt = fc.tuple(coord, coord);
const range = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([a, b]): [number, number] => (a <= b ? [a, b] : [b, a]));

export const strokeArb: fc.Arbitrary<Stroke> = fc
  .record({
    points: fc.array(pt, { minLength: 2, maxLength: 12 }),
    closed: fc.boolean(),
    fill: fc.option(fc.constant('#ff0000'), { nil: null }),
    dynamic: fc.boolean(),
    anchors: fc.array(range, { maxLength: 2 }),
    rigid: fc.array(range, { maxLength: 2 }),
    rigidBody: fc.boolean(),
  })
  .map((s) => stroke(s));

const fraction = fc.double({ min: 0, max: 1, noNaN: true });

/** Colour influence: 1–4 stops in order, some keeping the stroke's colour. */
export const tintArb: fc.Arbitrary<Tint> = fc
  .record({
    stops: fc.array(
      fc.record({
        at: fraction,
        color: fc.option(fc.constantFrom('#ffd23f', '#E4572E', '#00f', '#0000'), {
          nil: null,
        }),
        opacity: fraction,
      }),
      { minLength: 1, maxLength: 4 },
    ),
    amount: fraction,
    recovery: fraction,
  })
  .map((t) => ({ ...t, stops: [...t.stops].sort((a, b) => a.at - b.at) }));

export const brushArb: fc.Arbitrary<EnergyBrush> = fc
  .record({
    particle: fc.constantFrom('wind', 'swirl', 'smoke', 'custom'),
    path: fc.array(pt, { minLength: 2, maxLength: 6 }),
    interval: fc.double({ min: 1, max: 30, noNaN: true }),
    speed: fc.double({ min: 1, max: 20, noNaN: true }),
    strength: fc.double({ min: -3, max: 3, noNaN: true }),
    size: fc.integer({ min: 1, max: 120 }),
    clockwise: fc.boolean(),
    r: fc.double({ min: 0, max: 1, noNaN: true }),
    fin: fc.double({ min: 0, max: 1, noNaN: true }),
    tint: fc.option(tintArb, { nil: null, freq: 3 }),
  })
  .map(({ r, fin, ...b }) =>
    brush({
      ...b,
      randomness: { interval: r, speed: r, strength: r, size: r },
      fade: { size: { in: fin, out: 1 - fin }, strength: { in: 0, out: fin } },
    }),
  );

export const forceArb: fc.Arbitrary<
  Pick<StaticForce, 'kind' | 'strength' | 'direction' | 'path' | 'size'>
> = fc.oneof(
  fc.record({
    kind: fc.constant('gravity' as const),
    strength: fc.double({ min: 0, max: 3, noNaN: true }),
    direction: fc
      .tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
      )
      .map(([x, y]): [number, number] => [x, y]),
    path: fc.constant([] as [number, number][]),
    size: fc.constant(80),
  }),
  fc.record({
    kind: fc.constantFrom('wind' as const, 'attractor' as const, 'repeller' as const),
    strength: fc.double({ min: -30, max: 30, noNaN: true }),
    direction: fc.constant([0, 1] as [number, number]),
    path: fc.array(pt, { minLength: 2, maxLength: 5 }),
    size: fc.integer({ min: 1, max: 200 }),
  }),
);

export const sceneArb: fc.Arbitrary<Scene> = fc
  .record({
    seed: fc.nat(),
    layers: fc.array(
      fc.record({
        stretch: fc.integer({ min: 0, max: 10 }),
        rigidity: fc.double({ min: 0, max: 1, noNaN: true }),
        strokes: fc.array(strokeArb, { minLength: 1, maxLength: 3 }),
        brushes: fc.array(brushArb, { minLength: 1, maxLength: 3 }),
        forces: fc.array(forceArb, { maxLength: 2 }),
        motion: fc.option(
          fc.constant({
            points: [
              [0, 0, 0],
              [40, 30, -20],
            ] as [number, number, number][],
            speed: 1.5,
          }),
          { nil: null },
        ),
      }),
      { minLength: 1, maxLength: 2 },
    ),
  })
  .map(({ seed, layers }) => {
    let sid = 0;
    let bid = 0;
    let fid = 0;
    const custom = {
      id: 'custom',
      name: 'Custom',
      color: '#ff00ff',
      resolution: 4,
      keyframes: [
        { lifetime: 3, field: Array.from({ length: 32 }, (_, k) => Math.sin(k)) },
        { lifetime: 2, field: Array.from({ length: 32 }, (_, k) => Math.cos(k * 3)) },
      ],
    };
    return scene({
      seed,
      particles: [custom],
      layers: layers.map((l, i) =>
        layer({
          ...l,
          id: `l${i}`,
          strokes: l.strokes.map((s) => ({ ...s, id: `s${sid++}` })),
          brushes: l.brushes.map((b) => ({ ...b, id: `b${bid++}` })),
          forces: l.forces.map((f) => ({ ...f, id: `f${fid++}` })),
        }),
      ),
    });
  });
