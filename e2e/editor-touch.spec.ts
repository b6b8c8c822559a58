/**
 * A finger on a touch screen: one finger draws, two fingers pinch to zoom and pan
 * and draw nothing. Touches go in through the DevTools protocol, as a touch screen
 * sends them, so the page sees pointer events of type "touch".
 */
import { expect, test, type CDPSession, type Page } from '@playwright/test';
import {
  button,
  canvas,
  docOf,
  toPage,
  watchProblems,
  zoom,
  type XY,
} from './support/canvasPage.ts';

test.use({ hasTouch: true });

type Doc = { layers: { strokes: { points: number[][] }[] }[] };

const strokes = async (page: Page) => (await docOf<Doc>(page)).layers[0].strokes;

/** One touch event with these fingers down (id → page point). */
function touch(
  cdp: CDPSession,
  type: 'touchStart' | 'touchMove' | 'touchEnd',
  fingers: [number, XY][],
): Promise<unknown> {
  return cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: fingers.map(([id, [x, y]]) => ({ id, x, y, radiusX: 4, radiusY: 4, force: 0.5 })),
  });
}

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await strokes(page)).length).toBe(0);
  await button(page, 'Pause').click();
  await button(page, 'Draw').click();
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

test('one finger draws a stroke along its path', async ({ page }) => {
  const cdp = await page.context().newCDPSession(page);
  const from = await toPage(page, [200, 300]);
  await touch(cdp, 'touchStart', [[1, from]]);
  for (let i = 1; i <= 20; i++) {
    await touch(cdp, 'touchMove', [[1, [from[0] + 15 * i, from[1] + 3 * i]]]);
  }
  await touch(cdp, 'touchEnd', []);
  await expect.poll(async () => (await strokes(page)).length).toBe(1);
  const [stroke] = await strokes(page);
  const first = stroke.points[0];
  const last = stroke.points.at(-1)!;
  // From the scene point under the finger's start, about 300 page px to the right.
  expect(first[0]).toBeCloseTo(200, -1);
  expect(first[1]).toBeCloseTo(300, -1);
  const z = await zoom(page);
  expect((last[0] - first[0]) * z).toBeGreaterThan(250);
});

test('two fingers pinch: the zoom follows their spread, the scene follows them, nothing is drawn', async ({
  page,
}) => {
  const cdp = await page.context().newCDPSession(page);
  const z0 = await zoom(page);
  const centre = await toPage(page, [400, 300]);
  const [cx, cy] = centre;
  const at = (spread: number, dx = 0): [number, XY][] => [
    [1, [cx - spread / 2 + dx, cy]],
    [2, [cx + spread / 2 + dx, cy]],
  ];
  // The first finger lands a moment before the second, as real fingers do.
  await touch(cdp, 'touchStart', at(100).slice(0, 1));
  await touch(cdp, 'touchStart', at(100));
  for (let i = 1; i <= 10; i++) await touch(cdp, 'touchMove', at(100 + 10 * i, 4 * i));
  await touch(cdp, 'touchEnd', []);

  // Spread 100 → 200 px: twice the zoom; the scene point that was under their centre
  // moved with the centre (40 px right).
  await expect.poll(() => zoom(page)).toBeCloseTo(2 * z0, 2);
  const [qx, qy] = await toPage(page, [400, 300]);
  expect(qx - cx).toBeCloseTo(40, 0);
  expect(qy - cy).toBeCloseTo(0, 0);
  expect(await strokes(page)).toHaveLength(0);
  // And the view still draws: one finger after the pinch makes a stroke.
  await touch(cdp, 'touchStart', [[3, [cx, cy + 60]]]);
  for (let i = 1; i <= 10; i++) await touch(cdp, 'touchMove', [[3, [cx + 10 * i, cy + 60]]]);
  await touch(cdp, 'touchEnd', []);
  await expect.poll(async () => (await strokes(page)).length).toBe(1);
});
