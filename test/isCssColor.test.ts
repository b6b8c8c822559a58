import { describe, expect, it } from 'vitest';
import { createCanvas } from '@napi-rs/canvas';
import { isCssColor } from '../src/core/format/isCssColor.ts';
import { loadScene } from '../src/core/load/loadScene.ts';
import {
  canvasTakes,
  COLOR_CORPUS,
  ISSUE_15_COLORS,
  REFUSED_ON_PURPOSE,
} from './support/colorCorpus.ts';

/*
 * Issue 15 item 6: the loader accepts exactly the colours the renderer draws. In Node
 * the renderer is @napi-rs/canvas; e2e/colors.spec.ts checks the same corpus against
 * Chromium's canvas.
 */
describe('colours, against the Node canvas', () => {
  const ctx = createCanvas(1, 1).getContext('2d');

  it('the validator and the canvas agree on every string of the corpus', () => {
    const disagree: string[] = [];
    for (const s of COLOR_CORPUS) {
      const canvas = canvasTakes(ctx, s);
      const expected = canvas && !REFUSED_ON_PURPOSE.has(s);
      if (isCssColor(s) !== expected) disagree.push(`${JSON.stringify(s)}: canvas ${canvas}`);
    }
    expect(disagree).toEqual([]);
    expect(COLOR_CORPUS.length).toBeGreaterThan(1000);
  });

  it('every string refused on purpose is one the canvas takes (the list is not stale)', () => {
    for (const s of REFUSED_ON_PURPOSE) expect(canvasTakes(ctx, s), s).toBe(true);
  });

  it.each(ISSUE_15_COLORS)('refuses %j, which the canvas ignores, with its path', (c) => {
    expect(canvasTakes(ctx, c)).toBe(false);
    const r = loadScene({
      format: 'energy-brushes-scene',
      version: 1,
      width: 10,
      height: 10,
      background: c,
      layers: [],
    });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.map((e) => e.path)).toEqual(['background']);
  });
});
