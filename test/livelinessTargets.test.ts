/**
 * Issue 22's targets, held: over seconds 10–30 of a 30 s run, every bundled example
 * and every scene a newcomer makes with the editor's defaults and a Material recipe
 * (bench/newcomerScenes.ts) moves as its element should (LIVELINESS_TARGETS: rms,
 * a flag's fly swing and outward waves, strand tips' swing, no persistent loop or
 * stub, water's ripples running downstream; and in the examples, ink changing from
 * frame to frame, the issue's target for them), and
 * keeps what held before at these amplitudes (bench/quality.ts: new kinks, no
 * runaway; a closed outline never crosses itself; the newcomer flag keeps the cloth
 * shape targets). One run per scene, measured for both.
 *
 * Not judged here: the issue-11 scenes (bench/qualityScenes.ts). Flags (a) and (b)
 * are held to the shape targets by test/quality.test.ts; the water split (c) is a
 * document of the format's defaults (no material, no swing, steady brushes), which
 * plays as it always did: a split that settles.
 */
import { describe, expect, it } from 'vitest';
import { LIVELINESS_OPTIONS, livelinessMisses } from '../bench/liveliness.ts';
import { newcomerScenes } from '../bench/newcomerScenes.ts';
import {
  allQualityScenes,
  measureScene,
  missedTargets,
  QUALITY_OPTIONS,
  validated,
  type SceneQuality,
} from '../bench/quality.ts';
import { qualityScenes } from '../bench/qualityScenes.ts';

const issue11 = new Set(qualityScenes().map((s) => s.name));
const scenes = [
  ...allQualityScenes()
    .filter((s) => !issue11.has(s.name))
    .map((s) => ({ name: `example ${s.name}`, scene: s.scene, cloth: false, ink: true })),
  ...newcomerScenes().map((s) => ({
    name: s.name,
    scene: validated(s.name, s.scene),
    cloth: s.name === 'newcomer flag',
    ink: false,
  })),
];

const runs = new Map<string, SceneQuality>();
function run(name: string): SceneQuality {
  let r = runs.get(name);
  if (!r) {
    const s = scenes.find((x) => x.name === name)!;
    r = measureScene(name, s.scene, QUALITY_OPTIONS, { ...LIVELINESS_OPTIONS, ink: s.ink });
    runs.set(name, r);
  }
  return r;
}

describe('motion you can see (issue 22)', () => {
  it('judges every example and every newcomer scene', () => {
    expect(scenes.filter((s) => s.name.startsWith('example ')).length).toBeGreaterThanOrEqual(9);
    expect(scenes.map((s) => s.name)).toEqual(
      expect.arrayContaining([
        'newcomer flag',
        'newcomer hair',
        'newcomer water',
        'newcomer smoke',
        'newcomer fire',
      ]),
    );
  });

  for (const { name, cloth, ink } of scenes) {
    describe(name, () => {
      it(`meets the liveliness targets over s 10–30${ink ? ', ink change included' : ''}`, () => {
        const r = run(name);
        expect(r.liveliness?.inkChange === null).toBe(!ink);
        expect(livelinessMisses(r.liveliness!)).toEqual([]);
        // Every dynamic layer was measured (none left out as still or empty).
        expect(r.liveliness!.layers.length).toBeGreaterThan(0);
      });

      it('keeps what held: no new kinks, no runaway, no outline crossing itself', () => {
        const r = run(name);
        const misses = r.layers.flatMap((l) =>
          missedTargets(r, l, cloth).map((m) => `${l.id}: ${m}`),
        );
        const crossings = r.layers.flatMap((l) =>
          l.shape && l.shape.crossingFrames > 0 && !l.shape.drawnCrossing
            ? [`${l.id}: crosses itself in ${l.shape.crossingFrames} frames`]
            : [],
        );
        expect([...misses, ...crossings]).toEqual([]);
      });
    });
  }
});
