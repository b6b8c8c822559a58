import { expect, test, type BrowserContext, type Page } from '@playwright/test';
import type { Scene } from '../src/core/index.ts';
import { autosavedRecord } from './support/autosave.ts';
import { button, docOf, drag, line, watchProblems } from './support/canvasPage.ts';

/*
 * The editor's faults (issue 26), met as a user meets them: a worker that dies or
 * fails while they work. The document lives on the main thread; what must hold is
 * that the animation comes back by itself, at the frame it was showing, with every
 * edit made meanwhile, and that the page says what happened.
 */

const problems: string[] = [];

test.beforeEach(() => {
  problems.length = 0;
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

/** The editor open in `page`, playing. */
async function openEditor(page: Page): Promise<void> {
  problems.push(...watchProblems(page));
  await page.goto('/');
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(2);
}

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
    await openEditor(page);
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
  await openEditor(page);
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

// ---- tabs and a killed tab ------------------------------------------------------------

const strokeCount = async (page: Page) =>
  (await docOf<Scene>(page)).layers.reduce((n, l) => n + l.strokes.length, 0);

/** A stroke drawn with the pointer, the i-th of a row across the canvas. */
async function drawStroke(page: Page, i: number): Promise<void> {
  await drag(page, line([120 + 90 * i, 200], [150 + 90 * i, 420], 12));
}

/** A blank scene, paused, in the Draw tool. */
async function newScene(page: Page): Promise<void> {
  await button(page, 'New').click();
  await expect.poll(() => strokeCount(page)).toBe(0);
  await button(page, 'Draw').click();
}

/** This tab's autosaved record holds the document on screen. */
async function autosaved(page: Page): Promise<void> {
  const want = JSON.stringify(await docOf<Scene>(page));
  await expect.poll(async () => (await autosavedRecord(page))?.text ?? null).toBe(want);
}

async function reloadEditor(page: Page): Promise<void> {
  await page.reload();
  await expect.poll(() => frameNumber(page)).toBeGreaterThanOrEqual(0);
  await expect(button(page, 'Add layer')).toBeVisible();
}

test("two tabs keep their own work: the issue's sequence loses nothing", async ({ context }) => {
  test.slow();
  const a = await context.newPage();
  await openEditor(a);
  await newScene(a);
  await drawStroke(a, 0);
  await drawStroke(a, 1);
  await autosaved(a);

  const b = await context.newPage();
  await openEditor(b);
  // B shows A's work, as a copy of its own, and says so.
  await expect.poll(() => strokeCount(b)).toBe(2);
  await expect(b.getByRole('status').filter({ hasText: 'open in another tab' })).toBeVisible();
  await newScene(b);
  await drawStroke(b, 0);
  await autosaved(b);

  await drawStroke(a, 2);
  await autosaved(a);
  // Neither tab was stopped from saving.
  await expect(a.getByRole('alert')).toHaveCount(0);
  await expect(b.getByRole('alert')).toHaveCount(0);

  await reloadEditor(b);
  await expect.poll(() => strokeCount(b)).toBe(1);
  await reloadEditor(a);
  await expect.poll(() => strokeCount(a)).toBe(3);

  // Recent work lists both; B's, once its tab is closed, opens in a tab of its own.
  await b.close();
  await button(a, 'Recent').click();
  const list = a.getByRole('list', { name: 'Autosaved scenes' });
  await expect(list.getByRole('listitem')).toHaveCount(2);
  await expect(list.getByRole('listitem').filter({ hasText: 'This tab' })).toContainText(
    '3 strokes',
  );
  const other = list.getByRole('listitem').filter({ hasText: '1 stroke' });
  await a.screenshot({ path: '.tmp/editor-recent-work.png' });
  const [c] = await Promise.all([
    context.waitForEvent('page'),
    other.getByRole('button', { name: 'Open in a new tab' }).click(),
  ]);
  problems.push(...watchProblems(c));
  await expect.poll(() => strokeCount(c).catch(() => -1)).toBe(1);
  await expect(c.getByRole('status').filter({ hasText: 'open in another tab' })).toHaveCount(0);
  expect(await strokeCount(a)).toBe(3);
});

/**
 * The page dies as a killed tab does: no script of it runs again (no pagehide, no
 * timer, no write it had not started), then it is gone. (CDP's Page.crash takes
 * Debian's headless Chromium down whole.)
 */
async function kill(context: BrowserContext, page: Page): Promise<void> {
  const cdp = await context.newCDPSession(page);
  await cdp.send('Emulation.setScriptExecutionDisabled', { value: true });
  await page.close({ runBeforeUnload: false });
}

/** The layer stretch in this tab's autosaved record, as IndexedDB holds it now. */
async function storedStretch(page: Page): Promise<number | null> {
  const text = (await autosavedRecord(page))?.text;
  return text ? ((JSON.parse(text) as Scene).layers[0]!.stretch ?? null) : null;
}

test('a tab killed mid-drag loses at most the last second of edits', async ({ context }) => {
  test.slow();
  const page = await context.newPage();
  await openEditor(page);
  await newScene(page);
  for (let i = 0; i < 3; i++) await drawStroke(page, i);
  // A slider drag edits the layer at every move (merged into one undo step); the page
  // dies in the middle of it, with no pagehide, so only what autosave wrote is left.
  await button(page, 'Energy brush').click();
  const slider = page.getByRole('slider', { name: 'Stretch', exact: true });
  const box = (await slider.boundingBox())!;
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 2, y);
  await page.mouse.down();
  const stretch = () =>
    page.evaluate(
      () =>
        (
          window as unknown as {
            __ebStore: { getState(): { doc: { layers: { stretch: number }[] } } };
          }
        ).__ebStore.getState().doc.layers[0]!.stretch,
    );
  const seen: { at: number; value: number }[] = [];
  const recentAt = (t: number) => seen.filter((s) => s.at >= t - 1500).map((s) => s.value);
  const steps = 60;
  for (let i = 1; i <= steps; i++) {
    // Back and forth, so the value keeps changing for the whole three seconds.
    const f = i % 20 < 10 ? (i % 20) / 10 : 2 - (i % 20) / 10;
    await page.mouse.move(box.x + 2 + (box.width - 4) * f, y);
    seen.push({ at: Date.now(), value: await stretch() });
    // Two seconds into the drag, the stored copy is no older than about a second.
    if (i === 40) expect(recentAt(Date.now())).toContain(await storedStretch(page));
    await page.waitForTimeout(50);
  }
  const killedAt = Date.now();
  expect(new Set(seen.map((s) => s.value)).size).toBeGreaterThan(5);
  await kill(context, page);
  const again = await context.newPage();
  await openEditor(again);
  await expect.poll(() => strokeCount(again)).toBe(3);
  const restored = (await docOf<Scene>(again)).layers[0]!.stretch;
  // The value the drag had at some moment of its last second and a half (the write
  // itself takes a moment).
  expect(recentAt(killedAt)).toContain(restored);
});
