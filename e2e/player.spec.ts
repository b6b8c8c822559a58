import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { PARTICLE_COLORS } from '../src/render/index.ts';

/*
 * The player page as a person uses it: find controls by their accessible names,
 * look at the canvas (screenshots, decoded to pixels), read the frame counter.
 */

const EXAMPLES_DIR = new URL('../examples/', import.meta.url);

/** Bundled example names, as the picker should list them. */
function exampleNames(): string[] {
  if (!existsSync(EXAMPLES_DIR)) return [];
  return readdirSync(EXAMPLES_DIR)
    .filter((f) => f.endsWith('.json'))
    .map((f) => f.slice(0, -'.json'.length))
    .sort((a, b) => a.localeCompare(b));
}

/** The overlay colours particles may be drawn in: built-in kinds and every example's own. */
function particleColors(): RGB[] {
  const css = new Set<string>(Object.values(PARTICLE_COLORS));
  for (const name of exampleNames()) {
    const doc = JSON.parse(readFileSync(new URL(`${name}.json`, EXAMPLES_DIR), 'utf8')) as {
      particles?: { color?: unknown }[];
    };
    for (const p of doc.particles ?? []) if (typeof p.color === 'string') css.add(p.color);
  }
  return [...css].map(hexColor).filter((c): c is RGB => c !== null);
}

type RGB = [number, number, number];

function hexColor(css: string): RGB | null {
  const m = /^#([0-9a-f]{6})$/i.exec(css.trim());
  if (!m) return null;
  const n = Number.parseInt(m[1], 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

interface Pixels {
  width: number;
  height: number;
  data: Uint8ClampedArray;
}

async function decode(png: Buffer): Promise<Pixels> {
  const image = await loadImage(png);
  const canvas = createCanvas(image.width, image.height);
  const ctx = canvas.getContext('2d');
  ctx.drawImage(image, 0, 0);
  const { data } = ctx.getImageData(0, 0, image.width, image.height);
  return { width: image.width, height: image.height, data };
}

async function shot(canvas: Locator): Promise<Buffer> {
  return canvas.screenshot({ animations: 'allow', caret: 'initial' });
}

/** The most common colour: the scene's background. */
function dominant(p: Pixels): RGB {
  const counts = new Map<number, number>();
  for (let i = 0; i < p.data.length; i += 4) {
    const key = (p.data[i] << 16) | (p.data[i + 1] << 8) | p.data[i + 2];
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  let best = 0;
  let bestCount = -1;
  for (const [key, n] of counts) {
    if (n > bestCount) [best, bestCount] = [key, n];
  }
  return [(best >> 16) & 255, (best >> 8) & 255, best & 255];
}

function distance(p: Pixels, i: number, c: RGB): number {
  return Math.max(
    Math.abs(p.data[i] - c[0]),
    Math.abs(p.data[i + 1] - c[1]),
    Math.abs(p.data[i + 2] - c[2]),
  );
}

function countUnlike(p: Pixels, c: RGB, tolerance = 24): number {
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4) if (distance(p, i, c) > tolerance) n++;
  return n;
}

/** Indices (×4) of the pixels that differ between two pictures of the same size. */
function changed(a: Pixels, b: Pixels, tolerance = 8): number[] {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  const out: number[] = [];
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i] - b.data[i]),
      Math.abs(a.data[i + 1] - b.data[i + 1]),
      Math.abs(a.data[i + 2] - b.data[i + 2]),
    );
    if (d > tolerance) out.push(i);
  }
  return out;
}

/**
 * Whether a pixel is `color` laid over `background` at some opacity (particle
 * icons fade with strength): close to the line between the two, well off the background.
 */
function isTint(p: Pixels, i: number, color: RGB, background: RGB): boolean {
  const d = [0, 1, 2].map((k) => color[k] - background[k]);
  const v = [0, 1, 2].map((k) => p.data[i + k] - background[k]);
  const len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  if (len2 === 0) return false;
  const a = (v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / len2;
  if (a < 0.08 || a > 1.1) return false;
  const off = Math.max(...[0, 1, 2].map((k) => Math.abs(v[k] - a * d[k])));
  return off <= 14;
}

function counter(page: Page): Locator {
  return page.getByLabel('Frame counter');
}

async function frameNumber(page: Page): Promise<number> {
  const text = (await counter(page).textContent()) ?? '';
  const m = /(\d+)/.exec(text);
  if (!m) throw new Error(`The frame counter reads “${text}”.`);
  return Number(m[1]);
}

/** Waits until the counter shows at least `n` frames played. */
async function playedAtLeast(page: Page, n: number): Promise<void> {
  await expect.poll(() => frameNumber(page), { timeout: 15_000 }).toBeGreaterThanOrEqual(n);
}

async function pause(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
}

/** Uncaught errors and console errors of the current test's page. */
let problems: string[] = [];

test.beforeEach(async ({ page }) => {
  problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(m.text());
  });
  await page.goto('/player.html');
  await expect(page.locator('canvas')).toBeVisible();
  // Opening the page starts playing the default example.
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
});

test.afterEach(() => {
  // Whatever a test did, the page raised no errors.
  expect(problems).toEqual([]);
});

test('the page opens and plays the default example', async ({ page }) => {
  await expect(page).toHaveTitle('Energy Brushes');
  await playedAtLeast(page, 10);
  const canvas = page.locator('canvas');
  const first = await decode(await shot(canvas));
  const background = dominant(first);
  // The scene shows: strokes stand out from the background.
  expect(countUnlike(first, background)).toBeGreaterThan(200);

  const before = await frameNumber(page);
  await playedAtLeast(page, before + 10);
  const second = await decode(await shot(canvas));
  // The animation runs: the picture moves.
  expect(changed(first, second).length).toBeGreaterThan(50);
});

test('the canvas fills the window, letterboxed, at the scene aspect', async ({ page }) => {
  await playedAtLeast(page, 1);
  const box = await page.locator('canvas').boundingBox();
  const viewport = page.viewportSize();
  expect(box).not.toBeNull();
  expect(viewport).not.toBeNull();
  if (!box || !viewport) return;
  const fills = Math.max(box.width / viewport.width, box.height / (viewport.height - 60));
  expect(fills).toBeGreaterThan(0.8);
  expect(box.x).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width).toBeLessThanOrEqual(viewport.width);
  // Centred horizontally.
  expect(Math.abs(box.x + box.width / 2 - viewport.width / 2)).toBeLessThanOrEqual(2);
  // Backing store at the device pixel ratio, for crisp lines.
  const size = await page
    .locator('canvas')
    .evaluate((c: HTMLCanvasElement) => [c.width, c.height, c.clientWidth, devicePixelRatio]);
  expect(size[0]).toBe(Math.round(size[2] * size[3]));

  // Shrinking the window shrinks the canvas.
  await page.setViewportSize({ width: 700, height: 500 });
  await expect
    .poll(async () => (await page.locator('canvas').boundingBox())?.width ?? 0)
    .toBeLessThan(700);
});

test('Pause stops the animation and Play resumes it', async ({ page }) => {
  await playedAtLeast(page, 5);
  const canvas = page.locator('canvas');
  await pause(page);
  const frame = await frameNumber(page);
  const a = await shot(canvas);
  await page.waitForTimeout(500);
  const b = await shot(canvas);
  expect(b.equals(a)).toBe(true);
  expect(await frameNumber(page)).toBe(frame);

  await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await playedAtLeast(page, frame + 10);
  const c = await shot(canvas);
  expect(c.equals(a)).toBe(false);
});

test('Space plays and pauses, even with a checkbox focused', async ({ page }) => {
  await playedAtLeast(page, 2);
  await page.locator('body').press('Space');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  const paused = await frameNumber(page);
  await page.waitForTimeout(300);
  expect(await frameNumber(page)).toBe(paused);

  const fill = page.getByRole('checkbox', { name: 'Show fill' });
  await fill.focus();
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect(fill).toBeChecked();
  await playedAtLeast(page, paused + 5);
});

test('the Example picker lists every bundled example and switches the picture', async ({
  page,
}) => {
  const picker = page.getByLabel('Example');
  const names = exampleNames();
  const options = await picker.locator('option').allTextContents();
  if (names.length > 0) expect(options).toEqual(names);
  expect(options.length).toBeGreaterThanOrEqual(2);

  await playedAtLeast(page, 5);
  await pause(page);
  const canvas = page.locator('canvas');
  const before = await decode(await shot(canvas));
  const current = await picker.inputValue();
  const other = options.find((o) => o !== current) ?? options[0];
  await picker.selectOption(other);
  await expect(picker).toHaveValue(other);
  // A new example starts at its first frame, and stays paused.
  await expect(counter(page)).toHaveText('Frame 0');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  const after = await decode(await shot(canvas));
  expect(changed(before, after).length).toBeGreaterThan(200);

  // Playing the new one animates it.
  await page.getByRole('button', { name: 'Play' }).click();
  await playedAtLeast(page, 10);
});

test('Show flow particles draws the particles in their colours', async ({ page }) => {
  const box = page.getByRole('checkbox', { name: 'Show flow particles' });
  await expect(box).not.toBeChecked();
  await playedAtLeast(page, 90); // particles have been emitted by now
  await pause(page);
  const canvas = page.locator('canvas');
  const plain = await shot(canvas);
  const without = await decode(plain);
  const background = dominant(without);

  await box.check();
  await expect.poll(async () => (await shot(canvas)).equals(plain)).toBe(false);
  const withParticles = await decode(await shot(canvas));
  const diff = changed(without, withParticles);
  expect(diff.length).toBeGreaterThan(50);
  const colors = particleColors();
  const tinted = diff.filter((i) => colors.some((c) => isTint(withParticles, i, c, background)));
  expect(tinted.length).toBeGreaterThan(30);

  await box.uncheck();
  await expect.poll(async () => (await shot(canvas)).equals(plain)).toBe(true);
});

test('Show velocity field draws the field', async ({ page }) => {
  await playedAtLeast(page, 90);
  await pause(page);
  const canvas = page.locator('canvas');
  const plain = await shot(canvas);
  await page.getByRole('checkbox', { name: 'Show velocity field' }).check();
  await expect.poll(async () => (await shot(canvas)).equals(plain)).toBe(false);
  const diff = changed(await decode(plain), await decode(await shot(canvas)));
  expect(diff.length).toBeGreaterThan(50);
});

test('Reset returns to the first frame', async ({ page }) => {
  await playedAtLeast(page, 30);
  await pause(page);
  const canvas = page.locator('canvas');
  const late = await decode(await shot(canvas));
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect(counter(page)).toHaveText('Frame 0');
  const start = await decode(await shot(canvas));
  expect(changed(late, start).length).toBeGreaterThan(50);

  // Reset while playing: the counter starts again from 0.
  await page.getByRole('button', { name: 'Play' }).click();
  await playedAtLeast(page, 30);
  await page.getByRole('button', { name: 'Reset' }).click();
  expect(await frameNumber(page)).toBeLessThan(30);
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
});
