import { describe, expect, it } from 'vitest';
import { loadScene } from '../src/core/load/loadScene.ts';
import {
  addStop,
  moveStop,
  removeStop,
  TINT_PRESETS,
  tintGradientCss,
} from '../src/editor/controls/tintEdits.ts';
import type { Tint } from '../src/core/format/scene.ts';
import { brush, layer, scene } from './support/makeScene.ts';

const two: Tint = {
  stops: [
    { at: 0, color: '#ff0000', opacity: 1 },
    { at: 1, color: '#0000ff', opacity: 0.5 },
  ],
  amount: 0.2,
  recovery: 0.02,
};

describe('colour change edits', () => {
  it('every preset is a tint the loader accepts unchanged', () => {
    for (const p of TINT_PRESETS) {
      const doc = scene({
        layers: [
          layer({
            brushes: [
              brush({
                path: [
                  [0, 0],
                  [0, 9],
                ],
                tint: p.tint,
              }),
            ],
          }),
        ],
      });
      const r = loadScene(doc);
      expect(r.ok, p.name).toBe(true);
      if (r.ok) expect(r.scene.layers[0].brushes[0].tint).toEqual(p.tint);
    }
  });

  it('adds a stop in the widest gap, keeping the stops in order', () => {
    const t = addStop(two);
    expect(t.stops.map((s) => s.at)).toEqual([0, 0.5, 1]);
    const t2 = addStop(t);
    expect(t2.stops.map((s) => s.at)).toEqual([0, 0.25, 0.5, 1]);
    // One stop at 0.8: the widest gap is before it.
    const one = addStop({ ...two, stops: [{ at: 0.8, color: null, opacity: 0.3 }] });
    expect(one.stops.map((s) => s.at)).toEqual([0.4, 0.8]);
    expect(one.stops[0]).toMatchObject({ color: null, opacity: 0.3 });
    expect(two.stops).toHaveLength(2); // not mutated
  });

  it('moves a stop only between its neighbours, and never removes the last one', () => {
    const t = addStop(two);
    expect(moveStop(t, 1, 2).stops[1].at).toBe(1);
    expect(moveStop(t, 1, -1).stops[1].at).toBe(0);
    expect(moveStop(t, 0, 0.7).stops[0].at).toBe(0.5);
    expect(removeStop(t, 1).stops.map((s) => s.at)).toEqual([0, 1]);
    const single = removeStop(removeStop(t, 2), 1);
    expect(removeStop(single, 0)).toBe(single);
  });

  it('previews a stop without a colour in the stroke colour given, opacity as transparency', () => {
    const css = tintGradientCss(
      { ...two, stops: [{ at: 0, color: null, opacity: 0.25 }, two.stops[1]] },
      '#123456',
    );
    expect(css).toBe(
      'linear-gradient(to right, color-mix(in srgb, #123456 25%, transparent) 0%, ' +
        'color-mix(in srgb, #0000ff 50%, transparent) 100%)',
    );
  });
});
