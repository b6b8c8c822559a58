import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import type { Scene } from '../src/core/index.ts';
import { importSvg } from '../src/import/importSvg.ts';
import {
  button,
  canvas,
  countNear,
  docOf,
  pixelsOf,
  sceneShows,
  toPage,
  watchProblems,
  type RGB,
  type XY,
} from './support/canvasPage.ts';

/*
 * Issue 14: a person brings a drawing made elsewhere. Import (the file chooser) or a
 * drop on the canvas adds its groups as layers, drawn where the SVG puts them, in
 * one edit that Undo takes back; a file that is refused says why and changes nothing.
 */

let problems: string[] = [];
test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(0);
  // A still picture to compare: no particles moving the strokes.
  if (await button(page, 'Pause').isVisible()) await button(page, 'Pause').click();
});
test.afterEach(() => expect(problems).toEqual([]));

/** A drawing the size of the scene: a red box on one layer, a blue wave on another, and text. */
function drawing(w: number, h: number): string {
  return `<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 ${w} ${h}">
  <g inkscape:label="Box" transform="translate(100 80)"><rect width="200" height="120" fill="#ff0000"/></g>
  <g inkscape:label="Wave"><path d="M 400 300 q 50 -60 100 0 t 100 0" fill="none" stroke="#0000ff" stroke-width="8"/></g>
  <text x="10" y="10">skipped</text>
</svg>`;
}

/** Page-relative pixel box of a scene rectangle, for counting in a canvas screenshot. */
async function boxOf(page: Page, a: XY, b: XY): Promise<[number, number, number, number]> {
  const [ax, ay] = await toPage(page, a);
  const [bx, by] = await toPage(page, b);
  const c = (await canvas(page).boundingBox())!;
  return [ax - c.x, ay - c.y, bx - c.x, by - c.y];
}

const RED: RGB = [255, 0, 0];

test('Import: an SVG picked in the file chooser becomes layers drawn where it puts them, one undoable edit', async ({
  page,
}) => {
  const doc = await docOf<Scene>(page);
  const layersBefore = doc.layers.length;
  const chooser = page.waitForEvent('filechooser');
  await button(page, 'Import').click();
  await (
    await chooser
  ).setFiles({
    name: 'drawing.svg',
    mimeType: 'image/svg+xml',
    buffer: Buffer.from(drawing(doc.width, doc.height)),
  });
  await expect(page.getByText('Imported drawing.svg: 2 layers, 2 strokes')).toBeVisible();
  await expect(page.getByText('1 × text: skipped')).toBeVisible();
  const after = await docOf<Scene>(page);
  expect(after.layers.map((l) => l.name)).toEqual([
    ...doc.layers.map((l) => l.name),
    'Box',
    'Wave',
  ]);
  const box = after.layers.at(-2)!.strokes[0];
  expect(box).toMatchObject({ closed: true, fill: '#ff0000', dynamic: true, anchors: [] });
  expect(box.points[0]).toEqual([100, 80]);

  // The box is painted inside its place, and nothing red outside it.
  await sceneShows(page);
  const inside = await boxOf(page, [110, 90], [290, 190]);
  const outside = await boxOf(page, [320, 80], [620, 280]);
  await expect
    .poll(async () => countNear(await pixelsOf(canvas(page)), RED, inside, 30))
    .toBeGreaterThan(0.8 * (inside[2] - inside[0]) * (inside[3] - inside[1]));
  expect(countNear(await pixelsOf(canvas(page)), RED, outside, 30)).toBe(0);

  // One edit: Undo takes the drawing away, layers and all.
  await button(page, 'Undo').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers.length).toBe(layersBefore);
  await sceneShows(page);
  await expect.poll(async () => countNear(await pixelsOf(canvas(page)), RED, inside, 30)).toBe(0);
});

test('an SVG dropped on the canvas is imported; a refused one says why and changes nothing', async ({
  page,
}) => {
  const doc = await docOf<Scene>(page);
  const drop = async (name: string, text: string) => {
    const data = await page.evaluateHandle(
      ([n, t]) => {
        const dt = new DataTransfer();
        dt.items.add(new File([t], n, { type: 'image/svg+xml' }));
        return dt;
      },
      [name, text] as const,
    );
    await canvas(page).dispatchEvent('dragover', { dataTransfer: data });
    await canvas(page).dispatchEvent('drop', { dataTransfer: data });
  };
  await drop('bomb.svg', '<!DOCTYPE svg [<!ENTITY a "aaaa">]><svg>&a;</svg>');
  await expect(page.getByText('Could not import bomb.svg')).toBeVisible();
  await expect(page.getByText(/declares entities/)).toBeVisible();
  expect((await docOf<Scene>(page)).layers).toEqual(doc.layers);

  await drop('drawing.svg', drawing(doc.width, doc.height));
  await expect(page.getByText('Imported drawing.svg: 2 layers, 2 strokes')).toBeVisible();
  expect((await docOf<Scene>(page)).layers).toHaveLength(doc.layers.length + 2);
});

test('Export → SVG frame downloads the frame on the canvas as vector paths, which import back to the same strokes', async ({
  page,
}) => {
  const doc = await docOf<Scene>(page);
  // The smoke example's layer, cleared: one line drawn to have something to export.
  await button(page, 'Draw').click();
  const [ax, ay] = await toPage(page, [200, 300]);
  const [bx, by] = await toPage(page, [500, 320]);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  for (let i = 1; i <= 20; i++)
    await page.mouse.move(ax + ((bx - ax) * i) / 20, ay + ((by - ay) * i) / 20);
  await page.mouse.up();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  await button(page, 'Export').click();
  const dialog = page.getByRole('dialog');
  await dialog.getByRole('radio', { name: 'SVG frame', exact: true }).check();
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Export SVG' }).click();
  const file = await download;
  expect(file.suggestedFilename()).toMatch(/-frame-\d{4}\.svg$/);
  const svg = readFileSync(await file.path(), 'utf8');
  const back = importSvg(svg);
  expect([back.scene.width, back.scene.height]).toEqual([doc.width, doc.height]);
  expect(back.scene.layers.map((l) => l.name)).toEqual([doc.layers[0].name]);
  const line = (await docOf<Scene>(page)).layers[0].strokes[0];
  expect(back.scene.layers[0].strokes).toHaveLength(1);
  expect(back.scene.layers[0].strokes[0]).toMatchObject({ color: line.color, width: line.width });
});
