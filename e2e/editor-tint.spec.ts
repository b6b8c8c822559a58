import { expect, test, type Page } from '@playwright/test';
import {
  button,
  canvas,
  countGreenish,
  countNear,
  dab,
  docOf,
  drag,
  line,
  pixelsOf,
  toPage,
  watchProblems,
  type RGB,
  type XY,
} from './support/canvasPage.ts';

/*
 * Particles that change colour (issue #6): set a brush's Colour change in the Energy
 * brush toolbar, paint it across a stroke, and the stroke takes the colour where the
 * particles pass; the designer saves a colour change with a particle and its preview
 * shows it. Checked on pixels and on the document.
 */

const INK = '#111111';
const INK_RGB: RGB = [0x11, 0x11, 0x11];
const GREEN = '#00b000';

interface Tint {
  stops: { at: number; color: string | null; opacity: number }[];
  amount: number;
  recovery: number;
}
interface Doc {
  particles: { id: string; tint: Tint | null }[];
  layers: { strokes: { anchors: number[][] }[]; brushes: { id: string; tint: Tint | null }[] }[];
}

// Drawing, constraining and painting take many pointer moves: more than the default 30 s
// on a busy two-core machine.
test.setTimeout(90_000);

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

/** The canvas rectangle (canvas-relative page px) of a scene rectangle. */
async function rect(page: Page, a: XY, b: XY): Promise<[number, number, number, number]> {
  const box = await canvas(page).boundingBox();
  const [x0, y0] = await toPage(page, a);
  const [x1, y1] = await toPage(page, b);
  return [x0 - box!.x, y0 - box!.y, x1 - box!.x, y1 - box!.y];
}

test('a brush with Colour change turns the stroke it crosses green there; undo of the change', async ({
  page,
}) => {
  await button(page, 'Clear layer').click();
  await button(page, 'Draw').click();
  await page.getByLabel('Colour', { exact: true }).fill(INK);
  await drag(page, line([200, 320], [600, 320], 40));
  await button(page, 'Anchor').click();
  await drag(page, dab([200, 320]));
  await drag(page, dab([600, 320]));
  await expect
    .poll(async () => (await docOf<Doc>(page)).layers[0].strokes[0].anchors)
    .toHaveLength(2);

  // New brushes' colour change: on, one green stop.
  await button(page, 'Energy brush').click();
  await button(page, 'Smoke').click();
  await button(page, 'Colour change').click();
  const panel = page.getByRole('dialog', { name: 'Colour change' });
  await panel.getByRole('checkbox', { name: 'Change colour' }).check();
  await panel.getByRole('button', { name: 'Remove stop 3' }).click();
  await panel.getByRole('button', { name: 'Remove stop 2' }).click();
  await panel.getByLabel('Stop 1 colour').fill(GREEN);
  await page.keyboard.press('Escape');
  await expect(panel).toBeHidden();

  await drag(page, line([400, 560], [400, 80], 20));
  let doc = await docOf<Doc>(page);
  const brush = doc.layers[0].brushes[0];
  expect(brush.tint).toEqual({
    stops: [{ at: 0, color: GREEN, opacity: 1 }],
    amount: 0.25,
    recovery: 0.02,
  });

  // Where the particles pass, the line turns green; 130 px away it is still ink.
  await button(page, 'Draw').click();
  const middle = await rect(page, [340, 120], [460, 520]);
  await expect
    .poll(async () => countGreenish(await pixelsOf(canvas(page)), middle), {
      timeout: 15_000,
    })
    .toBeGreaterThan(40);
  const shot = await pixelsOf(canvas(page), '.tmp/canvas/tint-green.png');
  // From the anchor's mark (red) to 130 px short of the brush: at the editor's fitted
  // zoom (82 % since the timeline took its strip) the line there is some 60 px of ink.
  const left = await rect(page, [195, 300], [270, 340]);
  expect(countNear(shot, INK_RGB, left, 50)).toBeGreaterThan(30);
  expect(countGreenish(shot, left)).toBe(0);

  // The selected brush's colour change off is one undoable edit.
  await button(page, 'Energy brush').click();
  await button(page, 'Colour change').click();
  await panel.getByRole('checkbox', { name: 'Change colour' }).uncheck();
  doc = await docOf<Doc>(page);
  expect(doc.layers[0].brushes[0].tint).toBeNull();
  await page.keyboard.press('Escape');
  await button(page, 'Undo').click();
  doc = await docOf<Doc>(page);
  expect(doc.layers[0].brushes[0].tint?.stops[0].color).toBe(GREEN);
});

test('the designer saves a colour change with the particle, and its preview shows it', async ({
  page,
}) => {
  await button(page, 'Flow particle design').click();
  const group = page.getByRole('group', { name: 'Colour change' });
  await group.getByRole('checkbox', { name: 'Change colour' }).check();
  await group.getByRole('button', { name: 'Remove stop 3' }).click();
  await group.getByRole('button', { name: 'Remove stop 2' }).click();
  await group.getByLabel('Stop 1 colour').fill(GREEN);
  await button(page, 'Save particle').click();
  const doc = await docOf<Doc>(page);
  const saved = doc.particles.at(-1)!;
  expect(saved.tint?.stops).toEqual([{ at: 0, color: GREEN, opacity: 1 }]);

  // The preview's test stroke (slate) turns green where the particle crosses it.
  const preview = page.getByRole('img', { name: /Particle preview/ });
  await expect
    .poll(async () => countGreenish(await pixelsOf(preview)), {
      timeout: 15_000,
    })
    .toBeGreaterThan(10);
  await pixelsOf(preview, '.tmp/canvas/tint-preview.png');
});
