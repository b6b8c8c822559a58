import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { IMAGE_BOMBS } from '../test/support/hostileCorpus.ts';

/*
 * Issue 15 items 1, 4, 8 and 9 in the browser: image bombs (small files whose headers
 * claim huge images) through the editor's Open and the player's `src` leave the page
 * alive and say why; a far-off stroke warns on Open; the player's error box wraps a
 * long URL instead of overflowing it.
 */
const WATER = readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8');

/** The water example with its stroke 0 textured by `image`. */
function withTexture(image: string): string {
  const doc = JSON.parse(WATER);
  doc.layers[0].strokes[0].texture = { image, x: 0, y: 0, width: 256, height: 256 };
  return JSON.stringify(doc);
}

function watch(page: Page): string[] {
  const problems: string[] = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('crash', () => problems.push('the page crashed'));
  return problems;
}

/** The page still runs script and paints: not crashed, not hung. */
async function alive(page: Page): Promise<void> {
  expect(await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r(1 + 1))))).toBe(
    2,
  );
}

async function openFile(page: Page, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent('filechooser'),
    page.getByRole('button', { name: 'Open', exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

test('the editor’s Open refuses each image bomb, says why, and keeps the work', async ({
  page,
}) => {
  const problems = watch(page);
  await page.goto('/');
  await page.waitForFunction(
    () => 'getState' in ((window as { __ebStore?: object }).__ebStore ?? {}),
  );
  const docNow = () =>
    page.evaluate(() =>
      JSON.stringify(
        (window as unknown as { __ebStore: { getState(): { doc: unknown } } }).__ebStore.getState()
          .doc,
      ),
    );
  const before = await docNow();
  for (const [i, [name, image]] of IMAGE_BOMBS.entries()) {
    const file = `bomb${i}.json`;
    await openFile(page, file, withTexture(image()));
    const alert = page.getByRole('alert').filter({ hasText: `Could not open ${file}` });
    await expect(alert, name).toBeVisible();
    await expect(alert, name).toContainText('layers[0].strokes[0].texture.image');
    await expect(alert, name).toContainText('Mpx');
    await alive(page);
    expect(await docNow(), name).toBe(before);
  }
  expect(problems).toEqual([]);
});

test('Open warns of a stroke far outside the canvas, naming it', async ({ page }) => {
  const problems = watch(page);
  await page.goto('/');
  await page.waitForFunction(
    () => 'getState' in ((window as { __ebStore?: object }).__ebStore ?? {}),
  );
  const doc = JSON.parse(WATER);
  doc.layers[0].strokes[3].points[5][1] *= 1000;
  await openFile(page, 'typo.json', JSON.stringify(doc));
  const notice = page.getByRole('status').filter({ hasText: 'Opened typo.json' });
  await expect(notice).toContainText('stroke "water3" reaches');
  expect(problems).toEqual([]);
});

test.describe('the player element', () => {
  test.beforeEach(async ({ page }) => {
    await page.goto('/demo.html');
    await page.waitForFunction(() => customElements.get('energy-brushes-player') !== undefined);
    await page.evaluate(() => document.body.replaceChildren());
  });

  test('a src holding an image bomb is refused, the page lives and says why', async ({ page }) => {
    const problems = watch(page);
    for (const [i, [name, image]] of IMAGE_BOMBS.entries()) {
      const body = withTexture(image());
      await page.route(`**/bombs/${i}.json`, (route) =>
        route.fulfill({ body, contentType: 'application/json' }),
      );
      await page.evaluate((i) => {
        const el = document.createElement('energy-brushes-player');
        el.setAttribute('src', `/bombs/${i}.json`);
        el.setAttribute('autoplay', '');
        el.style.width = '320px';
        document.body.append(el);
      }, i);
      const alert = page.locator('energy-brushes-player').last().getByRole('alert');
      await expect(alert, name).toContainText('layers[0].strokes[0].texture.image');
      await expect(alert, name).toContainText('Mpx');
      await alive(page);
    }
    expect(problems).toEqual([]);
  });

  test('the error box wraps a long URL at 200 px wide instead of overflowing', async ({ page }) => {
    const long = `/scenes/${'a-very-long-folder-name/'.repeat(6)}missing-scene-file.json`;
    await page.route(`**${long}`, (route) => route.fulfill({ status: 404, body: 'Not Found' }));
    await page.evaluate((src) => {
      const el = document.createElement('energy-brushes-player');
      el.setAttribute('src', src);
      el.style.width = '200px';
      document.body.append(el);
    }, long);
    const el = page.locator('energy-brushes-player');
    const alert = el.getByRole('alert');
    await expect(alert).toContainText('missing-scene-file.json');
    const box = await alert.evaluate((m) => ({
      scroll: m.scrollWidth,
      client: m.clientWidth,
      right: m.getBoundingClientRect().right,
      host: (m.getRootNode() as ShadowRoot).host.getBoundingClientRect().right,
    }));
    expect(box.scroll).toBeLessThanOrEqual(box.client);
    expect(box.right).toBeLessThanOrEqual(box.host + 0.5);
  });
});
