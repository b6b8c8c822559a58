import { expect, test, type Page } from '@playwright/test';
import type { Scene } from '../src/core/index.ts';
import {
  button,
  docOf,
  drag,
  line,
  pixelsOf,
  watchProblems,
  type Pixels,
  type XY,
} from './support/canvasPage.ts';

/*
 * More of what a newcomer tripped on in the editor's first hour (issue 12, items 4,
 * 7 and 10), done with the mouse and the keyboard: export defaults that suit the
 * scene, a designer that speaks plainly, and bars that keep the canvas still.
 */

/** Screenshots for a person to look at (git-ignored). */
const SHOTS = '.tmp/newcomer';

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

async function openExport(page: Page) {
  await page.getByRole('button', { name: 'Export', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Export' });
  await expect(dialog).toBeVisible();
  return dialog;
}

test('Export of a scene that moves: a seamless loop, no warning; the summary follows Duration as it is typed', async ({
  page,
}) => {
  // The example (smoke) keeps moving: a seamless loop, and no warning.
  const dialog = await openExport(page);
  await expect(dialog).toHaveAttribute('data-motion', 'moving');
  const loop = dialog.getByRole('checkbox', { name: 'Seamless loop' });
  await expect(loop).toBeChecked();
  await expect(dialog.locator('.export-warning')).toHaveCount(0);

  // Typing a duration (no Enter, no blur): the summary and the loop's periods follow.
  // smoke's period is 240 frames (4 s): 9 s rounds up to 3 periods, 12 s.
  await dialog.getByLabel('Frame rate').selectOption({ label: '30 fps' });
  const summary = dialog.locator('.export-summary');
  const duration = dialog.getByRole('spinbutton', { name: 'Duration' });
  await duration.click();
  await duration.press('Control+A');
  await duration.pressSequentially('9');
  await expect(summary).toHaveText(/^360 frames · .* · 30 fps · 12\.00 s$/);
  await expect(dialog.getByText(/3 periods of 4 s/)).toBeVisible();
  await loop.uncheck();
  await duration.pressSequentially('.5');
  await expect(summary).toHaveText(/^285 frames · .* · 30 fps · 9\.50 s$/);
  await expect(duration).toBeFocused();
});

test('Export of a scene that is still: no seamless loop forced on it, and a warning that it barely moves', async ({
  page,
}) => {
  // A new scene with one stroke and no brush: nothing moves.
  await button(page, 'New').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(0);
  await button(page, 'Draw').click();
  await drag(page, line([300, 360], [900, 360], 24));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  const dialog = await openExport(page);
  await expect(dialog).toHaveAttribute('data-motion', 'still');
  // Seamless loop is not forced on it, and the dialog says the clip would be a still.
  const loop = dialog.getByRole('checkbox', { name: 'Seamless loop' });
  await expect(loop).not.toBeChecked();
  const warning = dialog.getByRole('status').filter({ hasText: 'barely moves' });
  await expect(warning).toContainText('still picture');
  await dialog.screenshot({ path: `${SHOTS}/export-still.png` });
  // Asked for anyway, the loop is as still, and the warning stays.
  await loop.check();
  await expect(dialog.getByText(/after a warm-up/)).toBeVisible();
  await expect(dialog).toHaveAttribute('data-motion', 'still');
  await expect(warning).toBeVisible();
});

/** Faint particle colour (magenta #c026d3 over white): red and blue well above green, but light. */
function countFaintMagenta(p: Pixels, [x0, y0, x1, y1]: [number, number, number, number]): number {
  let n = 0;
  for (let y = Math.max(0, Math.floor(y0)); y < Math.min(p.height, y1); y++)
    for (let x = Math.max(0, Math.floor(x0)); x < Math.min(p.width, x1); x++) {
      const i = 4 * (y * p.width + x);
      const [r, g, b] = [p.data[i], p.data[i + 1], p.data[i + 2]];
      if (g > 150 && r - g > 15 && b - g > 15) n++;
    }
  return n;
}

test('the particle designer says in plain words what letting go did, and shows the sketch faintly under the arrows', async ({
  page,
}) => {
  await button(page, 'Flow particle design').click();
  await button(page, 'New particle').click();
  const field = page.getByRole('application', { name: 'Velocity field canvas' });
  const note = page.getByLabel('What letting go did');
  await expect(note).toContainText('Nothing sketched yet');

  // One upward stroke on the left of the disk (local x = −0.5; +y is travel, up on screen).
  const box = (await field.boundingBox())!;
  const r = (box.width / 2) * 0.88;
  const at = ([x, y]: XY): XY => [box.x + box.width / 2 + x * r, box.y + box.height / 2 - y * r];
  const stroke = line([-0.5, -0.6], [-0.5, 0.6], 12).map(at);
  await page.mouse.move(...stroke[0]);
  await page.mouse.down();
  for (const p of stroke.slice(1)) await page.mouse.move(...p);
  await page.mouse.up();

  // Plain words, no figures; the figures are in the tooltip.
  await expect(note).toContainText('Smoothed when you let go');
  await expect(note).toContainText('squeeze strokes together or pull them apart');
  await expect(note).not.toContainText(/\d/);
  await expect(note).toHaveAttribute(
    'title',
    /Divergence of the sketch [\d.]+, after smoothing .* % left/,
  );
  await expect(page.getByText('Divergence, sketch')).toHaveCount(0);

  // The stroke shows faintly along where it was drawn, and nowhere on the other side.
  const cx = box.width / 2;
  const cy = box.height / 2;
  const band = (x: number): [number, number, number, number] => [
    cx + x * r - 8,
    cy - 0.5 * r,
    cx + x * r + 8,
    cy + 0.5 * r,
  ];
  await expect
    .poll(async () => countFaintMagenta(await pixelsOf(field), band(-0.5)))
    .toBeGreaterThan(0.3 * 16 * r);
  const shot = await pixelsOf(field, `${SHOTS}/designer-sketch-under-arrows.png`);
  expect(countFaintMagenta(shot, band(0.5))).toBe(0);
  await page.locator('.designer-field').screenshot({ path: `${SHOTS}/designer-plain-words.png` });
});

test('the tool bar is one height at every window width from 1024 px, for every tool: the canvas never moves', async ({
  page,
}) => {
  const WIDTHS = [1024, 1100, 1160, 1280, 1600];
  const seen: string[] = [];
  for (const tool of ['Draw', 'Energy brush', 'Motion']) {
    await button(page, tool).click();
    const bar = page.getByRole('toolbar', { name: `${tool} options` });
    for (const width of WIDTHS) {
      await page.setViewportSize({ width, height: 800 });
      // The layout after the resize: the page's width is the window's.
      await expect
        .poll(() => page.evaluate(() => document.documentElement.clientWidth))
        .toBe(width);
      const m = await bar.evaluate((el) => {
        const body = el.querySelector('.context-body')!;
        const hint = el.querySelector('.draw-hint');
        const box = el.getBoundingClientRect();
        const stage = document.querySelector('.stage')!.getBoundingClientRect();
        return {
          height: Math.round(box.height),
          stageTop: Math.round(stage.top),
          // Controls cut off at the right (the bar would have to scroll to show them).
          hidden: body.scrollWidth - body.clientWidth,
          // Empty space between the help line and the bar's bottom edge.
          band: hint ? Math.round(box.bottom - hint.getBoundingClientRect().bottom) : 0,
        };
      });
      seen.push(`${tool} ${width}: ${JSON.stringify(m)}`);
      expect(m.hidden, `${tool} at ${width} px`).toBeLessThanOrEqual(0);
      expect(m.band, `${tool} at ${width} px`).toBeLessThan(24);
      if (width === 1024)
        await bar.screenshot({ path: `${SHOTS}/bar-${tool.split(' ')[0]}-1024.png` });
    }
  }
  // One bar height and one canvas top, whatever the tool and the width.
  const heights = new Set(seen.map((s) => /"height":(\d+)/.exec(s)![1]));
  const tops = new Set(seen.map((s) => /"stageTop":(\d+)/.exec(s)![1]));
  expect([...heights], seen.join('\n')).toHaveLength(1);
  expect([...tops], seen.join('\n')).toHaveLength(1);
});
