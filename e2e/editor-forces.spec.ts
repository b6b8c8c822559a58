import { expect, test, type Page } from '@playwright/test';
import {
  button,
  canvas,
  drag,
  line,
  toPage,
  watchProblems,
  type XY,
} from './support/canvasPage.ts';

/*
 * Static forces in the Energy brush tool, as a person places them with the mouse:
 * gravity makes an anchored strand hang; an attractor is placed, tuned, moved by its
 * handle and deleted by dragging it off the canvas. Checked on the document and on
 * the positions the simulation reports, never only that a click worked.
 */

interface DocForce {
  id: string;
  kind: string;
  strength: number;
  direction: XY;
  path: XY[];
  size: number;
}
interface DocLayer {
  strokes: { id: string }[];
  forces: DocForce[];
  elasticity?: number;
}

async function layers(page: Page): Promise<DocLayer[]> {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: { layers: unknown } } } })
      .__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc.layers)) as DocLayer[];
  });
}

/** The first stroke's samples as the simulation has them now. */
async function samples(page: Page): Promise<XY[]> {
  return page.evaluate(async () => {
    const sim = (
      window as unknown as {
        __ebSim: {
          snapshot(): Promise<{ layers: { strokes: { xy: Float64Array; count: number }[] }[] }>;
        };
      }
    ).__ebSim;
    const s = (await sim.snapshot()).layers[0].strokes[0];
    return Array.from({ length: s.count }, (_, i): [number, number] => [
      s.xy[2 * i],
      s.xy[2 * i + 1],
    ]);
  });
}

// Long gestures on a shared, busy machine.
test.setTimeout(90_000);

let problems: string[] = [];
test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await layers(page))[0].strokes.length).toBe(0);
});
test.afterEach(() => expect(problems).toEqual([]));

test('Gravity: a click adds it to the layer, and a strand anchored at its left end hangs down', async ({
  page,
}) => {
  await button(page, 'Draw').click();
  await drag(page, line([200, 200], [400, 200], 20));
  await button(page, 'Anchor').click();
  await drag(page, [
    [192, 194],
    [208, 197],
    [192, 203],
    [208, 206],
  ]);
  await button(page, 'Energy brush').click();
  // No elastic pull: it would hold the strand toward its drawn, level shape (a spring
  // against gravity's 1 px a frame balances at 50 px of sag).
  const elasticity = page.getByRole('slider', { name: 'Elasticity', exact: true });
  await elasticity.focus();
  await elasticity.press('Home');
  await expect.poll(async () => (await layers(page))[0].elasticity).toBe(0);
  await button(page, 'Gravity').click();
  await drag(page, [[600, 100]]);
  const [layer] = await layers(page);
  expect(layer.forces).toEqual([
    expect.objectContaining({ kind: 'gravity', direction: [0, 1], strength: 10 }),
  ]);
  // The free end falls below the anchored one and swings in to hang under it, which
  // takes a few hundred frames (its sideways pull fades as it comes under the anchor).
  await expect
    .poll(
      async () => {
        const s = await samples(page);
        const [x0, y0] = s[0];
        const [x1, y1] = s[s.length - 1];
        return y1 - y0 > 150 && Math.abs(x1 - x0) < 40 && Math.abs(x0 - 200) < 2;
      },
      { timeout: 60_000 },
    )
    .toBe(true);
  // Undo takes the force away.
  await button(page, 'Undo').click();
  expect((await layers(page))[0].forces).toEqual([]);
});

test('Attractor: placed by a click, its reach set by a slider, moved by its handle, dragged off to delete', async ({
  page,
}) => {
  await button(page, 'Energy brush').click();
  await button(page, 'Attractor').click();
  await drag(page, [[400, 300]]);
  let [f] = (await layers(page))[0].forces;
  expect(f).toMatchObject({ kind: 'attractor', path: [[400, 300]], size: 100 });
  await expect(page.getByText('Selected force · Attractor')).toBeVisible();
  const reach = page.getByRole('slider', { name: 'Reach' });
  await reach.focus();
  for (let i = 0; i < 5; i++) await reach.press('ArrowRight');
  [f] = (await layers(page))[0].forces;
  expect(f.size).toBe(105);
  // Back to brushes: the force's handle still takes it.
  await button(page, 'Smoke').click();
  await drag(page, line([400, 300], [450, 320], 5));
  [f] = (await layers(page))[0].forces;
  expect(f.path[0][0]).toBeCloseTo(450, 0);
  expect(f.path[0][1]).toBeCloseTo(320, 0);
  expect((await layers(page))[0]).toMatchObject({ forces: [f] });
  // Dragged off the canvas: deleted, one undo brings it back where it was.
  const box = (await canvas(page).boundingBox())!;
  const [hx, hy] = await toPage(page, [450, 320]);
  await page.mouse.move(hx, hy);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + 10, { steps: 4 });
  await page.mouse.move(box.x + box.width / 2, box.y - 40, { steps: 4 });
  await page.mouse.up();
  expect((await layers(page))[0].forces).toEqual([]);
  await button(page, 'Undo').click();
  expect((await layers(page))[0].forces[0].path[0][0]).toBeCloseTo(450, 0);
});

test('selecting a brush or a force leaves the canvas where it is (no toolbar reflow mid-drag)', async ({
  page,
}) => {
  await button(page, 'Energy brush').click();
  const before = await canvas(page).boundingBox();
  await button(page, 'Smoke').click();
  await drag(page, line([300, 520], [300, 200], 10));
  expect(await canvas(page).boundingBox()).toEqual(before);
  await button(page, 'Attractor').click();
  await drag(page, [[500, 300]]);
  await expect(page.getByText('Selected force · Attractor')).toBeVisible();
  expect(await canvas(page).boundingBox()).toEqual(before);
});
