/**
 * Finding one's way round the canvas: the zoom controls in its corner and their keys,
 * and the list of keyboard shortcuts.
 */
import { expect, test, type Page } from '@playwright/test';
import { button, canvas, toPage, watchProblems, zoom, type XY } from './support/canvasPage.ts';

const readout = (page: Page) =>
  page.getByRole('toolbar', { name: 'Zoom' }).getByRole('button', { name: /^Zoom \d+ %/ });

/** The scene point under the middle of the canvas now. */
async function sceneAtMiddle(page: Page): Promise<{ scene: XY; middle: XY }> {
  const box = (await canvas(page).boundingBox())!;
  const middle: XY = [box.x + box.width / 2, box.y + box.height / 2];
  const [ox, oy] = await toPage(page, [0, 0]);
  const z = await zoom(page);
  return { scene: [(middle[0] - ox) / z, (middle[1] - oy) / z], middle };
}

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

test('Zoom in, Zoom out, 100 % and Fit, by the buttons and by the keys', async ({ page }) => {
  const fit = await zoom(page);
  await expect(readout(page)).toHaveText(`${Math.round(fit * 100)} %`);
  const { scene, middle } = await sceneAtMiddle(page);

  // Zoom in: √2 per press, around the middle of the canvas (the point there stays).
  await button(page, 'Zoom in').click();
  await expect.poll(() => zoom(page)).toBeCloseTo(fit * Math.SQRT2, 4);
  const [x, y] = await toPage(page, scene);
  expect(Math.abs(x - middle[0])).toBeLessThan(1);
  expect(Math.abs(y - middle[1])).toBeLessThan(1);
  await expect(readout(page)).toHaveText(`${Math.round(fit * Math.SQRT2 * 100)} %`);
  await button(page, 'Zoom out').click();
  await expect.poll(() => zoom(page)).toBeCloseTo(fit, 4);

  // The readout shows the scene at 100 %: one scene px per CSS px.
  await readout(page).click();
  await expect.poll(() => zoom(page)).toBeCloseTo(1, 6);
  await expect(readout(page)).toHaveText('100 %');
  // Fit: the whole scene again, as the editor opened.
  await button(page, 'Fit').click();
  await expect.poll(() => zoom(page)).toBeCloseTo(fit, 6);

  // The keys, with the canvas focused (a press on it), as after drawing.
  await canvas(page).click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('+');
  await page.keyboard.press('+');
  await expect.poll(() => zoom(page)).toBeCloseTo(fit * 2, 4);
  await page.keyboard.press('-');
  await expect.poll(() => zoom(page)).toBeCloseTo(fit * Math.SQRT2, 4);
  await page.keyboard.press('Shift+0');
  await expect.poll(() => zoom(page)).toBeCloseTo(1, 6);
  await page.keyboard.press('Shift+1');
  await expect.poll(() => zoom(page)).toBeCloseTo(fit, 6);
});

test('Keyboard shortcuts: the ? key and the button list them; Esc and Close close the list', async ({
  page,
}) => {
  const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(dialog).toHaveCount(0);
  await page.keyboard.press('?');
  await expect(dialog).toBeVisible();
  for (const group of ['Tools', 'Animation', 'View', 'Document']) {
    await expect(dialog.getByRole('region', { name: group })).toBeVisible();
  }
  await expect(dialog.getByRole('region', { name: 'View' })).toContainText('Shift+1');
  await expect(dialog.getByRole('region', { name: 'Animation' })).toContainText('Play / Pause');
  // While it is open the keys are the dialog's: the editor under it does not act on them.
  const before = await zoom(page);
  await page.keyboard.press('e');
  await page.keyboard.press('+');
  await page.keyboard.press('r');
  await expect(dialog).toBeVisible();
  await expect(button(page, 'Draw')).toHaveAttribute('aria-pressed', 'true');
  expect(await zoom(page)).toBe(before);
  // Nor does Ctrl+S save (or the browser's Save page open) under the list.
  let downloads = 0;
  page.on('download', () => downloads++);
  await page.keyboard.press('Control+s');
  await expect(dialog).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toHaveCount(0);
  await page.keyboard.press('e');
  await expect(button(page, 'Energy brush')).toHaveAttribute('aria-pressed', 'true');
  await button(page, 'Draw').click();
  await expect(dialog).toHaveCount(0);
  expect(downloads).toBe(0);

  await button(page, 'Keyboard shortcuts').click();
  await expect(dialog).toBeVisible();
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toHaveCount(0);

  // Typed into a text field, ? is a character, not the list.
  await button(page, 'Flow particle design').click();
  const name = page.getByRole('textbox', { name: 'Name' });
  await name.fill('Gust');
  await name.press('?');
  await expect(name).toHaveValue('Gust?');
  await expect(dialog).toHaveCount(0);
});
