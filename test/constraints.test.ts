import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { compileStroke, MAX_STROKE_CAPACITY } from '../src/core/strokes/strokeState.ts';
import { resampleStroke } from '../src/core/strokes/resample.ts';
import { applyStretch } from '../src/core/strokes/stretch.ts';
import { solveRigidSegment } from '../src/core/strokes/rigidity.ts';
import { sampleStroke } from '../src/core/strokes/sampleStroke.ts';
import { line, stroke } from './support/makeScene.ts';

function length(xy: Float64Array, n: number): number {
  let l = 0;
  for (let i = 1; i < n; i++)
    l += Math.hypot(xy[i * 2] - xy[i * 2 - 2], xy[i * 2 + 1] - xy[i * 2 - 1]);
  return l;
}

describe('sampling', () => {
  it('samples at 6 px of arc length, ends on the last point, pressure scales width', () => {
    const smp = sampleStroke(
      [
        [0, 0, 1],
        [60, 0, 0.5],
      ],
      false,
    );
    expect(smp.u.length).toBe(11);
    expect(smp.spacing).toBeCloseTo(6);
    expect(smp.xy[20]).toBeCloseTo(60);
    expect(smp.pressure[5]).toBeCloseTo(0.75);
    const st = compileStroke(
      stroke({
        points: [
          [0, 0, 1],
          [60, 0, 0.5],
        ],
        width: 4,
      }),
    );
    expect(st.s.width[0]).toBeCloseTo(4);
    expect(st.s.width[10]).toBeCloseTo(2);
  });

  it('closed strokes form a loop of samples; a single point is one sample', () => {
    const sq = sampleStroke(
      [
        [0, 0],
        [60, 0],
        [60, 60],
        [0, 60],
      ],
      true,
    );
    expect(sq.closed).toBe(true);
    expect(sq.u.length).toBe(40);
    const dot = sampleStroke([[5, 5]], false);
    expect(dot.u.length).toBe(1);
  });

  it('anchor and rigid ranges become per-sample flags', () => {
    const st = compileStroke(
      stroke({ points: line(0, 60, 0), anchors: [[0, 0.1]], rigid: [[0.5, 0.7]] }),
    );
    expect(Array.from(st.s.anchored.subarray(0, 11))).toEqual([1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
    expect(Array.from(st.s.rigid.subarray(0, 11))).toEqual([0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0]);
  });
});

describe('resampling', () => {
  it("scales the stretch targets as in the paper's Figure 23: 3 pairs → 5 pairs = 60%", () => {
    // 11 samples 6 px apart; 0..3 and 6..10 anchored, 4 and 5 free: the free curve 3 → 4 → 5 → 6 has 3 pairs.
    const st = compileStroke(
      stroke({
        points: line(0, 60, 0),
        anchors: [
          [0, 0.35],
          [0.55, 1],
        ],
      }),
    );
    expect(st.count).toBe(11);
    // Pull the right anchored part 12 px to the right: the free curve is now 30 px long.
    for (let i = 6; i < 11; i++) st.s.xy[i * 2] += 12;
    st.s.xy[4 * 2] += 4;
    st.s.xy[5 * 2] += 8;
    resampleStroke(st);
    // 4 anchored + 5 anchored kept, 30 px / 6 px = 5 pairs → 4 new free samples.
    expect(st.count).toBe(13);
    const xs = Array.from({ length: 13 }, (_, i) => st.s.xy[i * 2]);
    expect(xs.slice(4, 8).map((x) => +x.toFixed(6))).toEqual([24, 30, 36, 42]);
    // Targets of the five new pairs: 18 px of target shared by 5 pairs = 3.6 px (60% of 6).
    for (let i = 4; i <= 8; i++) expect(st.s.rest[i]).toBeCloseTo(3.6);
    // Anchored samples are untouched and keep their flags.
    expect(Array.from(st.s.anchored.subarray(0, 13))).toEqual([
      1, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1, 1, 1,
    ]);
  });

  it('keeps the spacing of free strokes at 6 px and the total target length', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: -30, max: 30, noNaN: true }),
            fc.double({ min: -30, max: 30, noNaN: true }),
          ),
          {
            minLength: 20,
            maxLength: 20,
          },
        ),
        (noise) => {
          const st = compileStroke(stroke({ points: line(0, 300, 100) }));
          const targetBefore = st.s.rest.subarray(1, st.count).reduce((a, b) => a + b, 0);
          // Bend the stroke smoothly.
          for (let i = 0; i < st.count; i++) {
            const k = Math.floor((i / st.count) * noise.length);
            st.s.xy[i * 2] += noise[k][0];
            st.s.xy[i * 2 + 1] += noise[k][1];
          }
          resampleStroke(st);
          const n = st.count;
          const gaps: number[] = [];
          for (let i = 1; i < n; i++) {
            gaps.push(
              Math.hypot(
                st.s.xy[i * 2] - st.s.xy[i * 2 - 2],
                st.s.xy[i * 2 + 1] - st.s.xy[i * 2 - 1],
              ),
            );
          }
          const mean = gaps.reduce((a, b) => a + b, 0) / gaps.length;
          expect(mean).toBeGreaterThan(4.5);
          expect(mean).toBeLessThan(7.5);
          const targetAfter = st.s.rest.subarray(1, n).reduce((a, b) => a + b, 0);
          expect(targetAfter).toBeCloseTo(targetBefore, 6);
        },
      ),
      { numRuns: 30 },
    );
  });

  it('resamples a closed free loop into a loop and keeps its closing target', () => {
    const st = compileStroke(
      stroke({
        points: [
          [0, 0],
          [120, 0],
          [120, 120],
          [0, 120],
        ],
        closed: true,
      }),
    );
    const total = st.s.rest.subarray(0, st.count).reduce((a, b) => a + b, 0);
    for (let i = 0; i < st.count; i++) st.s.xy[i * 2] *= 1.5;
    resampleStroke(st);
    expect(st.closed).toBe(true);
    expect(st.s.rest.subarray(0, st.count).reduce((a, b) => a + b, 0)).toBeCloseTo(total, 6);
    expect(st.count).toBe(100); // perimeter 600 px
  });

  it('stops growing at the capacity and keeps the shape coarser', () => {
    const st = compileStroke(stroke({ points: line(0, 60, 0) }));
    // Stretch a 60 px stroke to 600 km: far beyond any capacity.
    for (let i = 0; i < st.count; i++) st.s.xy[i * 2] *= 1e5;
    resampleStroke(st);
    expect(st.count).toBeLessThanOrEqual(st.capacity);
    expect(st.capacity).toBeLessThanOrEqual(MAX_STROKE_CAPACITY);
    expect(st.s.xy[(st.count - 1) * 2]).toBeCloseTo(6e6);
  });

  it('leaves rigid samples in place and in order', () => {
    const st = compileStroke(stroke({ points: line(0, 120, 0), rigid: [[0.4, 0.6]] }));
    const rigidBefore: number[] = [];
    for (let i = 0; i < st.count; i++) if (st.s.rigid[i]) rigidBefore.push(st.s.xy[i * 2]);
    for (let i = 0; i < st.count; i++) st.s.xy[i * 2] *= 2; // stretch everything
    resampleStroke(st);
    const rigidAfter: number[] = [];
    for (let i = 0; i < st.count; i++) if (st.s.rigid[i]) rigidAfter.push(st.s.xy[i * 2]);
    expect(rigidAfter).toEqual(rigidBefore.map((x) => x * 2));
  });
});

describe('stretch', () => {
  it('reduces the length error every iteration and never moves anchored samples', () => {
    const st = compileStroke(stroke({ points: line(0, 120, 0), anchors: [[0, 0]] }));
    const n = st.count;
    const rest = length(st.s.xy, n);
    for (let i = 0; i < n; i++) st.s.xy[i * 2 + 1] = Math.sin(i) * 8; // crumple: longer than rest
    let err = Math.abs(length(st.s.xy, n) - rest);
    for (let k = 0; k < 5; k++) {
      applyStretch(st, 1);
      const e = Math.abs(length(st.s.xy, n) - rest);
      expect(e).toBeLessThan(err);
      err = e;
      expect(st.s.xy[0]).toBe(0);
      expect(st.s.xy[1]).toBe(0);
    }
  });

  it('moves each free sample of a pair by half the error', () => {
    const st = compileStroke(
      stroke({
        points: [
          [0, 0],
          [6, 0],
        ],
      }),
    );
    st.s.xy[2] = 10; // pair stretched from 6 to 10
    applyStretch(st, 1);
    expect(st.s.xy[0]).toBeCloseTo(2);
    expect(st.s.xy[2]).toBeCloseTo(8);
  });
});

describe('rigidity (as-rigid-as-possible)', () => {
  /** An L-shaped rigid stroke: its corner is a control point (a sharp turn). */
  const points: [number, number][] = [
    ...line(0, 60, 0, 6),
    ...Array.from({ length: 10 }, (_, k): [number, number] => [60, 6 * (k + 1)]),
  ];

  it('reproduces the rest shape when the controls move rigidly', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: -200, max: 200, noNaN: true }),
        fc.double({ min: -200, max: 200, noNaN: true }),
        (angle, tx, ty) => {
          const st = compileStroke(stroke({ points, rigid: [[0, 1]] }));
          expect(st.segments.length).toBe(1);
          const seg = st.segments[0];
          const rest = st.s.xy.slice(0, st.count * 2);
          const c = Math.cos(angle);
          const s = Math.sin(angle);
          const xy = st.s.xy;
          // Move every sample by the rigid motion, then scramble the free ones.
          for (let i = 0; i < st.count; i++) {
            const x = rest[i * 2];
            const y = rest[i * 2 + 1];
            xy[i * 2] = c * x - s * y + tx;
            xy[i * 2 + 1] = s * x + c * y + ty;
            if (seg.free[i] >= 0) {
              xy[i * 2] += Math.sin(i * 7) * 10;
              xy[i * 2 + 1] += Math.cos(i * 3) * 10;
            }
          }
          solveRigidSegment(seg, xy, 0, 1);
          for (let i = 0; i < st.count; i++) {
            const x = rest[i * 2];
            const y = rest[i * 2 + 1];
            expect(xy[i * 2]).toBeCloseTo(c * x - s * y + tx, 1);
            expect(xy[i * 2 + 1]).toBeCloseTo(s * x + c * y + ty, 1);
          }
        },
      ),
      { numRuns: 50 },
    );
  });

  it('treats ends and sharp turns as controls, and blends each step by the strength', () => {
    const st = compileStroke(stroke({ points, rigid: [[0, 1]] }));
    const seg = st.segments[0];
    expect(seg.free[0]).toBe(-1);
    expect(seg.free[seg.m - 1]).toBe(-1);
    expect(seg.free[10]).toBe(-1); // the corner at (60, 0)
    expect(seg.free[5]).toBeGreaterThanOrEqual(0);
    const xy = st.s.xy;
    const y5 = xy[11];
    xy[11] += 10; // push a free sample off the line
    solveRigidSegment(seg, xy, 0, 0.5);
    // ARAP takes it half way back (5 px), the rigid fit half of the rest (2.5 px, plus
    // the fit's own shift of ~10/20 px toward the pushed sample).
    expect(xy[11]).toBeGreaterThan(y5 + 2);
    expect(xy[11]).toBeLessThan(y5 + 3.5);
  });
});
