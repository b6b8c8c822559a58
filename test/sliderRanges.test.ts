/**
 * Every end of every slider range of the editor is a value the loader accepts: a
 * slider can never make a scene that does not open again.
 */
import { describe, expect, it } from 'vitest';
import { formatSceneError, loadScene, type Scene } from '../src/core/index.ts';
import {
  BRUSH_RANGES,
  LAYER_RANGES,
  STROKE_RANGES,
  type SliderRange,
} from '../src/editor/state/sliderRanges.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

function loads(doc: Scene): string[] {
  const r = loadScene(JSON.parse(JSON.stringify(doc)));
  return r.ok ? [] : r.errors.map(formatSceneError);
}

const ends = (r: SliderRange) => [r.min, r.max, r.min + r.step];

describe('slider ranges', () => {
  it('stay inside the loader for brushes, layers and strokes', () => {
    for (const [key, range] of Object.entries(BRUSH_RANGES)) {
      for (const v of ends(range)) {
        const doc = scene({
          layers: [layer({ brushes: [brush({ path: line(0, 200, 100), [key]: v })] })],
        });
        expect(loads(doc), `brush ${key} = ${v}`).toEqual([]);
      }
    }
    for (const [key, range] of Object.entries(LAYER_RANGES)) {
      for (const v of ends(range)) {
        expect(loads(scene({ layers: [layer({ [key]: v })] })), `layer ${key} = ${v}`).toEqual([]);
      }
    }
    for (const [key, range] of Object.entries(STROKE_RANGES)) {
      for (const v of ends(range)) {
        const doc = scene({
          layers: [layer({ strokes: [stroke({ points: line(0, 200, 100), [key]: v })] })],
        });
        expect(loads(doc), `stroke ${key} = ${v}`).toEqual([]);
      }
    }
  });

  it('are ranges a slider can show: min below max, a step that fits', () => {
    for (const r of [
      ...Object.values(BRUSH_RANGES),
      ...Object.values(LAYER_RANGES),
      ...Object.values(STROKE_RANGES),
    ]) {
      expect(r.min).toBeLessThan(r.max);
      expect(r.step).toBeGreaterThan(0);
      expect(r.step).toBeLessThanOrEqual(r.max - r.min);
    }
  });
});
