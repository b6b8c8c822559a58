import { expect, test, type Page } from '@playwright/test';
import type { Scene } from '../src/core/index.ts';
import {
  button,
  canvas,
  countNear,
  dab,
  docOf,
  drag,
  line,
  pixelsOf,
  toPage,
  watchProblems,
  type Pixels,
  type XY,
} from './support/canvasPage.ts';

/*
 * What a newcomer tripped on in the editor's first hour (issue 12), done as they do
 * it, with the mouse and the keyboard: two brushes from one point, constraints seen
 * outside the Draw tool, a new blank scene, and the note that says work was restored.
 */

// Many pointer moves each: a trace's DOM snapshots of every one would slow these down.
test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(button(page, 'Add layer')).toBeVisible();
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

/** The example's strokes gone: one layer, nothing in it. */
async function startEmpty(page: Page): Promise<void> {
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(0);
}

/** The square of half-side r page px round a scene point, in canvas-relative page px. */
async function boxAround(page: Page, p: XY, r: number): Promise<[number, number, number, number]> {
  const [px, py] = await toPage(page, p);
  const box = (await canvas(page).boundingBox())!;
  return [px - box.x - r, py - box.y - r, px - box.x + r, py - box.y + r];
}

const cursorOf = (page: Page) => canvas(page).evaluate((el) => el.style.cursor);

test('a second brush starts where the first does with Alt; a hovered handle shows it moves', async ({
  page,
}) => {
  await startEmpty(page);
  await button(page, 'Energy brush').click();
  await button(page, 'Smoke').click();
  const start: XY = [300, 520];
  await drag(page, line(start, [300, 200], 20));
  const [first] = (await docOf<Scene>(page)).layers[0].brushes;
  expect(first.path[0][0]).toBeCloseTo(300, 0);

  // Hovering the handle: the move cursor and a ring round it; off it, the crosshair.
  const [hx, hy] = await toPage(page, start);
  const ring = await boxAround(page, start, 16);
  const HOVER_RING: [number, number, number] = [0x11, 0x18, 0x27];
  const ringPixels = async () => countNear(await pixelsOf(canvas(page)), HOVER_RING, ring, 20);
  expect(await ringPixels()).toBe(0);
  // The handle is found in the live frame, which follows the edit a moment later.
  let wiggle = 0;
  await expect
    .poll(async () => {
      await page.mouse.move(hx + (wiggle++ % 2), hy);
      return cursorOf(page);
    })
    .toBe('move');
  await expect.poll(ringPixels).toBeGreaterThan(20);
  await canvas(page).screenshot({ path: '.tmp/first-hour/handle-hover.png' });
  await page.mouse.move(hx + 80, hy - 80);
  await expect.poll(() => cursorOf(page)).toBe('crosshair');
  await expect.poll(ringPixels).toBe(0);

  // Alt held over the handle: no ring, the crosshair; Alt+drag sketches a second brush.
  await page.mouse.move(hx, hy);
  await expect.poll(() => cursorOf(page)).toBe('move');
  await page.keyboard.down('Alt');
  await expect.poll(() => cursorOf(page)).toBe('crosshair');
  await drag(page, line(start, [480, 320], 20));
  await page.keyboard.up('Alt');

  const brushes = (await docOf<Scene>(page)).layers[0].brushes;
  expect(brushes).toHaveLength(2);
  expect(brushes[0].path).toEqual(first.path);
  expect(brushes[1].path[0][0]).toBeCloseTo(300, 0);
  expect(brushes[1].path[0][1]).toBeCloseTo(520, 0);
  expect(brushes[1].path.at(-1)![0]).toBeCloseTo(480, 0);
  await expect(page.getByRole('complementary', { name: 'Layers' })).toContainText('2 brushes');

  // Without Alt the handle still moves the brush it belongs to (the later one, on top).
  await drag(page, line(start, [340, 520], 10));
  const moved = (await docOf<Scene>(page)).layers[0].brushes;
  expect(moved).toHaveLength(2);
  expect(moved[1].path[0][0]).toBeCloseTo(340, 0);
  expect(moved[0].path).toEqual(first.path);

  // The shortcuts dialog tells of it.
  await page.getByRole('button', { name: 'Keyboard shortcuts' }).click();
  const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(dialog.getByRole('region', { name: 'Energy brush' })).toContainText(
    'Alt+drag on a handle',
  );
  await page.screenshot({ path: '.tmp/first-hour/shortcuts.png' });
  await dialog.getByRole('button', { name: 'Close' }).click();
});

type Box = [number, number, number, number];

/** `measure` of each pixel of the box; by default how far red leads green and blue. */
function pixelMap(
  p: Pixels,
  [x0, y0, x1, y1]: Box,
  measure: (r: number, g: number, b: number) => number = (r, g, b) => r - Math.max(g, b),
): number[] {
  const out: number[] = [];
  for (let y = Math.max(0, Math.floor(y0)); y < Math.min(p.height, y1); y++) {
    for (let x = Math.max(0, Math.floor(x0)); x < Math.min(p.width, x1); x++) {
      const i = 4 * (y * p.width + x);
      out.push(measure(p.data[i], p.data[i + 1], p.data[i + 2]));
    }
  }
  return out;
}

/** Pixels of the box that are clearly red. */
const countReddish = (p: Pixels, box: Box) => pixelMap(p, box).filter((r) => r > 50).length;
/** The reddest pixel of the box (the anchor colour #dc2626 on white leads by 182). */
const reddest = (p: Pixels, box: Box) => Math.max(...pixelMap(p, box));

test('anchors show, faintly, in the Energy brush and Motion tools; undoing one there takes it away', async ({
  page,
}) => {
  await startEmpty(page);
  await button(page, 'Draw').click();
  await page.getByLabel('Colour', { exact: true }).fill('#111111');
  await drag(page, line([200, 320], [600, 320], 40));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  await button(page, 'Anchor').click();
  await drag(page, dab([600, 320]));
  await expect
    .poll(async () => (await docOf<Scene>(page)).layers[0].strokes[0].anchors.length)
    .toBe(1);

  const end = await boxAround(page, [600, 320], 24);
  const red = async () => countReddish(await pixelsOf(canvas(page)), end);
  await expect.poll(red).toBeGreaterThan(30);
  expect(reddest(await pixelsOf(canvas(page)), end)).toBeGreaterThan(150);

  await button(page, 'Energy brush').click();
  await expect.poll(red).toBeGreaterThan(10);
  await canvas(page).screenshot({ path: '.tmp/first-hour/anchor-in-energy.png' });
  // Faint: the same mark, paler than in Draw.
  expect(reddest(await pixelsOf(canvas(page)), end)).toBeLessThan(130);
  await button(page, 'Motion').click();
  await expect.poll(red).toBeGreaterThan(10);

  // Undo, from the Energy brush tool: the mark goes.
  await button(page, 'Energy brush').click();
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Anchor');
  await button(page, 'Undo').click();
  await expect
    .poll(async () => (await docOf<Scene>(page)).layers[0].strokes[0].anchors)
    .toEqual([]);
  await expect.poll(red).toBe(0);
});

/** Pixels inside the scene (a margin in from its edges) that are not its white background. */
async function inkInScene(page: Page): Promise<number> {
  const { width, height } = await docOf<Scene>(page);
  const box = (await canvas(page).boundingBox())!;
  const [ax, ay] = await toPage(page, [0, 0]);
  const [bx, by] = await toPage(page, [width, height]);
  const rect: Box = [ax - box.x + 4, ay - box.y + 4, bx - box.x - 4, by - box.y - 4];
  const ink = pixelMap(await pixelsOf(canvas(page)), rect, (r, g, b) =>
    Math.min(r, g, b) < 247 ? 1 : 0,
  );
  return ink.filter((v) => v === 1).length;
}

const frameCounter = (page: Page) => page.getByRole('status', { name: 'Frame counter' });

test('New gives a blank scene of one empty layer from frame 0; Undo brings the example back', async ({
  page,
}) => {
  const example = await docOf<Scene>(page);
  await expect.poll(() => inkInScene(page)).toBeGreaterThan(200);
  await expect(frameCounter(page)).not.toHaveText('Frame 0');
  await button(page, 'Pause').click();

  await button(page, 'New').click();
  const layers = page.getByRole('complementary', { name: 'Layers' }).getByRole('listitem');
  await expect(layers).toHaveCount(1);
  await expect(layers).toContainText('Layer 1');
  await expect(layers).toContainText('0 strokes · 0 brushes');
  const blank = await docOf<Scene>(page);
  expect(blank.layers).toMatchObject([{ name: 'Layer 1', strokes: [], brushes: [], forces: [] }]);
  expect(blank.particles).toEqual([]);
  expect([blank.width, blank.height]).toEqual([1280, 720]);
  expect(blank.seed).not.toBe(example.seed);
  expect(JSON.stringify(blank)).not.toContain('Figure');
  // A new animation: frame 0, and nothing on the canvas.
  await expect(frameCounter(page)).toHaveText('Frame 0');
  await expect.poll(() => inkInScene(page)).toBe(0);
  await page.screenshot({ path: '.tmp/first-hour/new-scene.png' });

  // One undo step brings the example back whole.
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo New scene');
  await button(page, 'Undo').click();
  expect(await docOf<Scene>(page)).toEqual(example);
  await expect(layers).toHaveCount(example.layers.length);
  await expect.poll(() => inkInScene(page)).toBeGreaterThan(200);

  // The shortcut does the same.
  await page.keyboard.press('Control+Alt+KeyN');
  await expect(layers).toHaveCount(1);
  await expect(layers).toContainText('Layer 1');
  await expect.poll(() => inkInScene(page)).toBe(0);
  await page.keyboard.press('Control+KeyZ');
  await expect.poll(async () => (await docOf<Scene>(page)).layers).toEqual(example.layers);
});

/** The autosaved record's scene and play state, read from IndexedDB (null while there is none). */
async function autosaved(page: Page): Promise<{ scene: Scene; playing?: boolean } | null> {
  return page.evaluate(
    () =>
      new Promise<{ scene: Scene; playing?: boolean } | null>((resolve) => {
        const open = indexedDB.open('energy-brushes-autosave');
        // Not created here: a database without the editor's store would break its autosave.
        open.onupgradeneeded = () => open.transaction?.abort();
        open.onerror = () => resolve(null);
        open.onsuccess = () => {
          const conn = open.result;
          if (!conn.objectStoreNames.contains('autosave')) {
            conn.close();
            resolve(null);
            return;
          }
          const get = conn.transaction('autosave').objectStore('autosave').get('document');
          get.onsuccess = () => {
            conn.close();
            const r = get.result as { text: string; playing?: boolean } | undefined;
            resolve(r ? { scene: JSON.parse(r.text) as Scene, playing: r.playing } : null);
          };
          get.onerror = () => resolve(null);
        };
      }),
  );
}

test('after a reload the work comes back paused, with a note that offers a new scene', async ({
  page,
}) => {
  await startEmpty(page);
  await button(page, 'Draw').click();
  await page.getByLabel('Colour', { exact: true }).fill('#111111');
  await drag(page, line([200, 300], [600, 300], 30));
  await button(page, 'Pause').click();
  const drawn = await docOf<Scene>(page);
  expect(drawn.layers[0].strokes).toHaveLength(1);
  // The autosave has the stroke and the pause (what the reload will read).
  await expect
    .poll(async () => {
      const r = await autosaved(page);
      return r && { strokes: r.scene.layers[0].strokes.length, playing: r.playing };
    })
    .toEqual({ strokes: 1, playing: false });

  await page.reload();
  const note = page.getByRole('status').filter({ hasText: 'Restored your last session' });
  await expect(note).toBeVisible();
  expect(await docOf<Scene>(page)).toEqual(drawn);
  await expect(button(page, 'Play')).toBeVisible();
  await expect(frameCounter(page)).toHaveText('Frame 0');
  await expect.poll(() => inkInScene(page)).toBeGreaterThan(100);
  await page.screenshot({ path: '.tmp/first-hour/restored-note.png' });

  // Its action does what New does, and the note goes.
  await note.getByRole('button', { name: 'Start a new scene' }).click();
  await expect(note).toBeHidden();
  const layers = page.getByRole('complementary', { name: 'Layers' }).getByRole('listitem');
  await expect(layers).toHaveCount(1);
  await expect(layers).toContainText('Layer 1');
  await expect.poll(() => inkInScene(page)).toBe(0);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo New scene');

  // Dismissed instead, the note goes and the work stays.
  await button(page, 'Undo').click();
  await expect.poll(async () => (await autosaved(page))?.scene.layers[0].strokes.length).toBe(1);
  await page.reload();
  await expect(note).toBeVisible();
  await note.getByRole('button', { name: 'Dismiss' }).click();
  await expect(note).toBeHidden();
  expect(await docOf<Scene>(page)).toEqual(drawn);
});
