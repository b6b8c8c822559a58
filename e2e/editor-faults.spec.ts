import { expect, test, type Page } from '@playwright/test';
import { button, watchProblems } from './support/canvasPage.ts';

/*
 * The editor's faults (issue 26), met as a user meets them: a worker that dies or
 * fails while they work. The document lives on the main thread; what must hold is
 * that the animation comes back by itself, at the frame it was showing, with every
 * edit made meanwhile, and that the page says what happened.
 */

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(20);
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

interface SimHandle {
  frameNumber: number;
  restarts: number;
  shown: { currentDocument: boolean };
  snapshot(): Promise<{ layers: unknown[] }>;
  worker: Worker;
  painter: Worker;
}

const frameNumber = (page: Page) =>
  page.evaluate(() => (window as unknown as { __ebSim?: SimHandle }).__ebSim?.frameNumber ?? -1);

/** What the canvas shows, once it shows the current document: the frame and its layers. */
async function shownLayers(page: Page): Promise<number> {
  return page.evaluate(async () => {
    const sim = (window as unknown as { __ebSim: SimHandle }).__ebSim;
    return (await sim.snapshot()).layers.length;
  });
}

const docLayers = (page: Page) =>
  page.evaluate(
    () =>
      (
        window as unknown as { __ebStore: { getState(): { doc: { layers: unknown[] } } } }
      ).__ebStore.getState().doc.layers.length,
  );

const restarted = (page: Page) =>
  page.getByRole('status').filter({ hasText: /started again at frame \d+/ });

for (const which of ['worker', 'painter'] as const) {
  test(`a ${which === 'worker' ? 'scene worker' : 'painter'} that is killed comes back with the edits made meanwhile`, async ({
    page,
  }) => {
    await page.evaluate((w) => {
      (window as unknown as { __ebSim: SimHandle }).__ebSim[w].terminate();
    }, which);
    const before = await docLayers(page);
    // The user goes on working while the animation is gone.
    await button(page, 'Add layer').click();
    await button(page, 'Add layer').click();
    expect(await docLayers(page)).toBe(before + 2);
    await expect(restarted(page)).toBeVisible({ timeout: 20_000 });
    const at = await frameNumber(page);
    // It plays on from there, showing the document with both new layers.
    await expect.poll(() => frameNumber(page)).toBeGreaterThan(at + 10);
    expect(await shownLayers(page)).toBe(before + 2);
    await expect
      .poll(() =>
        page.evaluate(
          () => (window as unknown as { __ebSim: SimHandle }).__ebSim.shown.currentDocument,
        ),
      )
      .toBe(true);
    // One scene canvas, painted: the new painter has its own.
    await expect(page.locator('canvas.editor-scene')).toHaveCount(1);
    // Undo still reaches the edits made while the workers were down.
    await button(page, 'Undo').click();
    await expect.poll(() => shownLayers(page)).toBe(before + 1);
  });
}

test('a scene worker that hits an error is replaced, and the work is as it was', async ({
  page,
}) => {
  const before = await docLayers(page);
  // A document the world cannot be made of reaches the worker: its compile throws.
  await page.evaluate(() => {
    const sim = (window as unknown as { __ebSim: SimHandle }).__ebSim;
    sim.worker.postMessage({ type: 'doc', doc: null, revision: 1e6, fresh: true });
  });
  await expect(restarted(page)).toBeVisible({ timeout: 20_000 });
  const at = await frameNumber(page);
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(at + 10);
  expect(await shownLayers(page)).toBe(before);
  expect(
    await page.evaluate(() => (window as unknown as { __ebSim: SimHandle }).__ebSim.restarts),
  ).toBe(1);
});
