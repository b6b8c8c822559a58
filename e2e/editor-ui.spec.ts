import { mkdirSync, readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import {
  SCENE_ONLY,
  button,
  decode,
  sceneShows,
  type Pixels,
  type RGB,
} from './support/canvasPage.ts';

/*
 * The editor's shell as a person uses it: the layout of Figure 9, the tools and
 * their contextual toolbars, playback, the layer panel and undo. Controls are found
 * by their accessible names (DESIGN §5); effects are checked on the canvas's pixels
 * or on the controls' state, never only that a click did not throw.
 */

/** Screenshots of each tool go here for a person to look at (git-ignored). */
const SHOTS = '.tmp';

/** The default example's stroke colour (examples/smoke.json, "filament"). */
const FILAMENT: RGB = [0x33, 0x41, 0x55];

/** The main canvas area as it looks now (whatever canvases the canvas component uses). */
async function stagePixels(page: Page): Promise<Pixels> {
  return decode(
    await stage(page).screenshot({ animations: 'allow', caret: 'initial', style: SCENE_ONLY }),
  );
}

function stage(page: Page): Locator {
  return page.getByRole('main', { name: 'Canvas' });
}

/** Pixels within `tolerance` of colour `c` in every channel. */
function countNear(p: Pixels, c: RGB, tolerance = 40): number {
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4) {
    const d = Math.max(
      Math.abs(p.data[i] - c[0]),
      Math.abs(p.data[i + 1] - c[1]),
      Math.abs(p.data[i + 2] - c[2]),
    );
    if (d <= tolerance) n++;
  }
  return n;
}

/** How many pixels differ between two pictures of the same size. */
function countChanged(a: Pixels, b: Pixels, tolerance = 8): number {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i] - b.data[i]),
      Math.abs(a.data[i + 1] - b.data[i + 1]),
      Math.abs(a.data[i + 2] - b.data[i + 2]),
    );
    if (d > tolerance) n++;
  }
  return n;
}

async function frameNumber(page: Page): Promise<number> {
  const text = (await page.getByLabel('Frame counter').textContent()) ?? '';
  const m = /Frame (\d+)/.exec(text);
  if (!m) throw new Error(`The frame counter reads “${text}”.`);
  return Number(m[1]);
}

/**
 * The frame the counter settles on after a pause: read until two readings a quarter
 * second apart agree (the worker's last frame report may land late on a busy machine).
 */
async function settledFrame(page: Page): Promise<number> {
  let last = -1;
  await expect
    .poll(
      async () => {
        const now = await frameNumber(page);
        const same = now === last;
        last = now;
        return same;
      },
      { intervals: [250] },
    )
    .toBe(true);
  return last;
}

async function pause(page: Page): Promise<void> {
  await button(page, 'Pause').click();
  await expect(button(page, 'Play')).toBeVisible();
}

function layerRows(page: Page): Locator {
  return page.getByRole('complementary', { name: 'Layers' }).getByRole('listitem');
}

function layerRow(page: Page, name: string): Locator {
  return page.getByRole('listitem', { name, exact: true });
}

/** Turns a view option of the Energy brush context on or off, then goes back to Draw. */
async function setView(page: Page, name: string, on: boolean): Promise<void> {
  await button(page, 'Energy brush').click();
  await page.getByRole('checkbox', { name, exact: true }).setChecked(on);
  await button(page, 'Draw').click();
}

/** Drags a range input's thumb from its left end to `fraction` of its width, in steps. */
async function dragSlider(page: Page, slider: Locator, fraction: number): Promise<void> {
  const box = await slider.boundingBox();
  if (!box) throw new Error('The slider is not on screen.');
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + 4, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(box.x + 4 + ((box.width - 8) * fraction * i) / 10, y);
  }
  await page.mouse.up();
}

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(m.text());
  });
  await page.goto('/');
  await expect(stage(page).locator('canvas').first()).toBeVisible();
});

test.afterEach(() => {
  // Whatever a test did, the page raised no errors.
  expect(problems).toEqual([]);
});

test('opens with the default example playing: the counter runs and the canvas moves', async ({
  page,
}) => {
  await expect(page).toHaveTitle('Energy Brushes');
  await expect(button(page, 'Pause')).toBeVisible();
  const first = await frameNumber(page);
  const before = await stagePixels(page);
  // The smoke example's stroke is on the canvas.
  expect(countNear(before, FILAMENT)).toBeGreaterThan(200);
  await expect.poll(() => frameNumber(page), { timeout: 10_000 }).toBeGreaterThan(first + 20);
  const after = await stagePixels(page);
  expect(countChanged(before, after)).toBeGreaterThan(100);
});

test('the animation runs in the scene worker, and on the main thread with ?worker=0', async ({
  page,
}) => {
  for (const [path, worker] of [
    ['/', true],
    ['/?worker=0', false],
  ] as const) {
    await page.goto(path);
    await expect(stage(page).locator('canvas').first()).toBeVisible();
    // The main-thread simulation is the one with an `advance` for the canvas to call.
    const inWorker = await page.evaluate(
      () => typeof (window as unknown as { __ebSim: { advance?: unknown } }).__ebSim.advance,
    );
    expect(inWorker === 'undefined').toBe(worker);
    // The workers paint once they have started: wait for the first picture, not for time.
    await sceneShows(page);
    const first = await frameNumber(page);
    const before = await stagePixels(page);
    expect(countNear(before, FILAMENT)).toBeGreaterThan(200);
    await expect.poll(() => frameNumber(page), { timeout: 10_000 }).toBeGreaterThan(first + 20);
    expect(countChanged(before, await stagePixels(page))).toBeGreaterThan(100);
  }
});

test('the always-there controls of DESIGN §5 are present', async ({ page }) => {
  for (const name of ['Pause', 'Undo', 'Redo', 'Open', 'Save', 'Export']) {
    await expect(button(page, name)).toBeVisible();
  }
  for (const name of ['Draw', 'Energy brush', 'Motion', 'Flow particle design']) {
    await expect(button(page, name)).toBeVisible();
  }
  // A fresh document has nothing to undo or redo.
  await expect(button(page, 'Undo')).toBeDisabled();
  await expect(button(page, 'Redo')).toBeDisabled();
});

test('the global tools switch the contextual toolbar', async ({ page }) => {
  // Switching tools must not move the artwork: the canvas keeps its box (and so its view).
  const canvasBox = () => page.getByRole('application', { name: 'Drawing canvas' }).boundingBox();
  const drawBox = await canvasBox();
  expect(drawBox?.height).toBeGreaterThan(300);
  const thickness = page.getByRole('slider', { name: 'Thickness', exact: true });
  const interval = page.getByRole('slider', { name: 'Interval', exact: true });

  await expect(button(page, 'Draw')).toHaveAttribute('aria-pressed', 'true');
  await expect(thickness).toBeVisible();
  for (const name of ['Brush', 'Static', 'Dynamic', 'Fill', 'Load texture', 'Anchor']) {
    await expect(button(page, name)).toBeVisible();
  }
  for (const name of ['Rigidity', 'Erase constraint'])
    await expect(button(page, name)).toBeVisible();
  await expect(page.getByLabel('Colour', { exact: true })).toBeVisible();
  await expect(page.getByRole('slider', { name: 'Opacity', exact: true })).toBeVisible();
  await expect(interval).toHaveCount(0);
  // A line of help says what a drag does in the mode chosen.
  const drawBar = page.getByRole('toolbar', { name: 'Draw options' });
  await expect(drawBar).toContainText('Drag on the canvas to draw a stroke');
  await button(page, 'Anchor').click();
  await expect(drawBar).toContainText('pin the part you cover (red)');
  expect(await canvasBox()).toEqual(drawBox);
  await button(page, 'Select').click();
  await expect(drawBar).toContainText('Click a stroke to select it');
  expect(await canvasBox()).toEqual(drawBox);
  await button(page, 'Brush').click();

  await button(page, 'Energy brush').click();
  await expect(button(page, 'Energy brush')).toHaveAttribute('aria-pressed', 'true');
  await expect(button(page, 'Draw')).toHaveAttribute('aria-pressed', 'false');
  await expect(interval).toBeVisible();
  await expect(thickness).toHaveCount(0);
  for (const name of ['Wind', 'Swirl', 'Smoke', 'Reset'])
    await expect(button(page, name)).toBeVisible();
  for (const p of ['Interval', 'Speed', 'Size', 'Strength']) {
    await expect(page.getByRole('slider', { name: `${p} randomness`, exact: true })).toBeVisible();
  }
  for (const p of ['Speed', 'Size', 'Strength']) {
    await expect(page.getByRole('slider', { name: `${p} fade in`, exact: true })).toBeVisible();
    await expect(page.getByRole('slider', { name: `${p} fade out`, exact: true })).toBeVisible();
  }
  // Interval is when particles are emitted: no per-particle fade.
  await expect(page.getByRole('slider', { name: 'Interval fade in', exact: true })).toHaveCount(0);
  for (const name of ['Stretch', 'Rigidity strength', 'Elasticity', 'Flutter']) {
    await expect(page.getByRole('slider', { name, exact: true })).toBeVisible();
  }
  await expect(page.getByRole('combobox', { name: 'Material' })).toBeVisible();
  for (const name of ['Show flow particles', 'Show velocity field', 'Show fill']) {
    await expect(page.getByRole('checkbox', { name, exact: true })).toBeVisible();
  }
  // The swirl direction is offered for swirl brushes only.
  await expect(page.getByRole('checkbox', { name: 'Clockwise' })).toHaveCount(0);
  await button(page, 'Swirl').click();
  await expect(button(page, 'Swirl')).toHaveAttribute('aria-pressed', 'true');
  await expect(button(page, 'Smoke')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByRole('checkbox', { name: 'Clockwise' })).toBeVisible();
  expect(await canvasBox()).toEqual(drawBox);

  // Motion: the layer's recorded path, its speed and Clear motion (nothing recorded yet).
  await button(page, 'Motion').click();
  const motion = page.getByRole('toolbar', { name: 'Motion options' });
  await expect(motion).toContainText('Drag on the canvas to record');
  await expect(motion.getByRole('slider', { name: 'Speed' })).toBeDisabled();
  await expect(motion.getByRole('button', { name: 'Clear motion' })).toBeDisabled();
  await expect(interval).toHaveCount(0);
  expect(await canvasBox()).toEqual(drawBox);
  // Flow particle design opens its workspace: the velocity-field canvas and its tools.
  await button(page, 'Flow particle design').click();
  const design = page.getByRole('region', { name: 'Flow particle design' });
  await expect(design.getByRole('application', { name: 'Velocity field canvas' })).toBeVisible();
  await expect(design.getByRole('button', { name: 'Save particle' })).toBeVisible();
});

test('Material sets the layer’s stretch, rigidity, elasticity, flutter, swing and fold in one undoable edit', async ({
  page,
}) => {
  await button(page, 'Energy brush').click();
  const material = page.getByRole('combobox', { name: 'Material' });
  const value = (name: string) =>
    page.getByRole('slider', { name, exact: true }).evaluate((e) => (e as HTMLInputElement).value);
  const SLIDERS = ['Stretch', 'Rigidity strength', 'Elasticity', 'Flutter', 'Swing', 'Fold'];
  const values = async () => Promise.all(SLIDERS.map(value));
  // The smoke example's layer names its material, with values of its own.
  await expect(material).toHaveValue('smoke');
  const before = await values();
  await material.selectOption({ label: 'Cloth' });
  await expect(material).toHaveValue('cloth');
  await expect.poll(() => value('Stretch')).toBe('12');
  expect(await values()).toEqual(['12', '0', '0.005', '0.7', '0.8', '0.9']);
  // The values stay editable; the material stays chosen.
  const stretch = page.getByRole('slider', { name: 'Stretch', exact: true });
  await stretch.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => value('Stretch')).toBe('13');
  await expect(material).toHaveValue('cloth');
  // Two undos: the stretch step, then the whole material change.
  await button(page, 'Undo').click();
  await expect.poll(() => value('Stretch')).toBe('12');
  await button(page, 'Undo').click();
  await expect(material).toHaveValue('smoke');
  expect(await values()).toEqual(before);
});

test('Pause stops the frame counter and Play starts it again', async ({ page }) => {
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(5);
  await pause(page);
  const stopped = await settledFrame(page);
  const still = await stagePixels(page);
  await page.waitForTimeout(700);
  expect(await frameNumber(page)).toBe(stopped);
  expect(countChanged(still, await stagePixels(page))).toBe(0);

  await button(page, 'Play').click();
  await expect(button(page, 'Pause')).toBeVisible();
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(stopped + 5);
});

test('Next frame and the . key step one frame while paused; the picture moves', async ({
  page,
}) => {
  const next = page.getByRole('button', { name: 'Next frame' });
  await expect(next).toBeDisabled();
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(5);
  await pause(page);
  const at = await settledFrame(page);
  const before = await stagePixels(page);
  await next.click();
  await expect.poll(() => frameNumber(page)).toBe(at + 1);
  await page.keyboard.press('.');
  await page.keyboard.press('.');
  await expect.poll(() => frameNumber(page)).toBe(at + 3);
  expect(countChanged(before, await stagePixels(page))).toBeGreaterThan(20);
  // Still paused: no frames but the stepped ones.
  await page.waitForTimeout(500);
  expect(await frameNumber(page)).toBe(at + 3);
});

test('layers: add, rename, hide, remove', async ({ page }) => {
  await pause(page);
  // Particle icons would drift over the canvas; only the strokes are compared.
  await setView(page, 'Show flow particles', false);
  await expect(layerRows(page)).toHaveCount(1);
  await expect(layerRow(page, 'Smoke')).toHaveAttribute('aria-current', 'true');

  // Add layer: a new row, made the active layer, in front (on top of the list).
  await button(page, 'Add layer').click();
  await expect(layerRows(page)).toHaveCount(2);
  await expect(layerRows(page).first()).toHaveAccessibleName('Layer 2');
  await expect(layerRow(page, 'Layer 2')).toHaveAttribute('aria-current', 'true');
  await expect(layerRow(page, 'Smoke')).not.toHaveAttribute('aria-current', 'true');

  // Rename by double-click; Esc cancels, Enter commits.
  await layerRow(page, 'Layer 2').getByText('Layer 2').dblclick();
  const field = page.getByRole('textbox', { name: 'Layer name' });
  await field.fill('Nothing');
  await field.press('Escape');
  await expect(layerRow(page, 'Layer 2')).toBeVisible();
  await layerRow(page, 'Layer 2').getByText('Layer 2').dblclick();
  await field.fill('Water');
  await field.press('Enter');
  await expect(layerRow(page, 'Water')).toBeVisible();
  await expect(layerRow(page, 'Layer 2')).toHaveCount(0);

  // Visible unchecked hides the layer's pixels.
  const smoke = layerRow(page, 'Smoke');
  const shown = await stagePixels(page);
  expect(countNear(shown, FILAMENT)).toBeGreaterThan(200);
  await smoke.getByRole('checkbox', { name: 'Visible' }).uncheck();
  await expect(smoke.getByRole('checkbox', { name: 'Visible' })).not.toBeChecked();
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeLessThan(20);
  await smoke.getByRole('checkbox', { name: 'Visible' }).check();
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeGreaterThan(200);

  // Running is a layer setting of its own.
  await smoke.getByRole('checkbox', { name: 'Running' }).uncheck();
  await expect(smoke.getByRole('checkbox', { name: 'Running' })).not.toBeChecked();
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Stop layer Smoke');

  // Clicking a row makes it the active layer; Remove layer removes the active one.
  await layerRow(page, 'Water').click();
  await expect(layerRow(page, 'Water')).toHaveAttribute('aria-current', 'true');
  await button(page, 'Remove layer').click();
  await expect(layerRow(page, 'Water')).toHaveCount(0);
  await expect(layerRows(page)).toHaveCount(1);
  await expect(layerRow(page, 'Smoke')).toHaveAttribute('aria-current', 'true');
  // There is always a layer to draw on.
  await expect(button(page, 'Remove layer')).toBeDisabled();
});

test('Clear layer empties the active layer, and Undo brings it back', async ({ page }) => {
  await pause(page);
  await setView(page, 'Show flow particles', false);
  await button(page, 'Clear layer').click();
  await expect(layerRow(page, 'Smoke')).toContainText('0 strokes');
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeLessThan(20);
  await button(page, 'Undo').click();
  await expect(layerRow(page, 'Smoke')).toContainText('1 stroke');
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeGreaterThan(200);
});

test('Undo reverts Add layer and Redo applies it again', async ({ page }) => {
  await button(page, 'Add layer').click();
  await expect(layerRows(page)).toHaveCount(2);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Add layer');
  await button(page, 'Undo').click();
  await expect(layerRows(page)).toHaveCount(1);
  await expect(button(page, 'Undo')).toBeDisabled();
  await expect(button(page, 'Redo')).toHaveAttribute('title', 'Redo Add layer');
  await button(page, 'Redo').click();
  await expect(layerRows(page)).toHaveCount(2);
  await expect(layerRow(page, 'Layer 2')).toBeVisible();
  await expect(button(page, 'Redo')).toBeDisabled();
});

test('a drag of the Stretch slider is one undo step', async ({ page }) => {
  await button(page, 'Energy brush').click();
  const stretch = page.getByRole('slider', { name: 'Stretch', exact: true });
  // The default example's layer stretches once per step.
  await expect(stretch).toHaveValue('1');
  await dragSlider(page, stretch, 0.9);
  const dragged = Number(await stretch.inputValue());
  expect(dragged).toBeGreaterThan(40);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Change stretch');
  await button(page, 'Undo').click();
  await expect(stretch).toHaveValue('1');
  // Nothing else to undo: the whole drag was one step.
  await expect(button(page, 'Undo')).toBeDisabled();
  await button(page, 'Redo').click();
  await expect(stretch).toHaveValue(String(dragged));

  // A second drag is a step of its own.
  await dragSlider(page, stretch, 0.3);
  await button(page, 'Undo').click();
  await expect(stretch).toHaveValue(String(dragged));
});

test('settings for new brushes change without touching the document', async ({ page }) => {
  await button(page, 'Energy brush').click();
  const size = page.getByRole('slider', { name: 'Size', exact: true });
  await expect(size).toHaveValue('80');
  await size.fill('120');
  await expect(size).toHaveValue('120');
  // No brush was selected: the next brush's settings are not an edit of the document.
  await expect(button(page, 'Undo')).toBeDisabled();
});

test('Export → PNG of this frame downloads the frame at scene size', async ({ page }) => {
  await pause(page);
  await button(page, 'Export').click();
  const dialog = page.getByRole('dialog', { name: 'Export' });
  await dialog.getByRole('radio', { name: 'PNG of this frame', exact: true }).check();
  await dialog.getByLabel('Scale').selectOption({ label: '100%' });
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: /^Export / }).click();
  const file = await (await download).path();
  const png = await decode(readFileSync(file));
  // examples/smoke.json is 800 × 600.
  expect([png.width, png.height]).toEqual([800, 600]);
  expect(countNear(png, FILAMENT)).toBeGreaterThan(200);
  await expect(dialog).toHaveCount(0);
});

test('screenshots of each tool, for a person to look at', async ({ page }) => {
  mkdirSync(SHOTS, { recursive: true });
  // The example a second and a half in (its particles out along the brushes), held
  // there: a still page is quick to photograph however busy the machine is.
  await expect.poll(() => frameNumber(page), { timeout: 20_000 }).toBeGreaterThanOrEqual(90);
  await pause(page);
  for (const [tool, file, brushes] of [
    ['Draw', 'draw', false],
    ['Energy brush', 'energy', true],
    ['Motion', 'motion', false],
    ['Flow particle design', 'design', null],
  ] as const) {
    await button(page, tool).click();
    await expect(button(page, tool)).toHaveAttribute('aria-pressed', 'true');
    // The scene canvas as this tool paints it, not the last tool's picture.
    await sceneShows(page, brushes === null ? {} : { showBrushes: brushes });
    await page.screenshot({ path: `${SHOTS}/editor-${file}.png` });
  }
  await button(page, 'Export').click();
  await page.screenshot({ path: `${SHOTS}/editor-export-dialog.png` });
  await page.keyboard.press('Escape');
  await expect(page.getByRole('dialog', { name: 'Export' })).toHaveCount(0);
});

/** The editor's document store, which the canvas exposes for browser tests. */
async function brushInDoc(page: Page, id: string): Promise<Record<string, unknown> | null> {
  return page.evaluate((brushId) => {
    const store = (window as unknown as Record<string, { getState(): { doc: unknown } }>).__ebStore;
    const doc = store.getState().doc as { layers: { brushes: { id: string }[] }[] };
    for (const l of doc.layers) for (const b of l.brushes) if (b.id === brushId) return b;
    return null;
  }, id);
}

async function selectBrush(page: Page, id: string): Promise<void> {
  // Selecting by the handle on the canvas is the canvas's test; here the store does it.
  await page.evaluate((brushId) => {
    const store = (window as unknown as Record<string, { getState(): { set(p: object): void } }>)
      .__ebStore;
    store.getState().set({ selectedBrushId: brushId });
  }, id);
}

test('the selected brush: its sliders edit it live, one undo step per drag; Delete brush', async ({
  page,
}) => {
  // Many drags: 15 s on a calm machine, past 30 s at load 15.
  test.slow();
  await button(page, 'Energy brush').click();
  await selectBrush(page, 'curl');
  const panel = page.getByRole('group', { name: 'Selected brush · Swirl' });
  await expect(panel).toBeVisible();
  const size = panel.getByRole('slider', { name: 'Size', exact: true });
  await expect(size).toHaveValue('70');
  // The swirl brush of the example turns counter-clockwise.
  const clockwise = panel.getByRole('checkbox', { name: 'Clockwise' });
  await expect(clockwise).not.toBeChecked();

  await dragSlider(page, size, 0.8);
  const dragged = Number(await size.inputValue());
  expect(dragged).toBeGreaterThan(150);
  expect((await brushInDoc(page, 'curl'))?.size).toBe(dragged);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Change brush size');

  await dragSlider(page, panel.getByRole('slider', { name: 'Size fade out', exact: true }), 0.5);
  const fade = (await brushInDoc(page, 'curl'))?.fade as { size?: { out: number } };
  expect(fade.size?.out).toBeGreaterThan(0.3);
  await clockwise.check();
  expect((await brushInDoc(page, 'curl'))?.clockwise).toBe(true);

  // Three edits, three steps: clockwise, the fade drag, the size drag.
  await button(page, 'Undo').click();
  await button(page, 'Undo').click();
  expect((await brushInDoc(page, 'curl'))?.size).toBe(dragged);
  await button(page, 'Undo').click();
  expect((await brushInDoc(page, 'curl'))?.size).toBe(70);
  await expect(button(page, 'Undo')).toBeDisabled();

  await button(page, 'Delete brush').click();
  expect(await brushInDoc(page, 'curl')).toBeNull();
  await expect(page.getByRole('group', { name: 'New brushes', exact: true })).toBeVisible();
  await expect(layerRow(page, 'Smoke')).toContainText('2 brushes');
});

/** The stroke of the document with this id, as plain data (null if none). */
async function strokeInDoc(page: Page, id: string): Promise<Record<string, unknown> | null> {
  return page.evaluate((strokeId) => {
    const store = (window as unknown as Record<string, { getState(): { doc: unknown } }>).__ebStore;
    const doc = store.getState().doc as { layers: { strokes: { id: string }[] }[] };
    for (const l of doc.layers) for (const s of l.strokes) if (s.id === strokeId) return s;
    return null;
  }, id);
}

test('Rigid body on the selected stroke: one undoable edit of the document', async ({ page }) => {
  await button(page, 'Select').click();
  // Selecting by clicking on the canvas is the canvas's test; here the store does it.
  await page.evaluate(() => {
    const store = (window as unknown as Record<string, { getState(): { set(p: object): void } }>)
      .__ebStore;
    store.getState().set({ selectedStrokeId: 'filament' });
  });
  const rigidBody = page.getByRole('checkbox', { name: 'Rigid body', exact: true });
  await expect(rigidBody).not.toBeChecked();
  await expect(rigidBody.locator('..')).toHaveAttribute('title', /like a leaf on water/);
  expect((await strokeInDoc(page, 'filament'))?.rigidBody).toBe(false);
  await rigidBody.check();
  expect((await strokeInDoc(page, 'filament'))?.rigidBody).toBe(true);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Change stroke rigidBody');
  await button(page, 'Undo').click();
  expect((await strokeInDoc(page, 'filament'))?.rigidBody).toBe(false);
  await expect(rigidBody).not.toBeChecked();
  await expect(button(page, 'Undo')).toBeDisabled();
  expect(problems).toEqual([]);
});

test('Reset puts the strokes back to their drawn shape', async ({ page }) => {
  await expect.poll(() => frameNumber(page)).toBeGreaterThan(30);
  await pause(page);
  await button(page, 'Energy brush').click();
  await page.getByRole('checkbox', { name: 'Show flow particles', exact: true }).uncheck();
  const moved = await stagePixels(page);
  await button(page, 'Reset').click();
  await expect.poll(() => frameNumber(page)).toBe(0);
  // The canvas redraws a paused scene only when the store changes (a reset is not a
  // store change yet — reported to the canvas's owner); a view toggle forces one.
  const fill = page.getByRole('checkbox', { name: 'Show fill', exact: true });
  await fill.uncheck();
  await fill.check();
  await expect.poll(async () => countChanged(moved, await stagePixels(page))).toBeGreaterThan(100);
});

test('Show velocity field draws the field over the canvas', async ({ page }) => {
  // Some particles in flight first: at frame 0 none has been emitted, and the field is zero.
  await expect.poll(() => frameNumber(page), { timeout: 20_000 }).toBeGreaterThan(60);
  await pause(page);
  await button(page, 'Energy brush').click();
  const field = page.getByRole('checkbox', { name: 'Show velocity field', exact: true });
  await expect(field).not.toBeChecked();
  const before = await stagePixels(page);
  await field.check();
  await expect.poll(async () => countChanged(before, await stagePixels(page))).toBeGreaterThan(500);
});

/** The document's layer ids, back to front. */
async function layerOrder(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const store = (window as unknown as Record<string, { getState(): { doc: unknown } }>).__ebStore;
    return (store.getState().doc as { layers: { id: string }[] }).layers.map((l) => l.id);
  });
}

test('layers: Move layer up / down and Alt+↑ / Alt+↓ reorder them, each one undo step', async ({
  page,
}) => {
  await pause(page);
  await setView(page, 'Show flow particles', false);
  await button(page, 'Add layer').click();
  const [back, front] = await layerOrder(page);
  expect(back).toBe('smoke');
  // An opaque red square on the new layer, in front of the example's stroke, hides it.
  await page.evaluate((layerId) => {
    const store = (
      window as unknown as Record<string, { getState(): { edit(l: string, r: unknown): void } }>
    ).__ebStore;
    store.getState().edit('Add cover', (d: { layers: { id: string; strokes: unknown[] }[] }) => {
      d.layers
        .find((l) => l.id === layerId)!
        .strokes.push({
          id: 'cover',
          points: [
            [60, 160],
            [740, 160],
            [740, 590],
            [60, 590],
          ],
          closed: true,
          fill: '#ff0000',
          dynamic: false,
          color: '#ff0000',
          width: 2,
          opacity: 1,
          texture: null,
          anchors: [],
          rigid: [],
        });
    });
  }, front);
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeLessThan(20);

  // The new layer is active and in front: it can go down, not up.
  await expect(layerRows(page).first()).toHaveAccessibleName('Layer 2');
  await expect(button(page, 'Move layer up')).toBeDisabled();
  await expect(button(page, 'Move layer down')).toBeEnabled();
  await button(page, 'Move layer down').click();
  expect(await layerOrder(page)).toEqual([front, back]);
  await expect(layerRows(page).first()).toHaveAccessibleName('Smoke');
  await expect(layerRows(page).last()).toHaveAccessibleName('Layer 2');
  await expect(button(page, 'Move layer down')).toBeDisabled();
  await expect(button(page, 'Move layer up')).toBeEnabled();
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Move layer Layer 2 down');
  // The example's stroke is drawn over the square now.
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeGreaterThan(200);

  await button(page, 'Undo').click();
  expect(await layerOrder(page)).toEqual([back, front]);
  await expect(layerRows(page).first()).toHaveAccessibleName('Layer 2');
  await expect.poll(async () => countNear(await stagePixels(page), FILAMENT)).toBeLessThan(20);
  await button(page, 'Redo').click();
  expect(await layerOrder(page)).toEqual([front, back]);
  await button(page, 'Move layer up').click();
  expect(await layerOrder(page)).toEqual([back, front]);

  // From the keyboard, on a focused row (not necessarily the active one); it keeps the focus.
  const smoke = layerRow(page, 'Smoke');
  await smoke.focus();
  await page.keyboard.press('Alt+ArrowUp');
  expect(await layerOrder(page)).toEqual([front, back]);
  await expect(layerRows(page).first()).toHaveAccessibleName('Smoke');
  await expect(smoke).toBeFocused();
  // At the front already: nothing happens, and nothing is added to undo.
  await page.keyboard.press('Alt+ArrowUp');
  expect(await layerOrder(page)).toEqual([front, back]);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Move layer Smoke up');
  await page.keyboard.press('Alt+ArrowDown');
  expect(await layerOrder(page)).toEqual([back, front]);
  await expect(smoke).toBeFocused();
  await button(page, 'Undo').click();
  expect(await layerOrder(page)).toEqual([front, back]);
});
