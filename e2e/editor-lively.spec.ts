import { expect, test, type Page } from '@playwright/test';
import { LIVELINESS_OPTIONS, measureLiveliness, missedLiveliness } from '../bench/liveliness.ts';
import { loadScene, type Scene } from '../src/core/index.ts';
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
 * Issue 22, item 4: a newcomer's first flag flaps. Each test makes a scene with the
 * pointer as the README's walk-through says, touching no slider (Draw → Fill for the
 * flag → Anchor → Material → one Wind brush → Play), then measures the document the
 * editor made over seconds 10–30 of its animation with issue 22's yardstick
 * (bench/liveliness.ts, the same engine the editor's worker runs), and checks that the
 * editor plays it: its strokes move from frame to frame.
 */

test.use({ trace: { mode: 'retain-on-failure', snapshots: false, screenshots: false } });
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

/** The first layer's stroke positions as the editor's simulation has them, with the frame. */
async function shown(page: Page): Promise<{ frame: number; xy: number[] }> {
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
    return {
      frame: f.frame,
      xy: f.layers[0].strokes.flatMap((s) => Array.from(s.xy.subarray(0, s.count * 2))),
    };
  });
}

/** Picks the material, draws one Wind brush along `path`, and plays. */
async function windAndPlay(page: Page, material: string, path: XY[]): Promise<Scene> {
  await button(page, 'Energy brush').click();
  await page.getByRole('combobox', { name: 'Material' }).selectOption({ label: material });
  await button(page, 'Wind').click();
  await drag(page, path);
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].brushes.length).toBe(1);
  if (await button(page, 'Play').isVisible()) await button(page, 'Play').click();
  return docOf<Scene>(page);
}

/** The document's first layer over s 10–30: issue 22's misses (none expected). */
function misses(doc: Scene): Record<string, string> {
  const r = loadScene(doc);
  if (!r.ok) throw new Error('the editor’s document does not load');
  const live = measureLiveliness(r.scene, { ...LIVELINESS_OPTIONS, ink: false });
  expect(live.layers).toHaveLength(1);
  return missedLiveliness(live.layers[0]);
}

/** The editor plays it: between two frames a second apart, its strokes move by pixels. */
async function expectPlaying(page: Page): Promise<void> {
  await expect.poll(async () => (await shown(page)).frame, { timeout: 60_000 }).toBeGreaterThan(60);
  const a = await shown(page);
  await expect
    .poll(async () => (await shown(page)).frame, { timeout: 60_000 })
    .toBeGreaterThan(a.frame + 60);
  const b = await shown(page);
  const n = Math.min(a.xy.length, b.xy.length);
  let most = 0;
  for (let i = 0; i < n; i += 2)
    most = Math.max(most, Math.hypot(b.xy[i] - a.xy[i], b.xy[i + 1] - a.xy[i + 1]));
  expect(most).toBeGreaterThan(3);
}

test('a flag drawn as the README says flaps: Fill, Anchor its pole side, Cloth, one Wind', async ({
  page,
}) => {
  const [X, Y, W, H] = [400, 220, 300, 180];
  await button(page, 'Draw').click();
  await button(page, 'Fill').click();
  await drag(page, flagOutline([X, Y, W, H]));
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(1);
  await button(page, 'Anchor').click();
  await drag(page, line([X, Y - 4], [X, Y + H + 4], 24));
  await expect
    .poll(async () => (await docOf<Scene>(page)).layers[0].strokes[0].anchors.length)
    .toBeGreaterThan(0);
  const doc = await windAndPlay(
    page,
    'Cloth',
    line([X - 60, Y + H / 2], [X + W + 260, Y + H / 2], 24),
  );
  // No slider touched: the recipe's swing and fold, the new brush's gust.
  expect(doc.layers[0]).toMatchObject({ material: 'cloth', swing: 0.8, fold: 0.9 });
  expect(doc.layers[0].brushes[0].gust).toBe(0.5);
  // Fly edge swinging ≥ 15 % of its length, waves running out from the pole, rms ≥ 2.5 %.
  expect(misses(doc)).toEqual({});
  await expectPlaying(page);
});

test('hair drawn as the README says sways: strands, Anchor their roots, Strand, a Wind across', async ({
  page,
}) => {
  await button(page, 'Draw').click();
  for (let k = 0; k < 6; k++) {
    const x = 480 + k * 40;
    await drag(page, [
      ...line([x, 160], [x + 12, 320], 12),
      ...line([x + 12, 320], [x - 6, 480], 12).slice(1),
    ]);
  }
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(6);
  // One brush stroke across the roots anchors all six.
  await button(page, 'Anchor').click();
  await drag(page, line([460, 162], [700, 162], 30));
  await expect
    .poll(async () =>
      (await docOf<Scene>(page)).layers[0].strokes.every((s) => s.anchors.length > 0),
    )
    .toBe(true);
  const doc = await windAndPlay(page, 'Strand', line([380, 330], [820, 350], 24));
  expect(doc.layers[0]).toMatchObject({ material: 'strand', swing: 0.8 });
  // rms ≥ 2 %, every tip swinging ≥ 10 % of its strand, no loop or stub that stays.
  expect(misses(doc)).toEqual({});
  await expectPlaying(page);
});

test('water drawn as the README says flows: lines, Anchor their tops, Water, a Wind down it', async ({
  page,
}) => {
  await button(page, 'Draw').click();
  for (let k = 0; k < 5; k++) {
    const x = 600 + k * 12;
    await drag(page, line([x, 120], [x, 520], 24));
  }
  await expect.poll(async () => (await docOf<Scene>(page)).layers[0].strokes.length).toBe(5);
  await button(page, 'Anchor').click();
  await drag(page, line([590, 122], [660, 122], 12));
  await expect
    .poll(async () =>
      (await docOf<Scene>(page)).layers[0].strokes.every((s) => s.anchors.length > 0),
    )
    .toBe(true);
  const doc = await windAndPlay(page, 'Water', line([624, 80], [624, 600], 24));
  expect(doc.layers[0]).toMatchObject({ material: 'water', swing: 0.5 });
  // rms ≥ 1 %, ripples running downstream in most of the streams.
  expect(misses(doc)).toEqual({});
  await expectPlaying(page);
});
