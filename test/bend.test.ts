import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { compileStroke, type StrokeState } from '../src/core/strokes/strokeState.ts';
import { resampleStroke } from '../src/core/strokes/resample.ts';
import { applyStretch } from '../src/core/strokes/stretch.ts';
import { applyBend } from '../src/core/strokes/bend.ts';
import { limitTurns } from '../src/core/strokes/limitTurns.ts';
import { compile, parseSceneText, step, type Point } from '../src/core/index.ts';
import { stroke } from './support/makeScene.ts';

/**
 * The "edges zig-zag" issue: sample-level kinks (a turn of more than 60° at a sample
 * between two segments both shorter than 10 px) that the drawn shape does not have.
 */
const COS_KINK = Math.cos(Math.PI / 3);

/** Indices of the samples that turn by more than 60° between segments shorter than 10 px. */
function kinks(st: StrokeState): number[] {
  const { xy } = st.s;
  const n = st.count;
  const out: number[] = [];
  for (let i = 0; i < n; i++) {
    if (!st.closed && (i === 0 || i === n - 1)) continue;
    const a = (i + n - 1) % n;
    const b = (i + 1) % n;
    const ux = xy[i * 2] - xy[a * 2];
    const uy = xy[i * 2 + 1] - xy[a * 2 + 1];
    const vx = xy[b * 2] - xy[i * 2];
    const vy = xy[b * 2 + 1] - xy[i * 2 + 1];
    const lu = Math.sqrt(ux * ux + uy * uy);
    const lv = Math.sqrt(vx * vx + vy * vy);
    if (lu >= 10 || lv >= 10 || lu === 0 || lv === 0) continue;
    if ((ux * vx + uy * vy) / (lu * lv) < COS_KINK) out.push(i);
  }
  return out;
}

/** The lengths of the stroke's segments (a loop's closing one last). */
function segmentLengths(st: StrokeState): number[] {
  const { xy } = st.s;
  const out: number[] = [];
  const segments = st.closed ? st.count : st.count - 1;
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % st.count;
    out.push(Math.hypot(xy[j * 2] - xy[i * 2], xy[j * 2 + 1] - xy[i * 2 + 1]));
  }
  return out;
}

const shortestSegment = (st: StrokeState) => Math.min(...segmentLengths(st));
const longestSegment = (st: StrokeState) => Math.max(...segmentLengths(st));

/** A straight stroke along x from 0 to `length`, sampled at 6 px, anchored over `anchors`. */
function straightLine(length: number, anchors: [number, number][] = []): StrokeState {
  return compileStroke(
    stroke({
      points: [
        [0, 0],
        [length, 0],
      ],
      anchors,
    }),
  );
}

/** A seeded stand-in for the rounding noise a real flow leaves on a straight line. */
function noise(seed: number): () => number {
  let s = seed;
  return () => (s = (s * 16807) % 2147483647) / 2147483647 - 0.5;
}

/**
 * One frame of a converging flow x′ = x − 0.02·(x − cx) (the line shortens by 2% a
 * frame toward its middle) with a millionth of a px of noise across it, then stretch
 * and resampling, as the step runs them.
 */
function squeeze(st: StrokeState, cx: number, iterations: number, rnd: () => number): void {
  const { xy } = st.s;
  for (let i = 0; i < st.count; i++) {
    xy[i * 2] -= 0.02 * (xy[i * 2] - cx);
    xy[i * 2 + 1] += 1e-6 * rnd();
  }
  applyStretch(st, iterations);
  resampleStroke(st);
}

describe('bending (no sample-level sawtooth)', () => {
  it('a straight stroke squeezed by a converging flow stays smooth under strong stretch', () => {
    // Without a bending term the stretch's pushes buckle the line into the sawtooth
    // mode: 47 of its 49 inner samples kinked after 60 frames.
    const st = compileStroke(
      stroke({
        points: [
          [100, 100],
          [400, 100],
        ],
      }),
    );
    const rnd = noise(1);
    for (let f = 0; f < 60; f++) {
      squeeze(st, 250, 40, rnd);
      expect(kinks(st), `frame ${f}`).toEqual([]);
    }
  });

  it('keeps the corners of a drawn zig-zag and of a rectangle while they move', () => {
    const zigzag: Point[] = [];
    for (let k = 0; k <= 8; k++) zigzag.push([100 + 24 * k, k % 2 ? 124 : 100]);
    const shapes = [
      compileStroke(stroke({ points: zigzag })),
      compileStroke(
        stroke({
          points: [
            [100, 100],
            [220, 100],
            [220, 160],
            [100, 160],
          ],
          closed: true,
        }),
      ),
    ];
    for (const st of shapes) {
      const drawn = kinks(st).length;
      expect(drawn).toBeGreaterThanOrEqual(4);
      // Each frame the shape turns by 0.01 rad, shrinks by 0.2% and drifts by 0.5 px;
      // stretch pushes it back and resampling renews its free samples. No drawn
      // corner may be rounded off, and no new one appear (the old code buckled the
      // straight parts: 22 and 26 kinks after 120 frames; interpolating the drawn
      // bend in resampling instead of moving it rounded the zig-zag off).
      const c = Math.cos(0.01);
      const sn = Math.sin(0.01);
      for (let f = 0; f < 120; f++) {
        const { xy } = st.s;
        for (let i = 0; i < st.count; i++) {
          const x = xy[i * 2] - 160;
          const y = xy[i * 2 + 1] - 130;
          xy[i * 2] = 160 + 0.998 * (c * x - sn * y) + 0.5;
          xy[i * 2 + 1] = 130 + 0.998 * (sn * x + c * y);
        }
        applyStretch(st, 20);
        resampleStroke(st);
      }
      const now = kinks(st).length;
      expect(now).toBeGreaterThanOrEqual(drawn);
      expect(now).toBeLessThanOrEqual(drawn + 2);
    }
  });

  it('bending leaves a stroke at its drawn shape untouched, bit for bit', () => {
    const st = compileStroke(
      stroke({
        points: [
          [0, 0],
          [60, 0],
          [60, 60],
          [90, 20],
        ],
      }),
    );
    const before = st.s.xy.slice(0, st.count * 2);
    applyBend(st);
    expect(st.s.xy.slice(0, st.count * 2)).toEqual(before);
  });

  it('the flag example (issue: 16% of its samples kinked at frame 82) has no new kinks', () => {
    const r = parseSceneText(readFileSync('examples/flag.json', 'utf8'));
    if (!r.ok) throw new Error('flag.json does not load');
    const w = compile(r.scene);
    const cloth = () => w.layers[1].strokes[0];
    // Its four drawn corners (two anchored at the pole, two free) are kinks by design.
    const drawn = kinks(cloth()).length;
    for (let f = 1; f <= 120; f++) {
      step(w);
      expect(kinks(cloth()).length, `frame ${f}`).toBeLessThanOrEqual(drawn);
    }
  });
});

describe('the turn limit', () => {
  it('opens a sharp fold into a rounder tip, and keeps drawn corners', () => {
    // A straight line whose second half a flow has folded back at 140°: a sharp V
    // whose tip is one sample (the cusps the smoke example showed).
    const st = compileStroke(
      stroke({
        points: [
          [0, 0],
          [120, 0],
        ],
      }),
    );
    const { xy } = st.s;
    const mid = Math.floor(st.count / 2);
    const turn = (140 * Math.PI) / 180;
    for (let i = mid + 1; i < st.count; i++) {
      const d = (i - mid) * 6;
      xy[i * 2] = xy[mid * 2] + d * Math.cos(turn);
      xy[i * 2 + 1] = d * Math.sin(turn);
    }
    expect(kinks(st).length).toBeGreaterThan(0);
    limitTurns(st);
    expect(kinks(st)).toEqual([]);
    for (const v of xy.subarray(0, st.count * 2)) expect(Number.isFinite(v)).toBe(true);

    // A drawn zig-zag of sharp corners keeps every one of them.
    const zig = compileStroke(
      stroke({
        points: [
          [0, 0],
          [6, 6],
          [12, 0],
          [18, 6],
          [24, 0],
        ],
      }),
    );
    const before = Array.from(zig.s.xy.subarray(0, zig.count * 2));
    limitTurns(zig);
    expect(Array.from(zig.s.xy.subarray(0, zig.count * 2))).toEqual(before);
  });

  it('moves no anchored sample', () => {
    const st = compileStroke(
      stroke({
        points: [
          [0, 0],
          [60, 0],
        ],
        anchors: [[0, 0.5]],
      }),
    );
    const { xy, anchored } = st.s;
    // The first free sample folded back beside the anchored run: a hinge.
    const j = anchored.indexOf(0);
    xy[j * 2] = xy[(j - 2) * 2];
    xy[j * 2 + 1] = 2;
    const fixed = Array.from(xy.subarray(0, j * 2));
    limitTurns(st);
    expect(Array.from(xy.subarray(0, j * 2))).toEqual(fixed);
    expect(kinks(st).filter((i) => i >= j - 1)).toEqual([]);
  });

  it('opens a hairpin whose tip lies past its neighbours’ chord without collapsing a segment', () => {
    // The smoke example's cusp: a fold narrower than the spacing, whose tip sample
    // lies behind the sample before it along the return arm. Moving the tip toward
    // the chord's nearest end left a segment of a hundredth of a pixel there.
    const st = straightLine(120);
    const { xy } = st.s;
    const mid = Math.floor(st.count / 2);
    // The return arm runs back 1.5 px above the outgoing one, its first sample a
    // spacing back from the tip, the tip itself 1 px past the sample before it.
    xy[mid * 2] = xy[(mid - 1) * 2] + 1;
    xy[mid * 2 + 1] = 0.75;
    for (let i = mid + 1; i < st.count; i++) {
      xy[i * 2] = xy[mid * 2] - (i - mid) * 6;
      xy[i * 2 + 1] = 1.5;
    }
    expect(kinks(st).length).toBeGreaterThan(0);
    limitTurns(st);
    expect(kinks(st)).toEqual([]);
    expect(shortestSegment(st)).toBeGreaterThan(1);
  });

  it('opens a fold that a flow swings back over an anchored run, frame by frame', () => {
    // The torch's base: an anchored run, and a flow that swings the free line about
    // the last anchored sample, 10° a frame, until it has folded back by 150°. The
    // anchored sample cannot move, so at every frame its free neighbours share the
    // turn: the fold's tip is rounded over several samples, none collapses.
    const st = straightLine(120, [[0, 0.5]]);
    const { xy, anchored } = st.s;
    const j = anchored.indexOf(0);
    const fixed = Array.from(xy.subarray(0, j * 2));
    const px = xy[(j - 1) * 2];
    const py = xy[(j - 1) * 2 + 1];
    const step = (10 * Math.PI) / 180;
    let turnedTooFar = 0;
    for (let frame = 1; frame <= 15; frame++) {
      for (let i = j; i < st.count; i++) {
        const dx = xy[i * 2] - px;
        const dy = xy[i * 2 + 1] - py;
        xy[i * 2] = px + dx * Math.cos(step) - dy * Math.sin(step);
        xy[i * 2 + 1] = py + dx * Math.sin(step) + dy * Math.cos(step);
      }
      if (kinks(st).length > 0) turnedTooFar++;
      limitTurns(st);
      expect(kinks(st), `frame ${frame}`).toEqual([]);
      expect(Array.from(xy.subarray(0, j * 2))).toEqual(fixed);
      expect(shortestSegment(st)).toBeGreaterThan(3);
      expect(longestSegment(st)).toBeLessThan(9);
    }
    // The swings did fold it past 60° at the anchor, frame after frame.
    expect(turnedTooFar).toBeGreaterThan(5);
  });

  it('keeps anchors, finite positions and segment lengths on any folded line or loop', () => {
    // Random lines of 6 px segments turning by up to 180° at each sample, anchored
    // at either end or not, open or closed into a loop (whose closing segment is
    // whatever the turns make it): whatever the folds, the limit moves no anchor,
    // leaves every position finite, and neither collapses a segment (the
    // tip-to-chord rule left 0.01 px) nor stretches one past four spacings (the
    // linear step alone, on a fold over 100°, would). It cannot always meet 60°: a
    // free sample between anchors may have no room.
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }), {
          minLength: 3,
          maxLength: 30,
        }),
        fc.nat({ max: 10 }),
        fc.nat({ max: 10 }),
        fc.boolean(),
        (turns, head, tail, closed) => {
          const n = turns.length + 2;
          const st = straightLine(6 * (n - 1));
          expect(st.count).toBe(n);
          st.closed = closed;
          const { xy, anchored } = st.s;
          let angle = 0;
          for (let i = 1; i < n; i++) {
            xy[i * 2] = xy[(i - 1) * 2] + 6 * Math.cos(angle);
            xy[i * 2 + 1] = xy[(i - 1) * 2 + 1] + 6 * Math.sin(angle);
            angle += turns[i - 1] ?? 0;
          }
          // Anchored runs at either end, as anchors are brushed, with three free samples at least between.
          const p = Math.min(head, n - 3);
          const q = Math.min(tail, n - 3 - p);
          for (let i = 0; i < n; i++) anchored[i] = i < p || i >= n - q ? 1 : 0;
          const before = Array.from(xy.subarray(0, n * 2));
          const lengthsBefore = segmentLengths(st);
          limitTurns(st);
          for (let i = 0; i < n; i++) {
            expect(Number.isFinite(xy[i * 2]) && Number.isFinite(xy[i * 2 + 1])).toBe(true);
            if (anchored[i])
              expect([xy[i * 2], xy[i * 2 + 1]]).toEqual([before[i * 2], before[i * 2 + 1]]);
          }
          segmentLengths(st).forEach((l, k) => {
            expect(l).toBeGreaterThan(Math.min(1, lengthsBefore[k]) - 1e-9);
            expect(l).toBeLessThan(Math.max(24, lengthsBefore[k]) + 1e-9);
          });
        },
      ),
      { numRuns: 300, seed: 1 },
    );
  });

  it('opens any single fold of a free line to turns of 60° at most', () => {
    // A gently wavy line (turns under 20°) with one fold of 63–180° anywhere: the
    // fold opens entirely.
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -0.35, max: 0.35, noNaN: true }), {
          minLength: 8,
          maxLength: 40,
        }),
        fc.nat(),
        fc.double({ min: Math.PI / 3 + 0.05, max: Math.PI, noNaN: true }),
        fc.boolean(),
        (turns, at, fold, left) => {
          const n = turns.length + 2;
          const st = straightLine(6 * (n - 1));
          const { xy } = st.s;
          const k = 1 + (at % (n - 2));
          let angle = 0;
          for (let i = 1; i < n; i++) {
            if (i === k) angle += left ? fold : -fold;
            xy[i * 2] = xy[(i - 1) * 2] + 6 * Math.cos(angle);
            xy[i * 2 + 1] = xy[(i - 1) * 2 + 1] + 6 * Math.sin(angle);
            angle += turns[i - 1];
          }
          limitTurns(st);
          expect(kinks(st)).toEqual([]);
        },
      ),
      { numRuns: 300, seed: 2 },
    );
  });

  it('opens a notch in a loop at its seam and beside it', () => {
    // A circle of 40 samples 6 px apart, one sample pushed in by 5 px: a V notch
    // turning by about 150°, at sample 0, 1 or 38 (the loop's seam is 39 → 0).
    for (const at of [0, 1, 38]) {
      const n = 40;
      const st = straightLine(6 * (n - 1));
      expect(st.count).toBe(n);
      st.closed = true;
      const { xy } = st.s;
      const r = 3 / Math.sin(Math.PI / n);
      for (let i = 0; i < n; i++) {
        const t = (2 * Math.PI * i) / n;
        const inset = i === at ? 5 : 0;
        xy[i * 2] = (r - inset) * Math.cos(t);
        xy[i * 2 + 1] = (r - inset) * Math.sin(t);
      }
      expect(kinks(st), `notch at ${at}`).toContain(at);
      limitTurns(st);
      expect(kinks(st), `notch at ${at}`).toEqual([]);
      expect(shortestSegment(st)).toBeGreaterThan(3);
    }
  });
});
