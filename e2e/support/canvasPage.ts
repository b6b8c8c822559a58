/**
 * What browser tests need to act on the editor's canvas as a person does and to read
 * it back: controls by accessible name, scene ↔ page coordinates, mouse drags along
 * scene points, the document, and the canvas's pixels.
 */
import { createCanvas, loadImage } from '@napi-rs/canvas';
import type { Locator, Page } from '@playwright/test';

export type XY = [number, number];
export type RGB = [number, number, number];

export interface Pixels {
  width: number;
  height: number;
  data: Uint8ClampedArray;
}

/**
 * Collects the page's uncaught errors and console errors into the list returned, for
 * a test to expect empty when it ends; console errors matching `ignore` are not
 * problems (a player test's missing files log 404s on purpose).
 */
export function watchProblems(page: Page, ignore?: RegExp): string[] {
  const problems: string[] = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' && !(ignore && ignore.test(m.text()))) problems.push(m.text());
  });
  return problems;
}

export const canvas = (page: Page): Locator =>
  page.getByRole('application', { name: 'Drawing canvas' });

export const button = (page: Page, name: string): Locator =>
  page.getByRole('button', { name, exact: true });

/** The document as plain data (the canvas attaches the store as `window.__ebStore`). */
export async function docOf<T>(page: Page): Promise<T> {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: unknown } } }).__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc)) as never;
  });
}

/** The scene → page transform now (the canvas publishes its view as data attributes). */
export async function pageTransform(page: Page): Promise<(p: XY) => XY> {
  const { box, v } = await canvas(page).evaluate((el: HTMLCanvasElement) => {
    const r = el.getBoundingClientRect();
    const d = el.dataset;
    return {
      box: { x: r.x, y: r.y },
      v: { z: Number(d.zoom), x: Number(d.viewX), y: Number(d.viewY) },
    };
  });
  return ([x, y]) => [box.x + v.x + x * v.z, box.y + v.y + y * v.z];
}

/** CSS px per scene px of the canvas's view now. */
export async function zoom(page: Page): Promise<number> {
  return Number(await canvas(page).getAttribute('data-zoom'));
}

/** Where a scene point is on the page now. */
export async function toPage(page: Page, p: XY): Promise<XY> {
  return (await pageTransform(page))(p);
}

/** Presses the mouse at the first scene point, moves through the others, releases. */
export async function drag(page: Page, points: XY[]): Promise<void> {
  const at = await pageTransform(page);
  await page.mouse.move(...at(points[0]));
  await page.mouse.down();
  for (const p of points.slice(1)) await page.mouse.move(...at(p));
  await page.mouse.up();
}

/** n + 1 points from a to b. */
export function line(a: XY, b: XY, n = 16): XY[] {
  return Array.from({ length: n + 1 }, (_, i) => [
    a[0] + ((b[0] - a[0]) * i) / n,
    a[1] + ((b[1] - a[1]) * i) / n,
  ]);
}

/**
 * A flag's outline as a hand drags it: from the top of its pole side (x, y) down the
 * pole, along the bottom, up the fly end and back along the top, w × h.
 */
export function flagOutline([x, y, w, h]: [number, number, number, number]): XY[] {
  return [
    ...line([x, y], [x, y + h], 12),
    ...line([x, y + h], [x + w, y + h], 20).slice(1),
    ...line([x + w, y + h], [x + w, y], 12).slice(1),
    ...line([x + w, y], [x, y], 20).slice(1),
  ];
}

/** A small scribble over a point, as one brushes a constraint on. */
export function dab([x, y]: XY): XY[] {
  return [
    [x - 8, y - 6],
    [x + 8, y - 3],
    [x - 8, y + 3],
    [x + 8, y + 6],
  ];
}

export async function decode(png: Buffer): Promise<Pixels> {
  const image = await loadImage(png);
  const c = createCanvas(image.width, image.height);
  const ctx = c.getContext('2d');
  ctx.drawImage(image, 0, 0);
  return {
    width: image.width,
    height: image.height,
    data: ctx.getImageData(0, 0, image.width, image.height).data,
  };
}

/** A locator's pixels as they look now, relative to its top-left corner. */
export async function pixelsOf(target: Locator, path?: string): Promise<Pixels> {
  return decode(
    await target.screenshot({ animations: 'allow', caret: 'initial', path, style: SCENE_ONLY }),
  );
}

/**
 * Screenshot style that hides the zoom controls floating over the canvas's corner,
 * so that pixel counts read the scene alone.
 */
export const SCENE_ONLY = '.view-controls { visibility: hidden !important; }';

/** Pixels within `tolerance` of colour c (each channel) in the rectangle [x0, y0)–[x1, y1). */
export function countNear(
  p: Pixels,
  c: RGB,
  [x0, y0, x1, y1]: [number, number, number, number] = [0, 0, p.width, p.height],
  tolerance = 40,
): number {
  let n = 0;
  for (let y = Math.max(0, Math.floor(y0)); y < Math.min(p.height, y1); y++) {
    for (let x = Math.max(0, Math.floor(x0)); x < Math.min(p.width, x1); x++) {
      const i = 4 * (y * p.width + x);
      if (
        Math.abs(p.data[i] - c[0]) <= tolerance &&
        Math.abs(p.data[i + 1] - c[1]) <= tolerance &&
        Math.abs(p.data[i + 2] - c[2]) <= tolerance
      )
        n++;
    }
  }
  return n;
}

/** Pixels where green leads red and blue by more than `margin`: ink that turned green. */
export function countGreenish(
  p: Pixels,
  [x0, y0, x1, y1]: [number, number, number, number] = [0, 0, p.width, p.height],
  margin = 40,
): number {
  let n = 0;
  for (let y = Math.max(0, Math.floor(y0)); y < Math.min(p.height, y1); y++) {
    for (let x = Math.max(0, Math.floor(x0)); x < Math.min(p.width, x1); x++) {
      const i = 4 * (y * p.width + x);
      if (p.data[i + 1] - Math.max(p.data[i], p.data[i + 2]) > margin) n++;
    }
  }
  return n;
}

/** What a scene paint shows (see ScenePaint in src/editor/live/paintScene.ts). */
export interface ShownPaint {
  showFill?: boolean;
  showParticles?: boolean;
  showField?: boolean;
  showBrushes?: boolean;
  showConstraints?: boolean;
}

/**
 * Waits until the scene canvas shows a frame of the current document painted with
 * these settings: the worker paints on its own schedule, so a picture taken right
 * after a click may still be the one before it. Where the scene is painted on the
 * page's own thread (no worker), it already does.
 */
export async function sceneShows(page: Page, want: ShownPaint = {}): Promise<void> {
  await page.waitForFunction((w) => {
    const sim = (window as unknown as Record<string, { shown?: unknown }>).__ebSim;
    if (!sim) return false;
    if (!('shown' in sim)) return true;
    const shown = sim.shown as {
      paint: Record<string, unknown> | null;
      latestPaint: boolean;
      currentDocument: boolean;
    };
    if (!shown.currentDocument || !shown.latestPaint || !shown.paint) return false;
    return Object.entries(w).every(([k, v]) => shown.paint![k] === v);
  }, want);
}
