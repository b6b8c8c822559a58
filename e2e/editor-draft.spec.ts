import { expect, test, type Page } from '@playwright/test';
import { button, canvas, countNear, pixelsOf, watchProblems } from './support/canvasPage.ts';

/*
 * Issue 13 item 4: draft playback. The timeline's Playback quality: Draft paints the
 * scene at half resolution while playing, and full quality again once paused; Full
 * never drafts. The state is read from the scene worker's frame reports.
 */

let problems: string[] = [];
test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
});
test.afterEach(() => expect(problems).toEqual([]));

/** What the worker reported of the last frame it painted: a draft or not, and the frame. */
function shown(page: Page): Promise<{ draft: boolean; frame: number } | null> {
  return page.evaluate(() => {
    const sim = (
      window as unknown as { __ebSim: { shown?: { draft: boolean }; frameNumber: number } }
    ).__ebSim;
    return sim.shown ? { draft: sim.shown.draft, frame: sim.frameNumber } : null;
  });
}

test('Playback quality: Draft drafts while playing and not when paused; Full never drafts', async ({
  page,
}) => {
  test.skip((await shown(page)) === null, 'the animation runs on the main thread here');
  const quality = page.getByRole('combobox', { name: 'Playback quality' });
  // An automated browser starts at Full (a person's editor at Auto): see editorStore.
  await expect(quality).toHaveValue('full');
  if (await button(page, 'Play').isVisible()) await button(page, 'Play').click();

  await quality.selectOption({ label: 'Draft' });
  await expect.poll(async () => (await shown(page))?.draft).toBe(true);
  // Half the resolution, thin lines as hairlines: the scene's line is fainter and
  // softer, but it is still there.
  const ink = countNear(await pixelsOf(canvas(page)), [0x33, 0x41, 0x55], undefined, 100);
  expect(ink).toBeGreaterThan(150);

  await button(page, 'Pause').click();
  await expect.poll(async () => (await shown(page))?.draft).toBe(false);

  await quality.selectOption({ label: 'Full' });
  await button(page, 'Play').click();
  const from = (await shown(page))!.frame;
  await expect.poll(async () => (await shown(page))!.frame).toBeGreaterThan(from + 30);
  expect((await shown(page))!.draft).toBe(false);
});

test('the animation is stepped in one worker and painted in another, which reports each frame', async ({
  page,
}) => {
  test.skip((await shown(page)) === null, 'the animation runs on the main thread here');
  const workers = () => page.workers().map((w) => w.url());
  await expect.poll(() => workers().filter((u) => /sceneWorker/.test(u)).length).toBe(1);
  expect(workers().filter((u) => /scenePainter/.test(u))).toHaveLength(1);
  if (await button(page, 'Play').isVisible()) await button(page, 'Play').click();
  const from = (await shown(page))!.frame;
  await expect.poll(async () => (await shown(page))!.frame).toBeGreaterThan(from + 10);
});
