import { mkdirSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { createCanvas } from '@napi-rs/canvas';
import {
  SCENE_ONLY,
  button,
  canvas,
  dab,
  decode,
  drag,
  line,
  pageTransform,
  sceneShows,
  toPage,
  zoom,
  type Pixels,
  type RGB,
  type XY,
} from './support/canvasPage.ts';

/*
 * The editor's main canvas as a person uses it, with the mouse: draw, brush
 * constraints, paint energy brushes, move and delete them by their handles, pan,
 * zoom, load and lasso a texture. Controls are found by their accessible names
 * (DESIGN §5). Each test checks the canvas's pixels or the document
 * (`window.__ebStore`, which the canvas attaches) — never only that a click worked.
 */

const SHOTS = '.tmp/canvas';
/** The stroke colour the tests pick: far from every overlay colour. */
const INK = '#111111';
const INK_RGB: RGB = [0x11, 0x11, 0x11];

interface DocStroke {
  id: string;
  points: number[][];
  anchors: number[][];
  rigid: number[][];
  closed: boolean;
  fill: string | null;
  texture: { image: string; x: number; y: number; width: number; height: number } | null;
}
interface DocBrush {
  id: string;
  particle: string;
  path: XY[];
}
interface DocLayer {
  id: string;
  name: string;
  strokes: DocStroke[];
  brushes: DocBrush[];
  motion: { points: number[][]; speed: number } | null;
}

// ——— Reading the page ———

async function layers(page: Page): Promise<DocLayer[]> {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: { layers: unknown } } } })
      .__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc.layers)) as DocLayer[];
  });
}

async function editorState<T>(page: Page, key: string): Promise<T> {
  return page.evaluate(
    (k) =>
      (
        window as unknown as { __ebStore: { getState(): Record<string, unknown> } }
      ).__ebStore.getState()[k] as T,
    key,
  );
}

/** The canvas as it looks now, in page px relative to the canvas's top-left corner. */
async function pixels(page: Page, name?: string): Promise<Pixels> {
  const png = await canvas(page).screenshot({
    animations: 'allow',
    caret: 'initial',
    style: SCENE_ONLY,
  });
  if (name) {
    mkdirSync(SHOTS, { recursive: true });
    await canvas(page).screenshot({ path: `${SHOTS}/${name}.png` });
  }
  return decode(png);
}

/** A rectangle of scene px as canvas-relative page px. */
async function sceneRect(page: Page, a: XY, b: XY): Promise<Rect> {
  const v = await canvas(page).evaluate((el: HTMLCanvasElement) => ({
    zoom: Number(el.dataset.zoom),
    x: Number(el.dataset.viewX),
    y: Number(el.dataset.viewY),
  }));
  return {
    x0: v.x + a[0] * v.zoom,
    y0: v.y + a[1] * v.zoom,
    x1: v.x + b[0] * v.zoom,
    y1: v.y + b[1] * v.zoom,
  };
}

type Rect = { x0: number; y0: number; x1: number; y1: number };

function near(p: Pixels, i: number, c: RGB, tolerance: number): boolean {
  return (
    Math.abs(p.data[i] - c[0]) <= tolerance &&
    Math.abs(p.data[i + 1] - c[1]) <= tolerance &&
    Math.abs(p.data[i + 2] - c[2]) <= tolerance
  );
}

/** Pixels of colour c (within tolerance), optionally only inside a rectangle. */
function countNear(p: Pixels, c: RGB, r?: Rect, tolerance = 40): number {
  let n = 0;
  const [x0, y0, x1, y1] = r
    ? [
        Math.max(0, Math.floor(r.x0)),
        Math.max(0, Math.floor(r.y0)),
        Math.min(p.width, Math.ceil(r.x1)),
        Math.min(p.height, Math.ceil(r.y1)),
      ]
    : [0, 0, p.width, p.height];
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) if (near(p, 4 * (y * p.width + x), c, tolerance)) n++;
  }
  return n;
}

/** Pixels that differ between two pictures, optionally only inside a rectangle. */
function countChanged(a: Pixels, b: Pixels, r?: Rect, tolerance = 8): number {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  const [x0, y0, x1, y1] = r
    ? [
        Math.max(0, Math.floor(r.x0)),
        Math.max(0, Math.floor(r.y0)),
        Math.min(a.width, Math.ceil(r.x1)),
        Math.min(a.height, Math.ceil(r.y1)),
      ]
    : [0, 0, a.width, a.height];
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const i = 4 * (y * a.width + x);
      const d = Math.max(
        Math.abs(a.data[i] - b.data[i]),
        Math.abs(a.data[i + 1] - b.data[i + 1]),
        Math.abs(a.data[i + 2] - b.data[i + 2]),
      );
      if (d > tolerance) n++;
    }
  }
  return n;
}

/** How much darker than white a rectangle is, summed: ink of any line width, antialiased or not. */
function inkAmount(p: Pixels, r: Rect): number {
  let sum = 0;
  for (let y = Math.max(0, Math.floor(r.y0)); y < Math.min(p.height, r.y1); y++) {
    for (let x = Math.max(0, Math.floor(r.x0)); x < Math.min(p.width, r.x1); x++) {
      sum += 255 - p.data[4 * (y * p.width + x)];
    }
  }
  return sum;
}

/** Mean distance (page px) of ink pixels from a horizontal line: how far a stroke has bent. */
function inkSpread(p: Pixels, lineY: number, r: Rect): number {
  let sum = 0;
  let n = 0;
  for (let y = Math.max(0, Math.floor(r.y0)); y < Math.min(p.height, r.y1); y++) {
    for (let x = Math.max(0, Math.floor(r.x0)); x < Math.min(p.width, r.x1); x++) {
      if (near(p, 4 * (y * p.width + x), INK_RGB, 50)) {
        sum += Math.abs(y - lineY);
        n++;
      }
    }
  }
  return n > 0 ? sum / n : 0;
}

// ——— Acting as a person ———

/** The default example's layer, emptied (a person presses Clear layer). */
async function startEmpty(page: Page): Promise<void> {
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await layers(page))[0].strokes.length).toBe(0);
}

async function pickInk(page: Page): Promise<void> {
  await button(page, 'Draw').click();
  await page.getByLabel('Colour', { exact: true }).fill(INK);
}

async function setCheck(page: Page, name: string, on: boolean): Promise<void> {
  await page.getByRole('checkbox', { name, exact: true }).setChecked(on);
}

// Hundreds of pointer moves each: a trace's DOM snapshot and screencast of every one
// (a canvas each time) made these tests ten times slower. Actions and sources are kept.
test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(m.text());
  });
  await page.goto('/');
  await expect(canvas(page)).toBeVisible();
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

// ——— The tests ———

test('Figure 13: draw, anchor both ends, a smoke brush bends the stroke; swirl, wind, field, fill', async ({
  page,
}) => {
  await startEmpty(page);
  await pickInk(page);

  // (a) A horizontal stroke, drawn with many small moves.
  await drag(page, line([200, 320], [600, 320], 40));
  let doc = await layers(page);
  expect(doc[0].strokes).toHaveLength(1);
  const stroke = doc[0].strokes[0];
  expect(stroke.points.length).toBeGreaterThan(20);
  expect(stroke.points[0][0]).toBeCloseTo(200, 0);
  expect(stroke.points.at(-1)![0]).toBeCloseTo(600, 0);
  // A mouse has no pressure: plain [x, y] points.
  expect(stroke.points.every((p) => p.length === 2)).toBe(true);
  const band = await sceneRect(page, [190, 280], [610, 360]);
  expect(countNear(await pixels(page), INK_RGB, band)).toBeGreaterThan(300);

  // Anchor both ends: red marks appear there, the ranges are in the document.
  await button(page, 'Anchor').click();
  await drag(page, dab([200, 320]));
  await drag(page, dab([600, 320]));
  doc = await layers(page);
  const anchors = doc[0].strokes[0].anchors;
  expect(anchors).toHaveLength(2);
  expect(anchors[0][0]).toBe(0);
  expect(anchors[0][1]).toBeGreaterThan(0.02);
  expect(anchors[0][1]).toBeLessThan(0.1);
  expect(anchors[1][1]).toBe(1);
  expect(anchors[1][0]).toBeGreaterThan(0.9);
  const anchored = await pixels(page, 'canvas-anchored');
  expect(
    countNear(anchored, [0xdc, 0x26, 0x26], await sceneRect(page, [185, 305], [230, 335])),
  ).toBeGreaterThan(10);
  expect(
    countNear(anchored, [0xdc, 0x26, 0x26], await sceneRect(page, [570, 305], [615, 335])),
  ).toBeGreaterThan(10);
  expect(
    countNear(anchored, [0xdc, 0x26, 0x26], await sceneRect(page, [300, 305], [500, 335])),
  ).toBe(0);

  // (b) A smoke brush from below the stroke to above it.
  await button(page, 'Energy brush').click();
  await button(page, 'Smoke').click();
  await drag(page, line([400, 560], [400, 80], 20));
  doc = await layers(page);
  expect(doc[0].brushes).toHaveLength(1);
  const smoke = doc[0].brushes[0];
  expect(smoke.particle).toBe('smoke');
  expect(smoke.path[0][1]).toBeGreaterThan(smoke.path.at(-1)![1]);
  expect(await editorState(page, 'selectedBrushId')).toBe(smoke.id);

  // (c) The stroke moves: its middle bends away from where it was drawn, its ends stay.
  await button(page, 'Draw').click();
  const lineY = (await sceneRect(page, [0, 320], [0, 320])).y0;
  const middle = await sceneRect(page, [300, 120], [500, 520]);
  const drawnSpread = inkSpread(await pixels(page), lineY, middle);
  await expect
    .poll(async () => inkSpread(await pixels(page), lineY, middle), { timeout: 15_000 })
    .toBeGreaterThan(drawnSpread + 6);
  await pixels(page, 'canvas-smoke-bends');
  const ends = await page.evaluate(async () => {
    const sim = (
      window as unknown as {
        __ebSim: {
          snapshot(): Promise<{ layers: { strokes: { xy: Float64Array; count: number }[] }[] }>;
        };
      }
    ).__ebSim;
    const s = (await sim.snapshot()).layers[0].strokes[0];
    return [s.xy[0], s.xy[1], s.xy[2 * s.count - 2], s.xy[2 * s.count - 1]];
  });
  expect(ends[0]).toBeCloseTo(200, 0);
  expect(ends[1]).toBeCloseTo(320, 0);
  expect(ends[2]).toBeCloseTo(600, 0);
  expect(ends[3]).toBeCloseTo(320, 0);

  // (d, e) A swirl and a wind brush join it.
  await button(page, 'Energy brush').click();
  await button(page, 'Swirl').click();
  await drag(page, line([260, 440], [330, 240], 20));
  await button(page, 'Wind').click();
  await drag(page, line([520, 460], [640, 260], 20));
  doc = await layers(page);
  expect(doc[0].brushes.map((b) => b.particle)).toEqual(['smoke', 'swirl', 'wind']);
  await pixels(page, 'canvas-three-brushes');

  // (f) The velocity field: paused, the picture changes only by the view option.
  await button(page, 'Pause').click();
  await setCheck(page, 'Show flow particles', false);
  const plain = await pixels(page);
  await setCheck(page, 'Show velocity field', true);
  const field = await pixels(page, 'canvas-velocity-field');
  expect(countChanged(plain, field)).toBeGreaterThan(500);
  await setCheck(page, 'Show velocity field', false);
  expect(countChanged(plain, await pixels(page))).toBe(0);

  // (h, i) Fill: a filled loop shows its fill colour only while Show fill is on.
  await button(page, 'Draw').click();
  await button(page, 'Brush').click();
  await button(page, 'Fill').click();
  const loop: XY[] = Array.from({ length: 41 }, (_, i) => [
    150 + 60 * Math.cos((2 * Math.PI * i) / 40),
    130 + 50 * Math.sin((2 * Math.PI * i) / 40),
  ]);
  await drag(page, loop);
  doc = await layers(page);
  const blob = doc[0].strokes[1];
  expect(blob).toMatchObject({ closed: true });
  expect(blob.fill).not.toBeNull();
  const fill = hex(blob.fill!);
  const inside = await sceneRect(page, [110, 100], [190, 160]);
  expect(countNear(await pixels(page, 'canvas-fill-on'), fill, inside, 12)).toBeGreaterThan(1000);
  await button(page, 'Energy brush').click();
  await setCheck(page, 'Show fill', false);
  expect(countNear(await pixels(page, 'canvas-fill-off'), fill, inside, 12)).toBe(0);
  await setCheck(page, 'Show fill', true);
  expect(countNear(await pixels(page), fill, inside, 12)).toBeGreaterThan(1000);
});

test('a brush in one layer leaves the strokes of another layer still', async ({ page }) => {
  await startEmpty(page);
  await pickInk(page);
  await drag(page, line([150, 160], [650, 160], 20));
  await button(page, 'Add layer').click();
  await drag(page, line([150, 420], [650, 420], 20));
  expect((await layers(page)).map((l) => l.strokes.length)).toEqual([1, 1]);
  // A smoke brush in the new layer, crossing both strokes.
  await button(page, 'Energy brush').click();
  await button(page, 'Smoke').click();
  await drag(page, line([400, 590], [400, 20], 20));
  const doc = await layers(page);
  expect(doc[0].brushes).toHaveLength(0);
  expect(doc[1].brushes).toHaveLength(1);

  // Only the strokes on the canvas: no brush overlays, no particle icons.
  await setCheck(page, 'Show flow particles', false);
  await button(page, 'Draw').click();
  // The "before" picture is of a frame the worker painted after these changes.
  await sceneShows(page, { showParticles: false, showBrushes: false });
  const upper = await sceneRect(page, [100, 100], [700, 220]);
  const lower = await sceneRect(page, [100, 300], [700, 560]);
  const before = await pixels(page, 'canvas-layers-before');
  await expect
    .poll(async () => countChanged(before, await pixels(page), lower), { timeout: 15_000 })
    .toBeGreaterThan(200);
  const after = await pixels(page, 'canvas-layers-after');
  expect(countChanged(before, after, upper)).toBe(0);
});

test('a brush moves by its handle and is deleted by dragging it out of the canvas; Undo brings each back', async ({
  page,
}) => {
  await startEmpty(page);
  await button(page, 'Energy brush').click();
  await button(page, 'Smoke').click();
  await drag(page, line([300, 520], [300, 200], 20));
  let [brush] = (await layers(page))[0].brushes;
  const drawn = brush.path;
  expect(drawn[0][0]).toBeCloseTo(300, 0);

  // Click empty canvas: deselect; press on the handle: select.
  await drag(page, [
    [650, 100],
    [650, 100],
  ]);
  expect(await editorState(page, 'selectedBrushId')).toBeNull();
  // The handle is drawn in the smoke colour at the path's start.
  const handleAt = async (p: XY) =>
    countNear(
      await pixels(page),
      [0x25, 0x63, 0xeb],
      await sceneRect(page, [p[0] - 4, p[1] - 4], [p[0] + 4, p[1] + 4]),
      30,
    );
  expect(await handleAt([300, 520])).toBeGreaterThan(5);

  // Drag the handle 200 px (scene) to the right.
  await drag(page, line([300, 520], [500, 520], 20));
  expect(await editorState(page, 'selectedBrushId')).toBe(brush.id);
  [brush] = (await layers(page))[0].brushes;
  expect(brush.path[0][0]).toBeCloseTo(500, 0);
  expect(brush.path.at(-1)![0]).toBeCloseTo(500, 0);
  expect(brush.path[0][1]).toBeCloseTo(520, 0);
  await pixels(page, 'canvas-brush-moved');
  expect(await handleAt([500, 520])).toBeGreaterThan(5);
  // One undo step for the whole drag.
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Move brush');
  await button(page, 'Undo').click();
  expect((await layers(page))[0].brushes[0].path).toEqual(drawn);
  await button(page, 'Redo').click();
  expect((await layers(page))[0].brushes[0].path[0][0]).toBeCloseTo(500, 0);

  // Drag it by its handle out of the canvas, onto the layer panel: gone.
  const [hx, hy] = await toPage(page, [500, 520]);
  const panel = await page.getByRole('complementary', { name: 'Layers' }).boundingBox();
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  await page.mouse.move(hx + 50, hy, { steps: 5 });
  await page.mouse.move(panel!.x + panel!.width / 2, panel!.y + panel!.height / 2, { steps: 20 });
  await pixels(page, 'canvas-brush-release-to-delete');
  await page.mouse.up();
  expect((await layers(page))[0].brushes).toHaveLength(0);
  expect(await editorState(page, 'selectedBrushId')).toBeNull();
  expect(await handleAt([500, 520])).toBe(0);
  await expect(button(page, 'Undo')).toHaveAttribute('title', 'Undo Delete brush');
  // Undo: back where the drag began.
  await button(page, 'Undo').click();
  const [back] = (await layers(page))[0].brushes;
  expect(back.path[0][0]).toBeCloseTo(500, 0);
  expect(await handleAt([500, 520])).toBeGreaterThan(5);
});

test('constraints: rigidity is marked green, and Erase constraint takes it off', async ({
  page,
}) => {
  await startEmpty(page);
  await pickInk(page);
  await drag(page, line([200, 300], [600, 300], 20));
  await button(page, 'Rigidity').click();
  await drag(page, line([330, 300], [470, 300], 14));
  let [s] = (await layers(page))[0].strokes;
  expect(s.rigid).toHaveLength(1);
  expect(s.rigid[0][0]).toBeGreaterThan(0.25);
  expect(s.rigid[0][1]).toBeLessThan(0.75);
  const green: RGB = [0x16, 0xa3, 0x4a];
  const mid = await sceneRect(page, [340, 290], [460, 310]);
  expect(countNear(await pixels(page, 'canvas-rigid'), green, mid)).toBeGreaterThan(20);
  await button(page, 'Erase constraint').click();
  await drag(page, line([320, 300], [480, 300], 14));
  [s] = (await layers(page))[0].strokes;
  expect(s.rigid).toEqual([]);
  expect(countNear(await pixels(page), green, mid)).toBe(0);
  // Each brushing was one undo step.
  await button(page, 'Undo').click();
  expect((await layers(page))[0].strokes[0].rigid).toHaveLength(1);
});

test('Select: click a stroke, restyle it, drag it, delete it; each one undo step', async ({
  page,
}) => {
  await startEmpty(page);
  await pickInk(page);
  // A static stroke keeps still, so its pixels say where it is.
  await button(page, 'Static').click();
  await drag(page, line([200, 300], [600, 300], 20));
  await drag(page, line([200, 450], [600, 450], 20));
  await button(page, 'Select').click();
  await drag(page, [[400, 302]]);
  const [first, second] = (await layers(page))[0].strokes;
  expect(await editorState(page, 'selectedStrokeId')).toBe(first.id);
  // The toolbar now speaks of the selection and edits it, one undo step per change.
  await expect(page.getByText('Selected stroke', { exact: true })).toBeVisible();
  // Between the selection box's dashes, which lie 8 px or more off the line.
  const band = await sceneRect(page, [300, 294], [500, 306]);
  const thin = inkAmount(await pixels(page), band);
  const thickness = page.getByRole('slider', { name: 'Thickness' });
  await thickness.focus();
  for (let i = 0; i < 6; i++) await thickness.press('ArrowRight');
  const widths = () =>
    layers(page).then((l) => l[0].strokes.map((s) => (s as unknown as { width: number }).width));
  expect(await widths()).toEqual([6, 3]);
  // Twice the width, about twice the ink.
  await expect
    .poll(async () => inkAmount(await pixels(page, 'canvas-select'), band))
    .toBeGreaterThan(1.6 * thin);

  // A drag moves it, and the picture with it.
  await drag(page, line([400, 300], [400, 380], 8));
  expect((await layers(page))[0].strokes[0].points[0][1]).toBeCloseTo(380, 0);
  const moved = await sceneRect(page, [300, 374], [500, 386]);
  await expect.poll(async () => inkAmount(await pixels(page), moved)).toBeGreaterThan(thin);
  expect(inkAmount(await pixels(page), band)).toBeLessThan(thin / 4);

  // Delete removes it; Undo brings it back, then undoes the move.
  await page.keyboard.press('Delete');
  expect((await layers(page))[0].strokes.map((s) => s.id)).toEqual([second.id]);
  await button(page, 'Undo').click();
  expect((await layers(page))[0].strokes.map((s) => s.id)).toEqual([first.id, second.id]);
  await button(page, 'Undo').click();
  expect((await layers(page))[0].strokes[0].points[0][1]).toBeCloseTo(300, 0);
  // Clicking empty canvas deselects.
  await drag(page, [[400, 150]]);
  expect(await editorState(page, 'selectedStrokeId')).toBeNull();
});

test('the overlay is left alone while nothing is marked on it, and shows a selection at once', async ({
  page,
}) => {
  await startEmpty(page);
  await pickInk(page);
  await button(page, 'Static').click();
  await drag(page, line([200, 300], [600, 300], 20));
  // The scene plays with the Draw tool: the overlay is asked for every frame, and
  // with nothing to mark it is not cleared (a clear costs a composite of the page).
  const clearsOver = (frames: number) =>
    page.evaluate(
      (frames) =>
        new Promise<number>((resolve) => {
          const overlay = document.querySelector<HTMLCanvasElement>('canvas.editor-canvas');
          const ctx = overlay!.getContext('2d')!;
          const clear = ctx.clearRect;
          let clears = 0;
          ctx.clearRect = function (...args) {
            clears++;
            return clear.apply(this, args);
          };
          let left = frames;
          const tick = () => {
            if (--left > 0) requestAnimationFrame(tick);
            else {
              ctx.clearRect = clear;
              resolve(clears);
            }
          };
          requestAnimationFrame(tick);
        }),
      frames,
    );
  // The overlay's own pixels: any not transparent?
  const marked = () =>
    page.evaluate(() => {
      const overlay = document.querySelector<HTMLCanvasElement>('canvas.editor-canvas')!;
      const data = overlay.getContext('2d')!.getImageData(0, 0, overlay.width, overlay.height).data;
      let n = 0;
      for (let i = 3; i < data.length; i += 4) if (data[i] > 0) n++;
      return n;
    });
  expect(await editorState(page, 'playing')).toBe(true);
  // The pointer away from the canvas (over it, the Draw tool marks where it would
  // draw). The line drawn stays on the overlay until the frame after the press ends:
  // cleared then, once; from there on, untouched.
  const away = async () => {
    const box = await page.getByRole('heading', { name: 'Layers' }).boundingBox();
    await page.mouse.move(box!.x + 10, box!.y + 5);
  };
  await away();
  await expect.poll(marked).toBe(0);
  expect(await clearsOver(30)).toBe(0);
  await button(page, 'Select').click();
  await drag(page, [[400, 302]]);
  await expect.poll(marked).toBeGreaterThan(100);
  // Deselected, the overlay is cleared once, then left alone again.
  await drag(page, [[400, 150]]);
  await away();
  await expect.poll(marked).toBe(0);
  expect(await clearsOver(30)).toBe(0);
});

test('pan with Space-drag and the middle button, zoom with the wheel around the pointer', async ({
  page,
}) => {
  await startEmpty(page);
  await pickInk(page);
  await drag(page, line([200, 300], [600, 300], 20));
  await button(page, 'Pause').click();

  // The wheel zooms in around the pointer: the scene point under it stays there.
  const under: XY = [400, 300];
  const [px, py] = await toPage(page, under);
  const z0 = await zoom(page);
  await page.mouse.move(px, py);
  await page.mouse.wheel(0, -300);
  await expect.poll(() => zoom(page)).toBeGreaterThan(z0 * 1.2);
  const [qx, qy] = await toPage(page, under);
  expect(Math.abs(qx - px)).toBeLessThan(1);
  expect(Math.abs(qy - py)).toBeLessThan(1);
  // Rendered sharp at the new zoom: the stroke stays a few px thick, not a blur.
  const zoomed = await pixels(page, 'canvas-zoomed');
  expect(countNear(zoomed, INK_RGB, undefined, 30)).toBeGreaterThan(500);

  // Space held, drag: the view pans; the stroke stays where it is in the document.
  const before = await toPage(page, under);
  await page.keyboard.down('Space');
  await page.mouse.move(px, py);
  await page.mouse.down();
  await page.mouse.move(px + 120, py + 40, { steps: 8 });
  await page.mouse.up();
  await page.keyboard.up('Space');
  const after = await toPage(page, under);
  expect(after[0] - before[0]).toBeCloseTo(120, 0);
  expect(after[1] - before[1]).toBeCloseTo(40, 0);
  const doc = await layers(page);
  expect(doc[0].strokes).toHaveLength(1);
  // A pan is not play/pause: still paused.
  await expect(button(page, 'Play')).toBeVisible();

  // The middle button pans too, and draws nothing.
  await page.mouse.move(after[0], after[1]);
  await page.mouse.down({ button: 'middle' });
  await page.mouse.move(after[0] - 60, after[1] - 30, { steps: 6 });
  await page.mouse.up({ button: 'middle' });
  const again = await toPage(page, under);
  expect(again[0] - after[0]).toBeCloseTo(-60, 0);
  expect(again[1] - after[1]).toBeCloseTo(-30, 0);
  expect((await layers(page))[0].strokes).toHaveLength(1);
});

test("a pen's pressure is kept in the points and thins the line", async ({ page }) => {
  await startEmpty(page);
  await pickInk(page);
  // Playwright's mouse is a mouse: a pen is dispatched as the browser would report one.
  const at = await pageTransform(page);
  const pts = line([200, 300], [600, 300], 40).map((p, i) => ({
    xy: at(p),
    pressure: i < 20 ? 0.2 : 1,
  }));
  await page.evaluate((pts) => {
    const c = document.querySelector('canvas.editor-canvas')!;
    const fire = (type: string, p: { xy: number[]; pressure: number }, buttons: number) =>
      c.dispatchEvent(
        new PointerEvent(type, {
          bubbles: true,
          pointerId: 7,
          pointerType: 'pen',
          isPrimary: true,
          clientX: p.xy[0],
          clientY: p.xy[1],
          pressure: p.pressure,
          button: type === 'pointermove' ? -1 : 0,
          buttons,
        }),
      );
    fire('pointerdown', pts[0], 1);
    for (const p of pts.slice(1)) fire('pointermove', p, 1);
    fire('pointerup', pts[pts.length - 1], 0);
  }, pts);
  const [s] = (await layers(page))[0].strokes;
  expect(s.points[0]).toEqual([200, 300, 0.2]);
  expect(s.points.at(-1)![2]).toBe(1);
  await button(page, 'Pause').click();
  // The light half is drawn thinner than the firm half: less ink over the same length.
  const shot = await pixels(page, 'canvas-pen-pressure');
  const light = inkAmount(shot, await sceneRect(page, [250, 285], [350, 315]));
  const firm = inkAmount(shot, await sceneRect(page, [450, 285], [550, 315]));
  expect(light).toBeGreaterThan(0);
  expect(firm).toBeGreaterThan(light * 3);
});

test('Load texture → place, resize → lasso: a textured stroke', async ({ page }) => {
  await startEmpty(page);
  await button(page, 'Draw').click();
  // A 200×100 picture: left half red, right half yellow.
  const img = createCanvas(200, 100);
  const g = img.getContext('2d');
  g.fillStyle = '#ff0000';
  g.fillRect(0, 0, 100, 100);
  g.fillStyle = '#ffff00';
  g.fillRect(100, 0, 100, 100);
  const png = await img.encode('png');
  const chooser = page.waitForEvent('filechooser');
  await button(page, 'Load texture').click();
  await (await chooser).setFiles({ name: 'stripes.png', mimeType: 'image/png', buffer: png });
  await expect.poll(() => editorState(page, 'drawMode')).toBe('texture');

  // Placed in the middle of the 800×600 scene at its own size: (300, 250)–(500, 350).
  const placed = await sceneRect(page, [300, 250], [500, 350]);
  // Half transparent over white: pink where the picture is red (once it is decoded).
  await expect
    .poll(async () => countNear(await pixels(page), [0xff, 0x73, 0x73], placed, 30))
    .toBeGreaterThan(1000);
  await pixels(page, 'canvas-texture-placed');

  // Move it by its top-left handle 50 px left, then make it twice as big by its corner.
  await drag(page, line([300, 250], [250, 250], 5));
  await drag(page, line([450, 350], [650, 450], 10));
  const draft = { x: 250, y: 250, width: 400, height: 200 };

  // Lasso a square across both colours.
  const lasso: XY[] = [
    ...line([380, 300], [520, 300], 10),
    ...line([520, 300], [520, 400], 10),
    ...line([520, 400], [380, 400], 10),
    ...line([380, 400], [380, 305], 10),
  ];
  await drag(page, lasso);
  const [s] = (await layers(page))[0].strokes;
  expect(s.closed).toBe(true);
  expect(s.fill).toBeNull();
  expect(s.texture).not.toBeNull();
  expect(s.texture!.image.startsWith('data:image/png;base64,')).toBe(true);
  expect(s.texture!.x).toBeCloseTo(draft.x, 0);
  expect(s.texture!.y).toBeCloseTo(draft.y, 0);
  expect(s.texture!.width).toBeCloseTo(draft.width, 0);
  expect(s.texture!.height).toBeCloseTo(draft.height, 0);
  expect(await editorState(page, 'drawMode')).toBe('brush');

  // The picture is gone; the stroke shows its part of it at full strength.
  await button(page, 'Pause').click();
  const textured = await pixels(page, 'canvas-textured-stroke');
  const redPart = await sceneRect(page, [390, 310], [440, 390]);
  const yellowPart = await sceneRect(page, [460, 310], [510, 390]);
  expect(countNear(textured, [0xff, 0, 0], redPart, 40)).toBeGreaterThan(500);
  expect(countNear(textured, [0xff, 0xff, 0], yellowPart, 40)).toBeGreaterThan(500);
  // Outside the lasso, nothing of it.
  const outside = await sceneRect(page, [260, 260], [360, 290]);
  expect(countNear(textured, [0xff, 0x73, 0x73], outside, 30)).toBe(0);
});

test.describe('at a device pixel ratio of 2', () => {
  test.use({ deviceScaleFactor: 2 });

  test('the backing store has two device pixels per CSS pixel, and lines stay crisp', async ({
    page,
  }) => {
    const size = await canvas(page).evaluate((el: HTMLCanvasElement) => ({
      w: el.width,
      h: el.height,
      cw: el.getBoundingClientRect().width,
      ch: el.getBoundingClientRect().height,
    }));
    expect(Math.abs(size.w - size.cw * 2)).toBeLessThanOrEqual(1);
    expect(Math.abs(size.h - size.ch * 2)).toBeLessThanOrEqual(1);
    await startEmpty(page);
    await pickInk(page);
    await drag(page, line([200, 300], [600, 300], 20));
    await button(page, 'Pause').click();
    // A 3 px stroke at ~0.96 zoom is ~6 device px: its core is full ink, not a smear.
    const shot = await decode(
      await canvas(page).screenshot({ scale: 'device', style: SCENE_ONLY }),
    );
    expect(countNear(shot, INK_RGB, undefined, 12)).toBeGreaterThan(1500);
  });
});

function hex(css: string): RGB {
  const n = Number.parseInt(css.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

test("Motion: a drag records the active layer's path with its timing; Speed and Clear motion", async ({
  page,
}) => {
  await button(page, 'Motion').click();
  const at = await pageTransform(page);
  const [sx, sy] = at([400, 300]);
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++) {
    const [x, y] = at([400 + i * 8, 300 - i * 2]);
    await page.mouse.move(x, y);
    await page.waitForTimeout(15);
  }
  await page.mouse.up();
  const motion = async () =>
    (await layers(page))[0].motion as { points: number[][]; speed: number } | null;
  const recorded = (await motion())!;
  expect(recorded.points.length).toBeGreaterThan(3);
  // Offsets relative to where the drag began; frames increase with the drag's time.
  expect(recorded.points[0].slice(1)).toEqual([0, 0]);
  const last = recorded.points.at(-1)!;
  expect(last[1]).toBeGreaterThan(120);
  expect(last[2]).toBeLessThan(-20);
  expect(last[0]).toBeGreaterThan(recorded.points[0][0]);

  const bar = page.getByRole('toolbar', { name: 'Motion options' });
  await expect(bar.getByRole('slider', { name: 'Speed' })).toBeEnabled();
  await bar.getByRole('slider', { name: 'Speed' }).fill('2');
  await expect.poll(async () => (await motion())?.speed).toBe(2);
  await bar.getByRole('button', { name: 'Clear motion' }).click();
  await expect.poll(motion).toBeNull();
  await button(page, 'Undo').click();
  await expect.poll(async () => (await motion())?.points.length).toBe(recorded.points.length);
});
