import { expect, test, type Page } from '@playwright/test';
import type { Scene } from '../src/core/index.ts';
import {
  button,
  canvas,
  docOf,
  drag,
  flagOutline,
  line,
  watchProblems,
  type XY,
} from './support/canvasPage.ts';

/*
 * Issue 11: a newcomer makes a waving flag with the mouse, as the README tells them:
 * a filled shape, its pole side anchored, the Cloth material and one Wind brush
 * across it. The flag keeps its area and its fly end goes up and down, on and on.
 */

test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });
// Ten seconds of animation at the worker's pace on a shared, busy machine.
test.setTimeout(180_000);

let problems: string[] = [];
test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(0);
});
test.afterEach(() => expect(problems).toEqual([]));

interface Cloth {
  frame: number;
  /** The outline, [x, y] per sample. */
  outline: XY[];
}

/** The first stroke's outline as the simulation has it now, with its frame. */
async function cloth(page: Page): Promise<Cloth> {
  return page.evaluate(async () => {
    const sim = (
      window as unknown as {
        __ebSim: {
          snapshot(): Promise<{
            frame: number;
            layers: { strokes: { xy: Float64Array; count: number }[] }[];
          }>;
        };
      }
    ).__ebSim;
    const f = await sim.snapshot();
    const s = f.layers[0].strokes[0];
    return {
      frame: f.frame,
      outline: Array.from({ length: s.count }, (_, i): [number, number] => [
        s.xy[2 * i],
        s.xy[2 * i + 1],
      ]),
    };
  });
}

function area(p: XY[]): number {
  let a = 0;
  for (let i = 0; i < p.length; i++) {
    const [x0, y0] = p[i];
    const [x1, y1] = p[(i + 1) % p.length];
    a += x0 * y1 - x1 * y0;
  }
  return Math.abs(a) / 2;
}

/** The flag's corners, pole side first (the default canvas is 1280×720). */
const [X, Y, W, H] = [400, 220, 300, 180];

test('a filled shape anchored at its pole, Cloth and one Wind brush across it: a flag that waves and keeps its area', async ({
  page,
}) => {
  // Draw: a filled rectangle, drawn round from the top of the pole.
  await button(page, 'Draw').click();
  await button(page, 'Fill').click();
  await drag(page, flagOutline([X, Y, W, H]));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  expect((await docOf<Scene>(page)).layers[0].strokes[0]).toMatchObject({ closed: true });

  // Anchor: brush down the pole side.
  await button(page, 'Anchor').click();
  await drag(page, line([X, Y - 4], [X, Y + H + 4], 24));
  await expect
    .poll(async () => (await docOf<Scene>(page)).layers[0].strokes[0].anchors.length)
    .toBeGreaterThan(0);

  // Energy brush: the Cloth material, and one Wind brush from left of the pole past the fly end.
  await button(page, 'Energy brush').click();
  await page.getByRole('combobox', { name: 'Material' }).selectOption({ label: 'Cloth' });
  await button(page, 'Wind').click();
  await drag(page, line([X - 60, Y + H / 2], [X + W + 260, Y + H / 2], 24));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].brushes.length).toBe(1);
  const layer = (await docOf<Scene>(page)).layers[0];
  expect(layer).toMatchObject({ material: 'cloth' });

  if (await button(page, 'Play').isVisible()) await button(page, 'Play').click();
  const drawn = await cloth(page);
  const drawnArea = area(drawn.outline);
  expect(drawnArea).toBeGreaterThan(0.8 * W * H);
  // The fly end's middle: the outline sample nearest (X + W, Y + H / 2) as drawn.
  let fly = 0;
  drawn.outline.forEach(([x, y], i) => {
    const [bx, by] = drawn.outline[fly];
    if (Math.hypot(x - X - W, y - Y - H / 2) < Math.hypot(bx - X - W, by - Y - H / 2)) fly = i;
  });

  // After the first seconds, watch the fly end for four more: it goes up and down.
  await expect
    .poll(async () => (await cloth(page)).frame, { timeout: 120_000 })
    .toBeGreaterThan(300);
  const heights: number[] = [];
  const areas: number[] = [];
  const start = (await cloth(page)).frame;
  let last = start;
  await expect
    .poll(
      async () => {
        const c = await cloth(page);
        if (c.frame > last && c.outline.length === drawn.outline.length) {
          heights.push(c.outline[fly][1]);
          areas.push(area(c.outline));
          last = c.frame;
        }
        return last - start;
      },
      { timeout: 120_000, intervals: [50] },
    )
    .toBeGreaterThan(240);
  expect(heights.length).toBeGreaterThan(8);
  // A still flag moves its fly end by well under a pixel; this one waves by several.
  expect(Math.max(...heights) - Math.min(...heights)).toBeGreaterThan(5);
  for (const a of areas) {
    expect(a).toBeGreaterThan(0.85 * drawnArea);
    expect(a).toBeLessThan(1.15 * drawnArea);
  }
});
