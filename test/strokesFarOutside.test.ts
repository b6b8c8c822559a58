import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { formatSceneError, parseSceneText } from '../src/core/load/loadScene.ts';
import { runCliIn } from './support/runCli.ts';

/*
 * Issue 15 item 4: a typo that makes a giant stroke (one coordinate ×1000 in the water
 * example) loads, with a warning that names the stroke and its farthest point.
 */
const waterText = readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8');
/** The water example with point 5 of stroke 3 multiplied by `k` in y. */
function typo(k: number): string {
  const doc = JSON.parse(waterText);
  const p = doc.layers[0].strokes[3].points[5];
  p[1] *= k;
  return JSON.stringify(doc);
}

describe('strokes far outside the canvas', () => {
  it('a coordinate ×1000 in the water example loads with a warning naming the stroke', () => {
    const r = parseSceneText(typo(1000));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    // The stroke is 73,000 samples long, but a step of them is not heavy (the cost
    // model: about 46 ms; 19 ms measured): the one warning is the typo's.
    expect(r.warnings.map((w) => w.path)).toEqual(['layers[0].strokes[3].points[5]']);
    const [w] = r.warnings;
    expect(formatSceneError(w)).toMatch(
      /stroke "water3" reaches \([\d.]+, \d{5,}\).*800×600 canvas/,
    );
  });

  it('no warning for the examples, nor within the canvas’s size beyond its edges', () => {
    for (const name of [
      'water',
      'smoke',
      'flag',
      'fire',
      'hair',
      'torch',
      'cloth',
      'banner',
      'exercise',
    ]) {
      const r = parseSceneText(
        readFileSync(new URL(`../examples/${name}.json`, import.meta.url), 'utf8'),
      );
      expect(r.ok && r.warnings, name).toEqual([]);
    }
    // y = 1.9 × 600 is 540 px below the bottom edge, less than the canvas's height.
    const doc = JSON.parse(waterText);
    doc.layers[0].strokes[0].points[0] = [-790, 1190];
    const r = parseSceneText(JSON.stringify(doc));
    expect(r.ok && r.warnings).toEqual([]);
    doc.layers[0].strokes[0].points[0] = [-801, 0];
    const left = parseSceneText(JSON.stringify(doc));
    expect(left.ok && left.warnings.map((w) => w.path)).toEqual(['layers[0].strokes[0].points[0]']);
  });

  it('validate prints the warning and says ok', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'eb-far-'));
    writeFileSync(join(dir, 'water.json'), typo(1000));
    const run = await runCliIn(dir, ['validate', 'water.json']);
    expect(run.code).toBe(0);
    expect(run.stdout.trim()).toBe('ok');
    expect(run.stderr).toMatch(
      /^warning: water\.json: layers\[0\]\.strokes\[3\]\.points\[5\]: stroke "water3" reaches/,
    );
  });
});
