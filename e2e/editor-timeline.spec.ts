import { readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { frameToX } from '../src/editor/timeline/timelineScale.ts';
import { readGif } from '../test/readGif.ts';
import {
  button,
  canvas,
  drag,
  pixelsOf,
  watchProblems,
  type Pixels,
} from './support/canvasPage.ts';

/*
 * The timeline under the canvas (issue 12, item 5), used as a person does: the
 * pointer drags the playhead along the strip and the ends of the export range, the
 * keys step through frames. What a scrub shows must be what playing showed.
 */

// Many pointer moves each: a trace's DOM snapshots of every one would slow these down.
test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(strip(page)).toBeVisible();
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

const strip = (page: Page): Locator => page.getByRole('slider', { name: 'Timeline', exact: true });
const counter = (page: Page): Locator => page.getByRole('status', { name: 'Frame counter' });

async function shownFrame(page: Page): Promise<number> {
  const text = (await counter(page).textContent()) ?? '';
  return Number(/Frame (\d+)/.exec(text)?.[1] ?? NaN);
}

/** Where frame `frame` is on the strip, in page px (the strip's own mapping). */
async function xOf(page: Page, frame: number): Promise<[number, number]> {
  const box = (await strip(page).boundingBox())!;
  const span = Number(await strip(page).getAttribute('aria-valuemax'));
  return [box.x + frameToX(frame, span, box.width), box.y + box.height / 2];
}

/** Every sample and particle of the frame the worker shows, as it reports them. */
async function frameData(page: Page): Promise<{ frame: number; data: number[] }> {
  return page.evaluate(async () => {
    type Snap = {
      frame: number;
      layers: {
        strokes: { count: number; xy: ArrayLike<number> }[];
        particles: { x: number; y: number; size: number }[];
      }[];
    };
    const sim = (window as unknown as { __ebSim: { snapshot(): Promise<Snap> } }).__ebSim;
    const f = await sim.snapshot();
    const data: number[] = [];
    for (const l of f.layers) {
      for (const s of l.strokes) data.push(s.count, ...Array.from(s.xy).slice(0, 2 * s.count));
      for (const p of l.particles) data.push(p.x, p.y, p.size);
    }
    return { frame: f.frame, data };
  });
}

function differing(a: Pixels, b: Pixels): number {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (
      a.data[i] !== b.data[i] ||
      a.data[i + 1] !== b.data[i + 1] ||
      a.data[i + 2] !== b.data[i + 2]
    )
      n++;
  }
  return n;
}

for (const [where, path] of [
  ['in the scene worker', '/'],
  ['on the main thread', '/?worker=0'],
] as const) {
  test(`frame N scrubbed to with the pointer equals frame N reached by playing, ${where}`, async ({
    page,
  }) => {
    if (path !== '/') {
      await page.goto(path);
      await expect(strip(page)).toBeVisible();
    }
    await scrubEqualsPlayed(page);
  });
}

async function scrubEqualsPlayed(page: Page): Promise<void> {
  // Play (the example plays on open) well into the animation, then pause.
  await expect.poll(() => shownFrame(page), { timeout: 20_000 }).toBeGreaterThan(150);
  await button(page, 'Pause').click();
  await expect(button(page, 'Play')).toBeVisible();
  // The counter settles on the frame the worker stopped at.
  await expect
    .poll(async () => {
      const a = await shownFrame(page);
      const snap = await frameData(page);
      return snap.frame === a ? a : -1;
    })
    .toBeGreaterThan(150);
  const played = await frameData(page);
  const n = played.frame;
  const playedPixels = await pixelsOf(canvas(page));

  // Drag along the strip as a person does: forward past N, back before it, onto N.
  await page.mouse.move(...(await xOf(page, 5)));
  await page.mouse.down();
  for (const f of [40, 120, n + 60, n + 20, 90, 30, 10]) {
    await page.mouse.move(...(await xOf(page, f)), { steps: 3 });
  }
  await expect(counter(page)).toHaveText('Frame 10');
  await page.mouse.move(...(await xOf(page, n)), { steps: 8 });
  await page.mouse.up();
  await expect(counter(page)).toHaveText(`Frame ${n}`);
  await expect(strip(page)).toHaveAttribute('aria-valuenow', String(n));
  // Scrubbing paused nothing else: still paused.
  await expect(button(page, 'Play')).toBeVisible();

  // The same positions, bit for bit, and the same picture on the canvas.
  const scrubbed = await frameData(page);
  expect(scrubbed.frame).toBe(n);
  expect(scrubbed.data).toEqual(played.data);
  await expect.poll(async () => differing(playedPixels, await pixelsOf(canvas(page)))).toBe(0);

  // Back to 0 and forward again: frame 0 is the strokes as drawn, N is N still.
  await page.mouse.click(...(await xOf(page, 0)));
  await expect(counter(page)).toHaveText('Frame 0');
  await page.mouse.click(...(await xOf(page, n)));
  await expect(counter(page)).toHaveText(`Frame ${n}`);
  expect((await frameData(page)).data).toEqual(played.data);
}

test('a press on the strip while playing pauses there; Play goes on from that frame', async ({
  page,
}) => {
  await expect(button(page, 'Pause')).toBeVisible();
  await page.mouse.click(...(await xOf(page, 200)));
  await expect(button(page, 'Play')).toBeVisible();
  await expect(counter(page)).toHaveText('Frame 200');
  await button(page, 'Play').click();
  await expect.poll(() => shownFrame(page)).toBeGreaterThan(210);
  // Home while playing: back to frame 0, playing on, the playhead with it.
  await page.keyboard.press('Home');
  await expect.poll(() => shownFrame(page)).toBeLessThan(100);
  await expect(button(page, 'Pause')).toBeVisible();
  await expect
    .poll(async () => Number(await strip(page).getAttribute('aria-valuenow')))
    .toBeGreaterThan(120);
});

test('Home, ← and → step through frames while paused; the shortcuts list says so', async ({
  page,
}) => {
  await button(page, 'Pause').click();
  await page.keyboard.press('Home');
  await expect(counter(page)).toHaveText('Frame 0');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(counter(page)).toHaveText('Frame 2');
  await page.keyboard.press('Shift+ArrowRight');
  await expect(counter(page)).toHaveText('Frame 12');
  await page.keyboard.press('ArrowLeft');
  await expect(counter(page)).toHaveText('Frame 11');
  await page.keyboard.press('Shift+ArrowLeft');
  await expect(counter(page)).toHaveText('Frame 1');
  // End: the export range's last frame (2 s at 60 fps by default: frame 119).
  await page.keyboard.press('End');
  await expect(counter(page)).toHaveText('Frame 119');

  await button(page, 'Keyboard shortcuts').click();
  const list = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  const timeline = list.getByRole('region', { name: 'Timeline' });
  for (const keys of ['Home', 'End', '←  /  →', 'I  /  O']) {
    await expect(timeline.getByText(keys, { exact: true })).toBeVisible();
  }
});

test('keys pressed faster than frames are reported still count from each other: Home → → ← is frame 1', async ({
  page,
}) => {
  await button(page, 'Pause').click();
  await page.keyboard.press('End');
  await expect(counter(page)).toHaveText('Frame 119');
  // No waiting between the keys: the worker may report the seek and the steps as one
  // frame, or not yet at all, when the next key comes.
  await page.keyboard.press('Home');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await expect(counter(page)).toHaveText('Frame 1');
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Period');
  await page.keyboard.press('ArrowLeft');
  await expect(counter(page)).toHaveText('Frame 11');
  await expect.poll(async () => Number(await strip(page).getAttribute('aria-valuenow'))).toBe(11);
});

test('an edit at a scrubbed frame applies there, as when paused at it', async ({ page }) => {
  await page.mouse.click(...(await xOf(page, 150)));
  await expect(counter(page)).toHaveText('Frame 150');
  const strokes = async () =>
    page.evaluate(
      () =>
        (
          window as unknown as {
            __ebStore: { getState(): { doc: { layers: { strokes: unknown[] }[] } } };
          }
        ).__ebStore.getState().doc.layers[0].strokes.length,
    );
  const before = await strokes();
  await drag(page, [
    [100, 100],
    [160, 120],
    [220, 100],
  ]);
  await expect.poll(strokes).toBe(before + 1);
  // Still at frame 150, paused: the new stroke joined the animation where it stood.
  await expect(counter(page)).toHaveText('Frame 150');
  await expect(button(page, 'Play')).toBeVisible();
});

test('the export range set on the timeline is the one the export dialog shows and uses', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await button(page, 'Pause').click();
  const start = page.getByRole('slider', { name: 'Export start' });
  const end = page.getByRole('slider', { name: 'Export end' });
  await expect(start).toHaveAttribute('aria-valuenow', '0');
  await expect(end).toHaveAttribute('aria-valuenow', '119');

  // Drag the ends: frames 60 … 179.
  const dragHandle = async (handle: Locator, frame: number) => {
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(...(await xOf(page, frame)), { steps: 6 });
    await page.mouse.up();
  };
  await dragHandle(end, 179);
  await expect(end).toHaveAttribute('aria-valuenow', '179');
  await dragHandle(start, 60);
  await expect(start).toHaveAttribute('aria-valuenow', '60');
  await expect(end).toHaveAttribute('aria-valuenow', '179');
  // The playhead stayed where it was: the range is not the playhead.
  await expect(counter(page)).not.toHaveText('Frame 60');

  await page.getByRole('button', { name: 'Export', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Export' });
  await expect(dialog.getByRole('spinbutton', { name: 'Start' })).toHaveValue('1');
  await expect(dialog.getByRole('spinbutton', { name: 'Duration' })).toHaveValue('2');
  await dialog.getByRole('checkbox', { name: 'Seamless loop' }).setChecked(false);
  await expect(dialog.getByText('Frames 60–179')).toBeVisible();

  // The dialog sets it too: 1 s from 1 s is frames 60 … 119 on the timeline.
  const duration = dialog.getByRole('spinbutton', { name: 'Duration' });
  await duration.fill('1');
  await duration.press('Enter');
  await expect(dialog.getByText('Frames 60–119')).toBeVisible();
  await dialog.getByLabel('Scale').selectOption({ label: '25%' });
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export GIF' }).click();
  const file = await download;
  const gif = readGif(new Uint8Array(readFileSync(await file.path())));
  // 60 scene frames at the GIF's 30 fps: 30 frames.
  expect(gif.frames).toBe(30);
  await expect(end).toHaveAttribute('aria-valuenow', '119');
  await expect(start).toHaveAttribute('aria-valuenow', '60');

  // I and O at the playhead set the ends from the keyboard.
  await page.mouse.click(...(await xOf(page, 300)));
  await expect(counter(page)).toHaveText('Frame 300');
  await page.keyboard.press('o');
  await expect(end).toHaveAttribute('aria-valuenow', '300');
  await page.mouse.click(...(await xOf(page, 250)));
  await expect(counter(page)).toHaveText('Frame 250');
  await page.keyboard.press('i');
  await expect(start).toHaveAttribute('aria-valuenow', '250');
  await expect(end).toHaveAttribute('aria-valuenow', '300');
});
