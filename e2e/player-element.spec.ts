import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { expect, test, type Locator, type Page } from '@playwright/test';

/*
 * <energy-brushes-player> in a page of its own making: the demo page defines the
 * element; each test empties the page and puts in the element it needs. Pixels are
 * read from the element's canvas (its backing store, without the controls over it).
 */

const SMOKE = readFileSync(new URL('../examples/smoke.json', import.meta.url), 'utf8');
const FLAG = readFileSync(new URL('../examples/flag.json', import.meta.url), 'utf8');
const SCENE_URL = '/test-scenes/smoke.json';

/** Uncaught errors and console errors of the current test's page. */
let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().includes('404')) problems.push(m.text());
  });
  await page.route(`**${SCENE_URL}`, (route) =>
    route.fulfill({ body: SMOKE, contentType: 'application/json' }),
  );
  await page.goto('/demo.html');
  await page.waitForFunction(() => customElements.get('energy-brushes-player') !== undefined);
  // A page of our own: the demo's players go (and stop), the element stays defined.
  await page.evaluate(() => {
    document.body.replaceChildren();
    document.body.style.margin = '0';
    document.body.style.padding = '0';
  });
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

/** Adds a player with these attributes, 640 CSS px wide; its events are recorded in `__events`. */
async function addPlayer(page: Page, attrs: Record<string, string | true>): Promise<Locator> {
  await page.evaluate((attrs) => {
    const el = document.createElement('energy-brushes-player');
    el.id = `p${document.querySelectorAll('energy-brushes-player').length}`;
    el.style.width = '640px';
    const events: { type: string; detail: unknown }[] = [];
    for (const type of ['load', 'play', 'pause', 'ended', 'frame', 'error']) {
      el.addEventListener(type, (e) =>
        events.push({ type, detail: (e as CustomEvent).detail ?? null }),
      );
    }
    (el as unknown as { __events: typeof events }).__events = events;
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v === true ? '' : v);
    document.body.append(el);
  }, attrs);
  return page.locator('energy-brushes-player').last();
}

type PlayerApi = HTMLElement & {
  frame: number;
  playing: boolean;
  play(): void;
  pause(): void;
  seek(frame: number): void;
  load(doc: unknown): boolean;
  scene: { width: number; height: number } | null;
  error: { message: string; errors: { path: string; message: string }[] } | null;
  __events: { type: string; detail: unknown }[];
};

async function frameOf(el: Locator): Promise<number> {
  return el.evaluate((e) => (e as PlayerApi).frame);
}

async function eventTypes(el: Locator): Promise<string[]> {
  return el.evaluate((e) =>
    (e as PlayerApi).__events.map((x) => x.type).filter((t) => t !== 'frame'),
  );
}

/** The canvas's pixels as a PNG data URL: equal strings, equal pictures. */
async function picture(el: Locator): Promise<string> {
  return el.evaluate((e) => e.shadowRoot!.querySelector('canvas')!.toDataURL('image/png'));
}

/** How many pixels differ by more than 8 in a channel between the canvas now and `png`. */
async function changedSince(el: Locator, png: string): Promise<number> {
  return el.evaluate(async (e, png) => {
    const canvas = e.shadowRoot!.querySelector('canvas')!;
    const now = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    const image = new Image();
    image.src = png;
    await image.decode();
    const other = new OffscreenCanvas(canvas.width, canvas.height).getContext('2d')!;
    other.drawImage(image, 0, 0);
    const then = other.getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < now.length; i += 4) {
      const d = Math.max(
        Math.abs(now[i] - then[i]),
        Math.abs(now[i + 1] - then[i + 1]),
        Math.abs(now[i + 2] - then[i + 2]),
      );
      if (d > 8) n++;
    }
    return n;
  }, png);
}

/** Pixels that are not the scene's white background. */
async function inked(el: Locator): Promise<number> {
  return el.evaluate((e) => {
    const canvas = e.shadowRoot!.querySelector('canvas')!;
    const d = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    return n;
  });
}

async function playedTo(el: Locator, n: number): Promise<void> {
  await expect.poll(() => frameOf(el), { timeout: 15_000 }).toBeGreaterThanOrEqual(n);
}

test('src + autoplay: the element fetches the scene and plays it; the picture moves', async ({
  page,
}) => {
  const el = await addPlayer(page, { src: SCENE_URL, autoplay: true });
  await playedTo(el, 10);
  expect(await el.evaluate((e) => (e as PlayerApi).playing)).toBe(true);
  expect(await inked(el)).toBeGreaterThan(300);
  const a = await picture(el);
  const f = await frameOf(el);
  await playedTo(el, f + 30);
  expect(await changedSince(el, a)).toBeGreaterThan(100);
  expect(await eventTypes(el)).toEqual(['load', 'play']);
  // `frame` events carry the frame drawn.
  await el.evaluate((e) => (e as PlayerApi).pause());
  const frames = await el.evaluate((e) =>
    (e as PlayerApi).__events.filter((x) => x.type === 'frame').map((x) => x.detail),
  );
  expect(frames.length).toBeGreaterThan(10);
  expect(frames.at(-1)).toEqual({ frame: await frameOf(el) });
});

test('sized by CSS like a <video>: the scene aspect, letterboxed, at the pixel ratio', async ({
  page,
}) => {
  const el = await addPlayer(page, { src: SCENE_URL });
  await expect.poll(() => el.evaluate((e) => (e as PlayerApi).scene !== null)).toBe(true);
  // Width 640 given, height from the 800×600 scene.
  await expect.poll(async () => (await el.boundingBox())?.height).toBe(480);
  // Both sides given, not at the aspect: the picture is letterboxed, centred.
  await el.evaluate((e) => {
    e.style.width = '600px';
    e.style.height = '300px';
  });
  const canvasBox = el.locator('canvas');
  await expect.poll(async () => (await canvasBox.boundingBox())?.height).toBe(300);
  const box = (await canvasBox.boundingBox())!;
  expect(box.width).toBe(400);
  expect(box.x).toBe(100);
  const size = await canvasBox.evaluate((c: HTMLCanvasElement) => [c.width, devicePixelRatio]);
  expect(size[0]).toBe(Math.round(400 * size[1]));
});

test('pause() stops the picture; play() resumes it', async ({ page }) => {
  const el = await addPlayer(page, { src: SCENE_URL, autoplay: true });
  await playedTo(el, 10);
  await el.evaluate((e) => (e as PlayerApi).pause());
  expect(await el.evaluate((e) => (e as PlayerApi).playing)).toBe(false);
  const frame = await frameOf(el);
  const a = await picture(el);
  await page.waitForTimeout(500);
  expect(await frameOf(el)).toBe(frame);
  expect(await picture(el)).toBe(a);

  await el.evaluate((e) => (e as PlayerApi).play());
  await playedTo(el, frame + 20);
  expect(await changedSince(el, a)).toBeGreaterThan(100);
  expect(await eventTypes(el)).toEqual(['load', 'play', 'pause', 'play']);
});

test('seek(N) shows what playing to N shows, forwards and back, and frame reads N', async ({
  page,
}) => {
  const played = await addPlayer(page, { src: SCENE_URL, autoplay: true });
  await playedTo(played, 150);
  await played.evaluate((e) => (e as PlayerApi).pause());
  const n = await frameOf(played);
  const atN = await picture(played);

  // Another element, never played: seek straight to N.
  const sought = await addPlayer(page, { src: SCENE_URL });
  await expect.poll(() => sought.evaluate((e) => (e as PlayerApi).scene !== null)).toBe(true);
  await sought.evaluate((e, n) => (e as PlayerApi).seek(n), n);
  expect(await frameOf(sought)).toBe(n);
  expect(await picture(sought)).toBe(atN);

  // Back to 20, then to N again (from a snapshot), and via the `frame` property.
  await sought.evaluate((e) => (e as PlayerApi).seek(20));
  expect(await frameOf(sought)).toBe(20);
  expect(await changedSince(sought, atN)).toBeGreaterThan(100);
  await sought.evaluate((e, n) => ((e as PlayerApi).frame = n), n);
  expect(await frameOf(sought)).toBe(n);
  expect(await picture(sought)).toBe(atN);

  // The played one, sent back and forth, also comes back to the same picture.
  await played.evaluate((e, n) => {
    (e as PlayerApi).seek(3);
    (e as PlayerApi).seek(n);
  }, n);
  expect(await picture(played)).toBe(atN);
});

test('load(doc) plays a parsed scene; another doc replaces it', async ({ page }) => {
  const el = await addPlayer(page, {});
  const ok = await el.evaluate((e, text) => (e as PlayerApi).load(JSON.parse(text)), SMOKE);
  expect(ok).toBe(true);
  expect(await frameOf(el)).toBe(0);
  await expect.poll(() => inked(el)).toBeGreaterThan(300);
  const smoke = await picture(el);
  expect(await el.evaluate((e) => (e as PlayerApi).scene?.width)).toBe(800);

  expect(await el.evaluate((e, text) => (e as PlayerApi).load(JSON.parse(text)), FLAG)).toBe(true);
  expect(await changedSince(el, smoke)).toBeGreaterThan(1000);
  // Without autoplay it waits; play() starts it.
  expect(await el.evaluate((e) => (e as PlayerApi).playing)).toBe(false);
  await el.evaluate((e) => (e as PlayerApi).play());
  await playedTo(el, 10);
  expect(await eventTypes(el)).toEqual(['load', 'load', 'play']);
});

test('a bad document gives an error naming its JSON paths, and the current scene stays', async ({
  page,
}) => {
  const el = await addPlayer(page, {});
  await el.evaluate((e, text) => (e as PlayerApi).load(JSON.parse(text)), SMOKE);
  await el.evaluate((e) => (e as PlayerApi).seek(40));
  const before = await picture(el);

  const bad = JSON.parse(SMOKE);
  bad.layers[0].strokes[0].width = -2;
  bad.fps = 'fast';
  const ok = await el.evaluate((e, doc) => (e as PlayerApi).load(doc), bad);
  expect(ok).toBe(false);
  const detail = await el.evaluate(
    (e) => (e as PlayerApi).__events.find((x) => x.type === 'error')?.detail,
  );
  const paths = (detail as { errors: { path: string }[] }).errors.map((x) => x.path).sort();
  expect(paths).toEqual(['fps', 'layers[0].strokes[0].width']);
  expect((detail as { message: string }).message).toContain('layers[0].strokes[0].width: ');
  // Shown on the element, to a person and to assistive technology.
  const alert = el.getByRole('alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('could not be played');
  await expect(alert).toContainText('layers[0].strokes[0].width');
  // The scene that was playing is still there, at its frame.
  expect(await frameOf(el)).toBe(40);
  expect(await picture(el)).toBe(before);

  // A good one clears the message.
  await el.evaluate((e, text) => (e as PlayerApi).load(JSON.parse(text)), FLAG);
  await expect(alert).toBeHidden();
  expect(await el.evaluate((e) => (e as PlayerApi).error)).toBeNull();
});

test('a src that is not there, or not JSON, is an error too', async ({ page }) => {
  await page.route('**/test-scenes/missing.json', (route) =>
    route.fulfill({ status: 404, body: 'Not Found' }),
  );
  await page.route('**/test-scenes/broken.json', (route) =>
    route.fulfill({ body: '{"format": "energy-brushes-scene", ', contentType: 'application/json' }),
  );
  const missing = await addPlayer(page, {
    src: '/test-scenes/missing.json',
    autoplay: true,
    controls: true,
  });
  await expect(missing.getByRole('alert')).toContainText('404');
  // Nothing to play: no controls.
  await expect(missing.getByRole('button', { name: 'Play' })).toBeHidden();
  const broken = await addPlayer(page, { src: '/test-scenes/broken.json', autoplay: true });
  await expect(broken.getByRole('alert')).toContainText('not valid JSON');
  expect(await eventTypes(broken)).toEqual(['error']);
  expect(await broken.evaluate((e) => (e as PlayerApi).playing)).toBe(false);
});

test('controls: Play/Pause, Seek and the Frame readout by their accessible names', async ({
  page,
}) => {
  const el = await addPlayer(page, { src: SCENE_URL, controls: true, frames: '300' });
  const play = el.getByRole('button', { name: 'Play' });
  await expect(play).toBeVisible();
  const readout = el.getByLabel('Frame', { exact: true });
  await expect(readout).toHaveText('0 / 299');

  await play.click();
  const pause = el.getByRole('button', { name: 'Pause' });
  await expect(pause).toBeVisible();
  await playedTo(el, 10);
  await pause.click();
  await expect(el.getByRole('button', { name: 'Play' })).toBeVisible();
  const f = await frameOf(el);
  await expect(readout).toHaveText(`${f} / 299`);

  const seek = el.getByRole('slider', { name: 'Seek' });
  await expect(seek).toHaveValue(String(f));
  await seek.focus();
  await page.keyboard.press('ArrowRight');
  expect(await frameOf(el)).toBe(f + 1);
  await page.keyboard.press('End');
  expect(await frameOf(el)).toBe(299);
  await expect(readout).toHaveText('299 / 299');
  await page.keyboard.press('Home');
  expect(await frameOf(el)).toBe(0);
  // Still paused after scrubbing with the keyboard.
  await expect(el.getByRole('button', { name: 'Play' })).toBeVisible();
  // A click on the picture plays, another pauses, as on a <video>.
  await el.locator('canvas').click();
  await expect(el.getByRole('button', { name: 'Pause' })).toBeVisible();
  await el.locator('canvas').click();
  await expect(el.getByRole('button', { name: 'Play' })).toBeVisible();
});

test('loop with frames: playback wraps to start; without loop it ends at the last frame', async ({
  page,
}) => {
  const looped = await addPlayer(page, {
    src: SCENE_URL,
    autoplay: true,
    loop: true,
    start: '10',
    frames: '20',
  });
  // Frames 10…29, then 10 again: seen as a drop in the `frame` events.
  await expect
    .poll(
      () =>
        looped.evaluate((e) => {
          const f = (e as PlayerApi).__events
            .filter((x) => x.type === 'frame')
            .map((x) => (x.detail as { frame: number }).frame);
          return f.some((v, i) => i > 0 && v < f[i - 1]);
        }),
      { timeout: 15_000 },
    )
    .toBe(true);
  const seen = await looped.evaluate((e) =>
    (e as PlayerApi).__events
      .filter((x) => x.type === 'frame')
      .map((x) => (x.detail as { frame: number }).frame),
  );
  expect(Math.min(...seen)).toBe(10);
  // A slow frame takes several steps at once, so a frame just before a wrap may go undrawn.
  expect(Math.max(...seen)).toBeLessThanOrEqual(29);
  expect(Math.max(...seen)).toBeGreaterThanOrEqual(26);
  expect(await looped.evaluate((e) => (e as PlayerApi).playing)).toBe(true);

  const once = await addPlayer(page, { src: SCENE_URL, autoplay: true, frames: '15' });
  await expect.poll(() => eventTypes(once), { timeout: 15_000 }).toContain('ended');
  expect(await frameOf(once)).toBe(14);
  expect(await once.evaluate((e) => (e as PlayerApi).playing)).toBe(false);
  expect(await eventTypes(once)).toEqual(['load', 'play', 'pause', 'ended']);
});

test('autoplay waits for a press when the reader asks for reduced motion', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  const el = await addPlayer(page, { src: SCENE_URL, autoplay: true, controls: true });
  await expect.poll(() => el.evaluate((e) => (e as PlayerApi).scene !== null)).toBe(true);
  await page.waitForTimeout(300);
  expect(await el.evaluate((e) => (e as PlayerApi).playing)).toBe(false);
  await el.getByRole('button', { name: 'Play' }).click();
  await playedTo(el, 5);
});

test('the standalone build (vite.player.config.ts) plays on a page of its own, within 84 kB gz', async ({
  page,
}) => {
  test.setTimeout(90_000);
  const outDir = '.tmp/dist-player-e2e';
  const built = spawnSync(
    process.execPath,
    ['node_modules/vite/bin/vite.js', 'build', '-c', 'vite.player.config.ts', '--outDir', outDir],
    { encoding: 'utf8', env: { ...process.env, NO_COLOR: '1' } },
  );
  expect(built.status, built.stderr).toBe(0);
  const script = readFileSync(`${outDir}/energy-brushes-player.js`);
  // Issue 5's budget was 60 kB (then 56.3); the player now also carries the mesh
  // solver for cloth (≈ 6 kB: as-rigid-as-possible on triangles, its ordering and
  // factorization) and the loader's checks of hostile files (≈ 3 kB: image headers,
  // JSON syntax positions), then issue 15's cost model, wind-path grid, colour grammar
  // and far-stroke warning (≈ 2.6 kB), and the flutter of cloth and the fast bend paths
  // (≈ 0.7 kB), then the calibrated cost model and the notice of load warnings
  // (≈ 0.9 kB), then issue 13's WebAssembly influence loop (≈ 4 kB: a 2.5 kB module
  // as base64, which compresses little, and its loader): 76.8 kB. Then issues 22 and
  // 23 (≈ 3.4 kB: swing, fold with its area constraint and tethers, gusts, painted
  // rigid regions, rigid bodies, the rigidity scale and the first migration): 80.2 kB
  // here; 84 kB keeps headroom and the bound honest.
  expect(gzipSync(script, { level: 9 }).length).toBeLessThanOrEqual(84_000);

  // Another site, knowing nothing of this project but the script and a scene file.
  const site = 'https://embed.test/';
  await page.route(`${site}**`, (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/') {
      return route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><title>Embed</title>
          <script type="module" src="/lib/energy-brushes-player.js"></script>
          <energy-brushes-player src="scenes/smoke.json" autoplay loop controls style="width: 480px">
          </energy-brushes-player>`,
      });
    }
    if (path === '/lib/energy-brushes-player.js') {
      return route.fulfill({ contentType: 'text/javascript', body: script });
    }
    if (path === '/scenes/smoke.json') {
      return route.fulfill({ contentType: 'application/json', body: SMOKE });
    }
    return route.fulfill({ status: 404, body: 'Not Found' });
  });
  await page.goto(site);
  const el = page.locator('energy-brushes-player');
  await playedTo(el, 20);
  await expect(el.getByRole('button', { name: 'Pause' })).toBeAttached();
  const a = await picture(el);
  await playedTo(el, (await frameOf(el)) + 20);
  expect(await changedSince(el, a)).toBeGreaterThan(100);
  expect((await el.boundingBox())?.height).toBe(360);
});
