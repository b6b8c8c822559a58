import { expect, test } from '@playwright/test';
import { flagFigures } from '../bench/rigidHold.ts';
import { loadScene, type Scene } from '../src/core/index.ts';
import {
  button,
  canvas,
  docOf,
  drag,
  flagOutline,
  line,
  pixelsOf,
  toPage,
  watchProblems,
  type XY,
} from './support/canvasPage.ts';

/*
 * Issue 23: rigidity painted with the pointer on a cloth holds where it is painted.
 * A flag drawn as the README says (Fill, Anchor its pole side, Cloth, one Wind), its
 * pole-side quarter brushed with Rigidity and the layer's Rigidity raised: the region
 * shows green inside, and over the animation it distorts less than half as much as
 * the same quarter with nothing painted, while the rest of the flag still moves.
 */

test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });
test.setTimeout(120_000);

let problems: string[] = [];
test.beforeEach(async ({ page }) => {
  problems = watchProblems(page);
  await page.goto('/');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(0);
});
test.afterEach(() => expect(problems).toEqual([]));

/** The flag of bench/rigidHold.ts (bench/qualityScenes.ts's FLAG), in scene px. */
const [X, Y, W, H] = [400, 220, 300, 180];

test('Rigidity brushed over a cloth’s pole-side quarter holds that quarter, and shows it', async ({
  page,
}) => {
  if (await button(page, 'Pause').isVisible()) await button(page, 'Pause').click();
  await button(page, 'Draw').click();
  await button(page, 'Fill').click();
  await drag(page, flagOutline([X, Y, W, H]));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  await button(page, 'Anchor').click();
  await drag(page, line([X, Y - 4], [X, Y + H + 4], 24));
  // Rigidity: along the top's first quarter, down the pole side, along the bottom's.
  const quarter = W / 4;
  await button(page, 'Rigidity').click();
  await drag(page, [
    ...line([X + quarter, Y], [X, Y], 8),
    ...line([X, Y], [X, Y + H], 16).slice(1),
    ...line([X, Y + H], [X + quarter, Y + H], 8).slice(1),
  ]);
  await expect
    .poll(async () => (await docOf<Scene>(page)).layers[0].strokes[0].rigid.length)
    .toBeGreaterThan(0);

  await button(page, 'Energy brush').click();
  await page.getByRole('combobox', { name: 'Material' }).selectOption({ label: 'Cloth' });
  // The Cloth recipe has no rigidity; the artist raises it for the painted part.
  await page.getByRole('slider', { name: 'Rigidity strength', exact: true }).fill('0.7');
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].rigidity).toBe(0.7);
  await button(page, 'Wind').click();
  await drag(page, line([X - 60, Y + H / 2], [X + W + 260, Y + H / 2], 24));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].brushes.length).toBe(1);

  // Shown: inside the painted quarter the fill is washed green, beyond it not.
  const box = (await canvas(page).boundingBox())!;
  const shot = await pixelsOf(canvas(page));
  const blue = async (p: XY) => {
    const [px, py] = await toPage(page, p);
    const i = (Math.round(py - box.y) * shot.width + Math.round(px - box.x)) * 4;
    return shot.data[i + 2];
  };
  const painted = await blue([X + 30, Y + H / 2]);
  const free = await blue([X + 220, Y + H / 2 + 30]);
  expect(free - painted).toBeGreaterThan(30);

  // Held: the quarter keeps its form under the wind, against the same flag unpainted.
  const doc = await docOf<Scene>(page);
  const r = loadScene(doc);
  expect(r.ok).toBe(true);
  if (!r.ok) return;
  const unpainted = structuredClone(r.scene);
  unpainted.layers[0].strokes[0].rigid = [];
  const held = flagFigures(r.scene, 300);
  const plain = flagFigures(unpainted, 300);
  expect(held.regionDistortion).toBeLessThan(plain.regionDistortion / 2);
  expect(held.freeMotion).toBeGreaterThan(plain.freeMotion / 2);
});
