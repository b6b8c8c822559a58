import { readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { watchProblems } from './support/canvasPage.ts';

/*
 * Issue 15: a scene over a soft limit loads with a warning naming what makes it heavy.
 * In the player element it plays regardless, with a one-line notice over the top of
 * the picture that a press dismisses, and the warnings in `warnings` and in the `load`
 * event; the notice keeps clear of the controls and never pauses playback.
 */
const WATER = readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8');
const SMOKE = readFileSync(new URL('../examples/smoke.json', import.meta.url), 'utf8');

/**
 * The water example plus three stopped layers of 1,000 brushes each (about 93,000
 * live particles by the cost model, over its soft bound of 0.1 s a step): heavy on
 * paper, but stopped layers cost the page nothing to step, so the test does not wait
 * on a slow simulation.
 */
function heavyWater(): string {
  const doc = JSON.parse(WATER);
  for (let l = 0; l < 3; l++) {
    doc.layers.push({
      id: `heavy${l}`,
      running: false,
      strokes: [],
      brushes: Array.from({ length: 1000 }, (_, b) => ({
        id: `h${l}_${b}`,
        particle: 'smoke',
        path: [
          [0, 50 + (b % 500)],
          [800, 50 + (b % 500)],
        ],
        speed: 800 / 30,
        interval: 1,
      })),
    });
  }
  return JSON.stringify(doc);
}

type PlayerApi = HTMLElement & {
  frame: number;
  playing: boolean;
  load(doc: unknown): boolean;
  warnings: { path: string; message: string }[];
  __loads: { path: string; message: string }[][];
};

let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = watchProblems(page, /404/);
  const heavy = heavyWater();
  await page.route('**/scenes/heavy.json', (route) =>
    route.fulfill({ body: heavy, contentType: 'application/json' }),
  );
  await page.route('**/scenes/smoke.json', (route) =>
    route.fulfill({ body: SMOKE, contentType: 'application/json' }),
  );
  await page.goto('/demo.html');
  await page.waitForFunction(() => customElements.get('energy-brushes-player') !== undefined);
  await page.evaluate(() => document.body.replaceChildren());
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

async function addPlayer(page: Page, src: string, width: number): Promise<Locator> {
  await page.evaluate(
    ([src, width]) => {
      const el = document.createElement('energy-brushes-player');
      el.style.width = `${width}px`;
      const loads: unknown[] = [];
      el.addEventListener('load', (e) => loads.push((e as CustomEvent).detail.warnings));
      (el as unknown as { __loads: unknown[] }).__loads = loads;
      for (const a of ['autoplay', 'loop', 'controls']) el.setAttribute(a, '');
      el.setAttribute('src', src);
      document.body.append(el);
    },
    [src, width] as const,
  );
  return page.locator('energy-brushes-player').last();
}

const frameOf = (el: Locator) => el.evaluate((e) => (e as PlayerApi).frame);

test('a heavy scene plays with a small notice naming what makes it heavy', async ({ page }) => {
  const el = await addPlayer(page, '/scenes/heavy.json', 480);
  const notice = el.getByRole('status', { name: 'Load warning' });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('⚠ The scene is heavy: about 448 samples');
  await expect(notice).toContainText('live flow particles');
  // The same warnings, whole, in the API and in the load event.
  const api = await el.evaluate((e) => ({
    warnings: (e as PlayerApi).warnings.map((w) => w.path),
    loads: (e as PlayerApi).__loads.map((w) => w.length),
    title: e.shadowRoot!.querySelector('.notice')!.getAttribute('title'),
  }));
  expect(api.warnings).toEqual(['layers[1]']);
  expect(api.loads).toEqual([1]);
  expect(api.title).toMatch(
    /^layers\[1\]: the scene is heavy: .*its brushes’ live flow particles$/,
  );

  // It plays regardless.
  const f0 = await frameOf(el);
  await expect.poll(() => frameOf(el), { timeout: 15_000 }).toBeGreaterThan(f0 + 10);

  // One line at the top, clear of the controls, within the element.
  await el.hover();
  const boxes = await el.evaluate((e) => {
    const r = (q: string) => e.shadowRoot!.querySelector(q)!.getBoundingClientRect().toJSON();
    return {
      host: e.getBoundingClientRect().toJSON(),
      notice: r('.notice'),
      controls: r('.controls'),
    };
  });
  expect(boxes.notice.height).toBeLessThanOrEqual(30);
  expect(boxes.notice.top).toBeGreaterThanOrEqual(boxes.host.top);
  expect(boxes.notice.right).toBeLessThanOrEqual(boxes.host.right + 0.5);
  expect(boxes.notice.bottom).toBeLessThan(boxes.controls.top);

  // Dismissed with a press; playback goes on.
  await el.getByRole('button', { name: 'Dismiss warning' }).click();
  await expect(notice).toBeHidden();
  const f1 = await frameOf(el);
  await expect.poll(() => frameOf(el), { timeout: 15_000 }).toBeGreaterThan(f1 + 10);
  expect(await el.evaluate((e) => (e as PlayerApi).playing)).toBe(true);
});

test('at 200 px wide the notice stays one line inside the element', async ({ page }) => {
  const el = await addPlayer(page, '/scenes/heavy.json', 200);
  const notice = el.getByRole('status', { name: 'Load warning' });
  await expect(notice).toContainText('The scene is heavy');
  const box = await notice.evaluate((n) => ({
    notice: n.getBoundingClientRect().toJSON(),
    host: (n.getRootNode() as ShadowRoot).host.getBoundingClientRect().toJSON(),
  }));
  expect(box.notice.height).toBeLessThanOrEqual(30);
  expect(box.notice.right).toBeLessThanOrEqual(box.host.right + 0.5);
  expect(box.notice.left).toBeGreaterThanOrEqual(box.host.left - 0.5);
});

test('a scene without warnings shows none; loading one clears an old notice', async ({ page }) => {
  const el = await addPlayer(page, '/scenes/smoke.json', 480);
  await expect.poll(() => frameOf(el), { timeout: 15_000 }).toBeGreaterThan(5);
  await expect(el.getByRole('status', { name: 'Load warning' })).toBeHidden();
  expect(await el.evaluate((e) => (e as PlayerApi).warnings.length)).toBe(0);

  const heavy = await addPlayer(page, '/scenes/heavy.json', 480);
  await expect(heavy.getByRole('status', { name: 'Load warning' })).toBeVisible();
  await heavy.evaluate((e, smoke) => (e as PlayerApi).load(JSON.parse(smoke)), SMOKE);
  await expect(heavy.getByRole('status', { name: 'Load warning' })).toBeHidden();
  expect(await heavy.evaluate((e) => (e as PlayerApi).warnings.length)).toBe(0);
});
