/**
 * A closed stroke's compiled samples start where a run of constraints does
 * (strokeState.ts, loopStart), not at its drawn start. The editor's constraint brush
 * relies on compiledStart to line the drawn samples up with the compiled ones: when it
 * did not, brushing Rigidity over a flag's pole side marked its top edge.
 */
import { describe, expect, it } from 'vitest';
import { compileStroke, compiledStart } from '../src/core/strokes/strokeState.ts';
import { sampleStroke } from '../src/core/strokes/sampleStroke.ts';
import { defaultStroke } from '../src/core/format/sceneDefaults.ts';
import type { Range, Stroke } from '../src/core/index.ts';

function flag(anchors: Range[], rigid: Range[] = []): Stroke {
  return {
    ...defaultStroke('f', [
      [400, 220],
      [400, 400],
      [700, 400],
      [700, 220],
    ]),
    closed: true,
    fill: '#dc2626',
    anchors,
    rigid,
  };
}

describe('where a loop’s compiled samples start', () => {
  it('is the drawn samples turned by compiledStart, for loops with and without constraints', () => {
    for (const doc of [
      flag([]),
      flag([[0, 0.2]]),
      flag(
        [
          [0, 0.2],
          [0.95, 1],
        ],
        [[0.2, 0.3]],
      ),
      flag([[0.4, 0.6]]),
    ]) {
      const smp = sampleStroke(doc.points, doc.closed);
      const n = smp.u.length;
      const start = compiledStart(smp.u, doc);
      const st = compileStroke(doc);
      expect(st.count).toBe(n);
      for (let k = 0; k < n; k++) {
        const i = (k + start) % n;
        expect(st.s.home[k * 2]).toBe(smp.xy[i * 2]);
        expect(st.s.home[k * 2 + 1]).toBe(smp.xy[i * 2 + 1]);
      }
    }
  });

  it('starts at the first sample after a run of constraints, and at 0 with none or for a line', () => {
    const smp = sampleStroke(flag([]).points, true);
    // Pole side anchored (the first 180 of 960 px, with 15 px of each edge by its ends).
    const pole = compiledStart(
      smp.u,
      flag([
        [0, 195 / 960],
        [945 / 960, 1],
      ]),
    );
    expect(smp.u[pole]).toBeGreaterThan(195 / 960);
    expect(smp.u[pole - 1]).toBeLessThanOrEqual(195 / 960);
    expect(compiledStart(smp.u, flag([]))).toBe(0);
    expect(compiledStart(smp.u, { ...flag([[0.4, 0.6]]), closed: false })).toBe(0);
  });
});
