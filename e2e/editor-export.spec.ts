import { execFile } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { expect, test, type Download, type Locator, type Page } from '@playwright/test';
import { unzipSync } from 'fflate';
import { probeVideo } from '../test/probeVideo.ts';
import { readGif } from '../test/readGif.ts';

/*
 * Export as a person uses it: Export opens the dialog, its controls are
 * found by their accessible names, and each format's download is checked as a file
 * (frame count, size, that it decodes). An export's frame N is compared with the
 * command line's `render` of the same document at frame N.
 */

/** Screenshots for a person to look at (git-ignored). */
const SHOTS = '.tmp';
const BIN = fileURLToPath(new URL('../bin/energy-brushes.mjs', import.meta.url));

/**
 * Frame N of an export and of `render` may differ by anti-aliasing only (both
 * simulate the document the same way, bit for bit; Chromium and @napi-rs/canvas
 * both rasterize with Skia, and in practice give identical pixels). Bound: mean
 * absolute difference under 0.1 level of 255 per channel, and under 0.1% of pixels
 * off by more than 2 levels in any channel.
 */
const MAX_MEAN_DIFF = 0.1;
const MAX_OFF_FRACTION = 0.001;
const OFF_LEVELS = 2;
/**
 * Textured meshes: the same, except along the triangles' edges, where the two
 * rasterizers anti-alias the clip paths differently (measured: mean 0.11, 2% of
 * pixels). Bound: mean under 0.5 level, under 5% of pixels off by more than 2.
 */
const MAX_MEAN_DIFF_TEXTURED = 0.5;
const MAX_OFF_FRACTION_TEXTURED = 0.05;

interface Pixels {
  width: number;
  height: number;
  data: Uint8ClampedArray;
}

async function decodePng(png: Uint8Array): Promise<Pixels> {
  const image = await loadImage(Buffer.from(png));
  const canvas = createCanvas(image.width, image.height);
  const ctx = canvas.getContext('2d');
  ctx.drawImage(image, 0, 0);
  const { data } = ctx.getImageData(0, 0, image.width, image.height);
  return { width: image.width, height: image.height, data };
}

function compare(a: Pixels, b: Pixels): { mean: number; offFraction: number } {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let sum = 0;
  let off = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let worst = 0;
    for (let c = 0; c < 4; c++) {
      const d = Math.abs(a.data[i + c] - b.data[i + c]);
      sum += d;
      worst = Math.max(worst, d);
    }
    if (worst > OFF_LEVELS) off++;
  }
  return { mean: sum / a.data.length, offFraction: off / (a.width * a.height) };
}

function cli(args: string[]): Promise<{ code: number; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], (error, _stdout, stderr) => {
      resolve({ code: error ? Number(error.code ?? 1) : 0, stderr });
    });
  });
}

async function openEditor(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(
    () => 'getState' in ((window as { __ebStore?: object }).__ebStore ?? {}),
  );
  await expect(page.getByRole('button', { name: 'Add layer' })).toBeVisible();
}

async function documentJson(page: Page): Promise<string> {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: unknown } } }).__ebStore;
    return JSON.stringify(store.getState().doc);
  });
}

async function openDialog(page: Page): Promise<Locator> {
  await page.getByRole('button', { name: 'Export', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Export' });
  await expect(dialog).toBeVisible();
  return dialog;
}

interface Choice {
  format: string;
  scale?: string;
  fps?: string;
  seconds?: string;
  loop?: boolean;
  transparent?: boolean;
}

/** Opens the dialog, makes the choices, presses the dialog's Export button. */
async function exportWith(page: Page, c: Choice): Promise<Locator> {
  const dialog = await openDialog(page);
  const radio = dialog.getByRole('radio', { name: c.format, exact: true });
  await expect(radio).toBeEnabled();
  await radio.check();
  if (c.scale) await dialog.getByLabel('Scale').selectOption({ label: c.scale });
  if (c.fps) await dialog.getByLabel('Frame rate').selectOption({ label: c.fps });
  if (c.seconds) {
    const duration = dialog.getByRole('spinbutton', { name: 'Duration' });
    await duration.fill(c.seconds);
    await duration.press('Enter');
  }
  if (c.loop !== undefined)
    await dialog.getByRole('checkbox', { name: 'Seamless loop' }).setChecked(c.loop);
  if (c.transparent !== undefined)
    await dialog.getByRole('checkbox', { name: 'Transparent' }).setChecked(c.transparent);
  await dialog.getByRole('button', { name: /^(Export|Save) / }).click();
  await expect(dialog).toBeHidden();
  return page.getByRole('region', { name: 'Export status' });
}

/** Waits for the export's download and returns its bytes. */
async function downloaded(
  download: Promise<Download>,
): Promise<{ name: string; bytes: Uint8Array }> {
  const d = await download;
  const path = await d.path();
  return { name: d.suggestedFilename(), bytes: new Uint8Array(readFileSync(path)) };
}

// Exports render hundreds of frames on a shared machine: more time than a click test.
test.describe.configure({ timeout: 120_000 });

test.beforeEach(async ({ page }) => {
  await openEditor(page);
});

test('the dialog names every control, and a person can look at it', async ({ page }) => {
  const dialog = await openDialog(page);
  for (const name of [
    'GIF',
    'MP4',
    'WebM',
    'PNG sequence',
    'Lottie',
    'PNG of this frame',
    'SVG frame',
    'Scene file',
  ]) {
    await expect(dialog.getByRole('radio', { name, exact: true })).toBeVisible();
  }
  await expect(dialog.getByRole('radio', { name: 'GIF', exact: true })).toBeChecked();
  for (const name of ['Scale', 'Frame rate', 'Quality']) {
    await expect(dialog.getByRole('combobox', { name })).toBeVisible();
  }
  for (const name of ['Width', 'Height', 'Duration']) {
    await expect(dialog.getByRole('spinbutton', { name })).toBeVisible();
  }
  for (const name of ['Seamless loop', 'Transparent', 'Dithering']) {
    await expect(dialog.getByRole('checkbox', { name })).toBeVisible();
  }
  await expect(dialog.getByLabel('Background')).toBeVisible();
  await expect(dialog.getByRole('radiogroup', { name: 'GIF palette' })).toBeVisible();
  await expect(dialog.getByRole('radio', { name: 'Global palette' })).toBeChecked();
  await expect(dialog.getByRole('radio', { name: 'Palette per frame' })).toBeVisible();

  // Width and height keep the scene's aspect (examples/smoke.json is 800 × 600).
  const width = dialog.getByRole('spinbutton', { name: 'Width' });
  await width.fill('640');
  await width.press('Enter');
  await expect(dialog.getByRole('spinbutton', { name: 'Height' })).toHaveValue('480');
  await dialog.getByLabel('Scale').selectOption({ label: '50%' });
  await expect(width).toHaveValue('400');

  // GIF plays at most 50 fps: the 60 fps scene offers 30 and below; MP4 offers 60.
  const rates = dialog.getByLabel('Frame rate').locator('option');
  await expect(rates.first()).toHaveText('30 fps');
  await dialog.getByRole('radio', { name: 'MP4', exact: true }).check();
  await expect(rates.first()).toHaveText('60 fps');
  // MP4 has no alpha: Transparent is off and says why.
  await expect(dialog.getByRole('checkbox', { name: 'Transparent' })).toBeDisabled();
  await expect(dialog.getByText('MP4 has no transparency')).toBeVisible();

  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: `${SHOTS}/export-dialog-mp4.png` });
  await dialog.getByRole('radio', { name: 'GIF', exact: true }).check();
  await page.screenshot({ path: `${SHOTS}/export-dialog-gif.png` });

  // Esc closes it, as dialogs do, and Cancel too.
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await openDialog(page);
  await page
    .getByRole('dialog', { name: 'Export' })
    .getByRole('button', { name: 'Cancel' })
    .click();
  await expect(page.getByRole('dialog')).toHaveCount(0);
});

test('GIF: the chosen number of frames, at the chosen size; a loop spans whole periods', async ({
  page,
}) => {
  const download = page.waitForEvent('download');
  const status = await exportWith(page, {
    format: 'GIF',
    scale: '25%',
    fps: '30 fps',
    seconds: '1',
    loop: false,
  });
  const gif = await downloaded(download);
  expect(gif.name).toMatch(/\.gif$/);
  const info = readGif(gif.bytes);
  // 1 s of a 60 fps scene at 30 fps: 30 frames of 200 × 150.
  expect(info).toMatchObject({ frames: 30, width: 200, height: 150, loops: true });
  await expect(status).toContainText('Exported');
  await expect(status).toContainText('30 frames');
  await page.getByRole('button', { name: 'Dismiss' }).click();

  // smoke: brushes every 16, 30 and 24 frames, so a 240-frame period: 4 s → 120 GIF frames.
  const loopDownload = page.waitForEvent('download');
  const loopStatus = await exportWith(page, {
    format: 'GIF',
    scale: '25%',
    fps: '30 fps',
    seconds: '1',
    loop: true,
  });
  const loop = await downloaded(loopDownload);
  expect(loop.name).toMatch(/-loop\.gif$/);
  expect(readGif(loop.bytes)).toMatchObject({ frames: 120, width: 200, height: 150 });
  await expect(loopStatus).toContainText('period 240');
  // The seam, as measured during the export, is printed with the typical step.
  const text = (await loopStatus.textContent()) ?? '';
  const m = /loop jump ([\d.]+) px .*frame to frame ([\d.]+) px mean/.exec(text);
  expect(m, text).not.toBeNull();
  expect(Number(m![1])).toBeLessThanOrEqual(Number(m![2]));
});

for (const [format, mime] of [
  ['MP4', 'video/mp4'],
  ['WebM', 'video/webm'],
] as const) {
  test(`${format}: a video that decodes to the chosen frames`, async ({ page }) => {
    const download = page.waitForEvent('download');
    await exportWith(page, { format, scale: '25%', fps: '30 fps', seconds: '1', loop: false });
    const video = await downloaded(download);
    const probe = await probeVideo(video.bytes);
    expect(probe.mime).toContain(mime);
    expect([probe.width, probe.height]).toEqual([200, 150]);
    expect(probe.reds).toHaveLength(30);
    expect(probe.duration).toBeCloseTo(1, 1);
  });
}

test('PNG sequence: a zip of PNGs whose frame N equals the command line render of frame N', async ({
  page,
}) => {
  await page.getByRole('button', { name: 'Pause' }).click();
  const doc = await documentJson(page);
  const download = page.waitForEvent('download');
  await exportWith(page, {
    format: 'PNG sequence',
    scale: '100%',
    fps: '60 fps',
    seconds: '0.5',
    loop: false,
  });
  const zip = unzipSync((await downloaded(download)).bytes);
  const names = Object.keys(zip).sort();
  expect(names).toHaveLength(30);
  expect(names[0]).toBe('frame-0000.png');
  expect(names[29]).toBe('frame-0029.png');

  const dir = mkdtempSync(join(tmpdir(), 'eb-export-'));
  try {
    writeFileSync(join(dir, 'scene.json'), doc);
    const r = await cli([
      'render',
      join(dir, 'scene.json'),
      '--out',
      join(dir, 'cli') + '/',
      '--frames',
      '30',
    ]);
    expect(r.code, r.stderr).toBe(0);
    expect(readdirSync(join(dir, 'cli'))).toHaveLength(30);
    for (const n of [0, 12, 29]) {
      const name = `frame-${String(n).padStart(4, '0')}.png`;
      const ours = await decodePng(zip[name]);
      const theirs = await decodePng(readFileSync(join(dir, 'cli', name)));
      expect([ours.width, ours.height]).toEqual([800, 600]);
      const d = compare(ours, theirs);
      console.log(
        `frame ${n}: mean difference ${d.mean.toFixed(3)}, ${(d.offFraction * 100).toFixed(3)}% pixels off by > ${OFF_LEVELS}`,
      );
      expect(d.mean).toBeLessThan(MAX_MEAN_DIFF);
      expect(d.offFraction).toBeLessThan(MAX_OFF_FRACTION);
    }
    // The bound can fail: frames 29 and 0 of the same export differ well beyond it.
    const far = compare(
      await decodePng(zip['frame-0000.png']),
      await decodePng(zip['frame-0029.png']),
    );
    expect(far.offFraction).toBeGreaterThan(MAX_OFF_FRACTION);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

/** A scene with one textured, closed stroke (a checkerboard image) and a wind brush across it. */
function texturedScene(): object {
  const image = createCanvas(32, 32);
  const ctx = image.getContext('2d');
  for (let y = 0; y < 4; y++) {
    for (let x = 0; x < 4; x++) {
      ctx.fillStyle = (x + y) % 2 ? '#d02020' : '#2040d0';
      ctx.fillRect(x * 8, y * 8, 8, 8);
    }
  }
  const url = `data:image/png;base64,${image.toBuffer('image/png').toString('base64')}`;
  const square: [number, number][] = [];
  for (let t = 0; t < 40; t++) {
    const a = (t / 40) * 2 * Math.PI;
    square.push([160 + 70 * Math.cos(a), 120 + 70 * Math.sin(a)]);
  }
  return {
    format: 'energy-brushes-scene',
    version: 1,
    width: 320,
    height: 240,
    background: '#fafaf5',
    fps: 30,
    seed: 3,
    layers: [
      {
        id: 'l1',
        name: 'Patch',
        strokes: [
          {
            id: 's1',
            points: square,
            closed: true,
            color: '#202020',
            width: 2,
            texture: { image: url, x: 90, y: 50, width: 140, height: 140 },
            anchors: [[0, 0.1]],
          },
        ],
        brushes: [
          {
            id: 'b1',
            particle: 'wind',
            path: [
              [20, 120],
              [300, 120],
            ],
            interval: 6,
            speed: 4,
            strength: 1,
            size: 60,
          },
        ],
      },
    ],
  };
}

test('a textured stroke is exported as the command line renders it', async ({ page }) => {
  const scene = texturedScene();
  // Opened as a person would: Open, then the file in the upload dialog.
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open' }).click();
  await (
    await chooser
  ).setFiles({
    name: 'patch.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(scene)),
  });
  await expect(page.getByText('320 × 240 px')).toBeVisible();
  const doc = await documentJson(page);
  const download = page.waitForEvent('download');
  await exportWith(page, {
    format: 'PNG sequence',
    scale: '100%',
    fps: '30 fps',
    seconds: '1',
    loop: false,
  });
  const zip = unzipSync((await downloaded(download)).bytes);
  expect(Object.keys(zip)).toHaveLength(30);
  const dir = mkdtempSync(join(tmpdir(), 'eb-export-'));
  try {
    writeFileSync(join(dir, 'scene.json'), doc);
    const r = await cli([
      'render',
      join(dir, 'scene.json'),
      '--out',
      join(dir, 'cli') + '/',
      '--frames',
      '30',
    ]);
    expect(r.code, r.stderr).toBe(0);
    const ours = await decodePng(zip['frame-0029.png']);
    const theirs = await decodePng(readFileSync(join(dir, 'cli', 'frame-0029.png')));
    // The texture is there: the checkerboard's red at the patch's middle area.
    let red = 0;
    for (let i = 0; i < ours.data.length; i += 4)
      if (ours.data[i] > 180 && ours.data[i + 2] < 80) red++;
    expect(red).toBeGreaterThan(2000);
    const d = compare(ours, theirs);
    console.log(
      `textured frame 29: mean difference ${d.mean.toFixed(3)}, ${(d.offFraction * 100).toFixed(3)}% pixels off by > ${OFF_LEVELS}`,
    );
    // The same geometry; only the anti-aliasing along the mesh's clipped triangle
    // edges differs (@napi-rs/canvas leaves faint seams there, Chromium does not).
    expect(d.mean).toBeLessThan(MAX_MEAN_DIFF_TEXTURED);
    expect(d.offFraction).toBeLessThan(MAX_OFF_FRACTION_TEXTURED);
    // The bound can fail: the patch as drawn (frame 0) is far from frame 29.
    const first = await decodePng(readFileSync(join(dir, 'cli', 'frame-0000.png')));
    expect(compare(ours, first).offFraction).toBeGreaterThan(MAX_OFF_FRACTION_TEXTURED);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('transparent PNG sequence, and a PNG of this frame from the dialog', async ({ page }) => {
  const download = page.waitForEvent('download');
  await exportWith(page, {
    format: 'PNG sequence',
    scale: '25%',
    fps: '10 fps',
    seconds: '0.3',
    transparent: true,
    loop: false,
  });
  const zip = unzipSync((await downloaded(download)).bytes);
  expect(Object.keys(zip)).toHaveLength(3);
  const frame = await decodePng(zip['frame-0000.png']);
  // The corner is background: fully transparent.
  expect(frame.data[3]).toBe(0);
  expect([frame.width, frame.height]).toEqual([200, 150]);

  const png = page.waitForEvent('download');
  // The dialog remembers the last choices: transparency is turned off again here.
  await exportWith(page, { format: 'PNG of this frame', scale: '50%', transparent: false });
  const image = await decodePng((await downloaded(png)).bytes);
  expect([image.width, image.height]).toEqual([400, 300]);
  expect(image.data[3]).toBe(255);
});

test('Cancel stops the export at once; the editor animates and answers meanwhile', async ({
  page,
}) => {
  let downloads = 0;
  page.on('download', () => downloads++);
  const status = await exportWith(page, {
    format: 'WebM',
    scale: '100%',
    fps: '60 fps',
    seconds: '20',
    loop: false,
  });
  const progress = status.getByRole('progressbar', { name: 'Export progress' });
  await expect(progress).toBeVisible();
  await expect
    .poll(async () => Number(await progress.getAttribute('value')), { timeout: 20_000 })
    .toBeGreaterThan(3);

  // While it encodes, the animation plays on and the buttons answer.
  const counter = page.getByRole('status', { name: 'Frame counter' });
  const before = await counter.textContent();
  await expect.poll(() => counter.textContent()).not.toBe(before);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  await page.mouse.move(10, 10);
  await page.screenshot({ path: `${SHOTS}/export-progress.png` });

  await status.getByRole('button', { name: 'Cancel export' }).click();
  await expect(status).toContainText('Export cancelled');
  await expect(progress).toHaveCount(0);
  // Nothing arrives later: the worker was stopped, not left running.
  await page.waitForTimeout(2000);
  expect(downloads).toBe(0);
  await status.getByRole('button', { name: 'Dismiss' }).click();
  await expect(status).toHaveCount(0);

  // And a new export runs to the end after a cancelled one.
  const download = page.waitForEvent('download');
  await exportWith(page, {
    format: 'GIF',
    scale: '25%',
    fps: '10 fps',
    seconds: '0.5',
    loop: false,
  });
  expect(readGif((await downloaded(download)).bytes).frames).toBe(5);
});

test('Scene file from the dialog is the document', async ({ page }) => {
  const doc = JSON.parse(await documentJson(page));
  const download = page.waitForEvent('download');
  await exportWith(page, { format: 'Scene file' });
  const file = await downloaded(download);
  expect(file.name).toMatch(/\.json$/);
  expect(JSON.parse(new TextDecoder().decode(file.bytes))).toEqual(doc);
});

test('Lottie from the dialog: a shape layer per stroke, key-framed on every frame', async ({
  page,
}) => {
  const download = page.waitForEvent('download');
  const status = await exportWith(page, {
    format: 'Lottie',
    scale: '50%',
    fps: '30 fps',
    seconds: '1',
    loop: false,
  });
  const file = await downloaded(download);
  expect(file.name).toMatch(/\.json$/);
  const lottie = JSON.parse(new TextDecoder().decode(file.bytes)) as {
    fr: number;
    op: number;
    w: number;
    h: number;
    layers: { ty: number; shapes?: { it: { ty: string; ks?: { k: unknown[] } }[] }[] }[];
  };
  // 1 s of a 60 fps scene at 30 fps, at half of 800 × 600; smoke has one stroke.
  expect(lottie).toMatchObject({ fr: 30, op: 30, w: 400, h: 300 });
  const shapes = lottie.layers.filter((l) => l.ty === 4);
  expect(shapes).toHaveLength(1);
  expect(shapes[0].shapes![0].it[0].ks!.k).toHaveLength(30);
  expect(lottie.layers.at(-1)!.ty).toBe(1);
  await expect(status).toContainText('Exported');
});

test('Lottie from the dialog: a texture carried rigidly is an image layer, a flapping one is left out and said so', async ({
  page,
}) => {
  const open = async (scene: object) => {
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('button', { name: 'Open' }).click();
    await (
      await chooser
    ).setFiles({
      name: 'patch.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(scene)),
    });
    await expect(page.getByText('320 × 240 px')).toBeVisible();
  };
  const lottie = async () => {
    const download = page.waitForEvent('download');
    const status = await exportWith(page, {
      format: 'Lottie',
      scale: '100%',
      fps: '30 fps',
      seconds: '0.5',
      loop: false,
    });
    const file = await downloaded(download);
    await expect(status).toContainText('Exported');
    const json = JSON.parse(new TextDecoder().decode(file.bytes)) as {
      assets: { w: number; h: number; e: number; p: string }[];
      layers: { ty: number; nm: string }[];
    };
    return { json, status };
  };
  // A static stroke: the wind cannot bend it, so its mesh is rigid.
  const rigid = texturedScene() as { layers: { strokes: Record<string, unknown>[] }[] };
  rigid.layers[0].strokes[0].dynamic = false;
  await open(rigid);
  const still = await lottie();
  expect(still.json.assets).toMatchObject([{ w: 32, h: 32, e: 1 }]);
  expect(still.json.assets[0].p).toMatch(/^data:image\/png;base64,/);
  expect(still.json.layers.filter((l) => l.ty === 2).map((l) => l.nm)).toEqual(['l1/s1/texture']);
  await page.getByRole('button', { name: 'Dismiss' }).click();

  await open(texturedScene());
  const flapping = await lottie();
  expect(flapping.json.assets).toEqual([]);
  expect(flapping.json.layers.some((l) => l.ty === 2)).toBe(false);
  await expect(flapping.status).toContainText(
    /stroke s1: its texture is left out: its mesh bends [\d.]+ px from a rigid motion/,
  );
});

test('a loop exported from the editor is `render --loop`, frame for frame', async ({ page }) => {
  const doc = await documentJson(page);
  const download = page.waitForEvent('download');
  await exportWith(page, {
    format: 'PNG sequence',
    scale: '25%',
    fps: '60 fps',
    seconds: '0.5',
    loop: true,
  });
  const zip = unzipSync((await downloaded(download)).bytes);
  // smoke's period is 240 frames: half a second rounds up to one period.
  expect(Object.keys(zip)).toHaveLength(240);
  const dir = mkdtempSync(join(tmpdir(), 'eb-export-'));
  try {
    writeFileSync(join(dir, 'scene.json'), doc);
    const r = await cli([
      'render',
      join(dir, 'scene.json'),
      '--out',
      join(dir, 'cli') + '/',
      '--frames',
      '30',
      '--scale',
      '0.25',
      '--loop',
    ]);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/loop: 240 frames/);
    for (const n of [0, 200, 239]) {
      const name = `frame-${String(n).padStart(4, '0')}.png`;
      const d = compare(
        await decodePng(zip[name]),
        await decodePng(readFileSync(join(dir, 'cli', name))),
      );
      expect(d.mean).toBeLessThan(MAX_MEAN_DIFF);
      expect(d.offFraction).toBeLessThan(MAX_OFF_FRACTION);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test.describe('a browser without some video encoders', () => {
  test('without H.264, MP4 says so and is encoded as VP9', async ({ page }) => {
    await page.addInitScript(() => {
      const real = VideoEncoder.isConfigSupported.bind(VideoEncoder);
      VideoEncoder.isConfigSupported = (config) =>
        config.codec.startsWith('avc1')
          ? Promise.resolve({ supported: false, config })
          : real(config);
    });
    await openEditor(page);
    const dialog = await openDialog(page);
    const mp4 = dialog.getByRole('radio', { name: 'MP4', exact: true });
    await expect(mp4).toBeEnabled();
    await expect(dialog.getByText('This browser has no H.264 encoder')).toBeVisible();
    await page.screenshot({ path: `${SHOTS}/export-dialog-no-h264.png` });
    await page.keyboard.press('Escape');
    const download = page.waitForEvent('download');
    await exportWith(page, {
      format: 'MP4',
      scale: '25%',
      fps: '30 fps',
      seconds: '0.5',
      loop: false,
    });
    const probe = await probeVideo((await downloaded(download)).bytes);
    expect(probe.mime).toContain('video/mp4');
    expect(probe.codec).toBe('vp9');
    expect(probe.reds).toHaveLength(15);
  });

  test('without any, MP4 and WebM are off and say why; GIF stays on', async ({ page }) => {
    await page.addInitScript(() => {
      VideoEncoder.isConfigSupported = (config) => Promise.resolve({ supported: false, config });
    });
    await openEditor(page);
    const dialog = await openDialog(page);
    for (const name of ['MP4', 'WebM']) {
      await expect(dialog.getByRole('radio', { name, exact: true })).toBeDisabled();
      await expect(dialog.getByRole('radio', { name, exact: true })).toHaveAccessibleDescription(
        new RegExp(`This browser cannot encode ${name} video`),
      );
    }
    await expect(dialog.getByRole('radio', { name: 'GIF', exact: true })).toBeEnabled();
  });
});
