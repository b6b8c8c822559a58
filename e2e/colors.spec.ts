import { expect, test } from '@playwright/test';
import { isCssColor } from '../src/core/format/isCssColor.ts';
import { canvasTakes, COLOR_CORPUS, REFUSED_ON_PURPOSE } from '../test/support/colorCorpus.ts';

/*
 * Issue 15 item 6: the scene validator accepts exactly the colours Chromium's canvas
 * draws (test/isCssColor.test.ts does the same against the Node canvas), so a colour
 * that validates is never drawn as the previous stroke's colour in the editor or the player.
 */
test('the validator and Chromium’s canvas agree on every string of the colour corpus', async ({
  page,
}) => {
  await page.goto('about:blank');
  // The shared helper's own source, run on an OffscreenCanvas of the page.
  const verdicts = await page.evaluate<boolean[]>(
    `(() => {
      const takes = ${canvasTakes.toString()};
      const ctx = new OffscreenCanvas(1, 1).getContext('2d');
      return ${JSON.stringify(COLOR_CORPUS)}.map((s) => takes(ctx, s));
    })()`,
  );
  expect(verdicts).toHaveLength(COLOR_CORPUS.length);
  const disagree: string[] = [];
  COLOR_CORPUS.forEach((s, i) => {
    if (isCssColor(s) !== (verdicts[i] && !REFUSED_ON_PURPOSE.has(s)))
      disagree.push(`${JSON.stringify(s)}: canvas ${verdicts[i]}`);
  });
  expect(disagree).toEqual([]);
  for (const s of REFUSED_ON_PURPOSE) expect(verdicts[COLOR_CORPUS.indexOf(s)], s).toBe(true);
});
