import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { compileStroke, type StrokeState } from '../src/core/strokeState.ts';
import { resampleStroke } from '../src/core/resample.ts';
import { applyStretch } from '../src/core/stretch.ts';
import { applyBend, limitTurns } from '../src/core/bend.ts';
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
});
