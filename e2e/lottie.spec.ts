import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { expect, test, type Page } from '@playwright/test';
import { runCli } from '../src/cli/runCli.ts';
import {
  compile,
  frameOf,
  step,
  type Frame,
  type Scene,
  type StrokeView,
} from '../src/core/index.ts';
import { createLottieBuilder } from '../src/export/lottie.ts';
import { draw } from '../src/render/draw.ts';

/*
 * A Lottie file written by `render --out x.json` plays in a real Lottie player:
 * lottie-web (from npm) draws frame N in Chromium, and it matches the renderer's
 * PNG of frame N from `render --out x.png` within a stated bound. A texture carried
 * rigidly is an image layer, which lottie-web's canvas renderer draws in place.
 */

const LOTTIE = readFileSync(
  new URL('../node_modules/lottie-web/build/player/lottie_canvas.min.js', import.meta.url),
  'utf8',
);

async function cli(args: string[]): Promise<void> {
  let err = '';
  const code = await runCli(args, {
    stdout: { write: () => true },
    stderr: { write: (s: string) => ((err += s), true) },
    env: {},
  } as never);
  expect(code, err).toBe(0);
}

async function pixels(png: Buffer): Promise<{ w: number; h: number; data: Uint8ClampedArray }> {
  const image = await loadImage(png);
  const c = createCanvas(image.width, image.height);
  const ctx = c.getContext('2d');
  ctx.drawImage(image, 0, 0);
  return {
    w: image.width,
    h: image.height,
    data: ctx.getImageData(0, 0, image.width, image.height).data,
  };
}

type Pixels = { w: number; h: number; data: Uint8ClampedArray };

/** Frame `frame` of the animation as lottie-web's canvas renderer draws it. */
async function playInLottie(
  page: Page,
  data: unknown,
  frame: number,
  shot: string,
): Promise<Pixels> {
  const animation = data as { w: number; h: number };
  await page.setViewportSize({ width: animation.w, height: animation.h });
  await page.setContent(
    `<style>html,body{margin:0}#stage{width:${animation.w}px;height:${animation.h}px}</style><div id="stage"></div>`,
  );
  await page.addScriptTag({ content: LOTTIE });
  const shown = await page.evaluate(
    ({ data, frame }) =>
      new Promise<number>((resolve) => {
        const lottie = (
          window as unknown as {
            lottie: {
              loadAnimation(o: object): {
                addEventListener(e: string, f: () => void): void;
                goToAndStop(v: number, isFrame: boolean): void;
                currentFrame: number;
              };
            };
          }
        ).lottie;
        const anim = lottie.loadAnimation({
          container: document.getElementById('stage'),
          renderer: 'canvas',
          loop: false,
          autoplay: false,
          animationData: data,
          rendererSettings: { clearCanvas: true, dpr: 1 },
        });
        anim.addEventListener('DOMLoaded', () => {
          anim.goToAndStop(frame, true);
          requestAnimationFrame(() => resolve(anim.currentFrame));
        });
      }),
    { data, frame },
  );
  expect(shown).toBe(frame);
  return pixels(await page.locator('#stage canvas').screenshot({ path: shot }));
}

/**
 * Per pixel, the largest channel difference: its mean over the picture, and the
 * share of pixels off by more than 64; over `region` (x0, y0, x1, y1) alone if given.
 */
function difference(ours: Pixels, theirs: Pixels, region?: [number, number, number, number]) {
  expect([theirs.w, theirs.h]).toEqual([ours.w, ours.h]);
  const [x0, y0, x1, y1] = region ?? [0, 0, ours.w, ours.h];
  let sum = 0;
  let off = 0;
  let ink = 0;
  let n = 0;
  for (let y = Math.max(0, y0); y < Math.min(ours.h, y1); y++) {
    for (let x = Math.max(0, x0); x < Math.min(ours.w, x1); x++) {
      const i = 4 * (y * ours.w + x);
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(ours.data[i + c] - theirs.data[i + c]));
      sum += d;
      if (d > 64) off++;
      if (ours.data[i] + ours.data[i + 1] + ours.data[i + 2] < 600) ink++;
      n++;
    }
  }
  return { mean: sum / n, off: off / n, ink: ink / n };
}

/** A texture that shows where it is: diagonal stripes over a gradient, as a PNG data URL. */
async function stripes(w: number, h: number): Promise<string> {
  const c = createCanvas(w, h);
  const ctx = c.getContext('2d');
  const g = ctx.createLinearGradient(0, 0, w, h);
  g.addColorStop(0, '#1d4ed8');
  g.addColorStop(1, '#f59e0b');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, w, h);
  ctx.strokeStyle = '#7f1d1d';
  ctx.lineWidth = w / 10;
  for (let k = -h; k < w + h; k += w / 4) {
    ctx.beginPath();
    ctx.moveTo(k, 0);
    ctx.lineTo(k + h, h);
    ctx.stroke();
  }
  return `data:image/png;base64,${(await c.encode('png')).toString('base64')}`;
}

for (const [example, frame] of [
  ['flag', 90],
  ['smoke', 120],
] as const) {
  test(`lottie-web plays the exported ${example} animation; frame ${frame} matches the renderer`, async ({
    page,
  }) => {
    test.setTimeout(120_000);
    const dir = mkdtempSync(join(tmpdir(), 'eb-lottie-'));
    const json = join(dir, `${example}.json`);
    const png = join(dir, `${example}.png`);
    await cli([
      'render',
      `examples/${example}.json`,
      '--out',
      json,
      '--frames',
      String(frame + 30),
    ]);
    await cli(['render', `examples/${example}.json`, '--out', png, '--frames', String(frame + 1)]);
    const animation = JSON.parse(readFileSync(json, 'utf8')) as { op: number };
    expect(animation.op).toBe(frame + 30);
    const lottie = await playInLottie(page, animation, frame, `.tmp/lottie-${example}.png`);
    const ours = await pixels(readFileSync(png));

    // The same picture but for anti-aliasing and the resampled outline: the mean
    // difference under 1 of 255 per channel, under 0.5% of pixels off by more than 64
    // (measured here: flag 0.34 and 0.13%, smoke 0.10 and 0.015%).
    const d = difference(ours, lottie);
    // The frame has something in it to compare (smoke's one line covers 0.9% of it).
    expect(d.ink).toBeGreaterThan(0.004);
    expect(d.mean).toBeLessThan(1);
    expect(d.off).toBeLessThan(0.005);
  });
}

test('a texture carried rigidly by the torch is an image layer that lottie-web draws in place', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const frame = 100;
  const dir = mkdtempSync(join(tmpdir(), 'eb-lottie-'));
  // The torch with a striped wrap round its handle: static, so it moves only with
  // the torch's motion. The image has twice the wrap's size in px (scaled by ½).
  const scene = JSON.parse(readFileSync('examples/torch.json', 'utf8')) as Scene;
  const wrap = [
    [382, 400],
    [410, 400],
    [408, 470],
    [380, 470],
  ] as [number, number][];
  scene.layers[0].strokes.push({
    ...scene.layers[0].strokes[0],
    id: 'wrap',
    points: wrap,
    closed: true,
    dynamic: false,
    color: '#111827',
    width: 1.5,
    texture: { image: await stripes(60, 140), x: 380, y: 400, width: 30, height: 70 },
  });
  const file = join(dir, 'torch-wrap.json');
  writeFileSync(file, JSON.stringify(scene));
  const json = join(dir, 'torch-wrap.json.lottie.json');
  const png = join(dir, 'torch-wrap.png');
  await cli(['render', file, '--out', json, '--frames', String(frame + 20)]);
  await cli(['render', file, '--out', png, '--frames', String(frame + 1)]);
  const animation = JSON.parse(readFileSync(json, 'utf8')) as {
    assets: unknown[];
    layers: { nm: string; ty: number }[];
  };
  expect(animation.assets).toHaveLength(1);
  expect(animation.layers.filter((l) => l.ty === 2).map((l) => l.nm)).toEqual([
    'torch/wrap/texture',
  ]);
  const lottie = await playInLottie(page, animation, frame, '.tmp/lottie-torch-wrap.png');
  const ours = await pixels(readFileSync(png));

  // The whole frame, within the examples' bound; and inside the wrap (4 px in from
  // where the core has it at this frame), the texture and the handle's line over it
  // alone, without the wrap's outline (Lottie's is the resampled curve through a
  // vertex every three samples, which rounds the corners a little). Measured here:
  // whole 0.12 and 0.05%; inside a mean of 1.0 of 255 and no pixel off by more than 64.
  const whole = difference(ours, lottie);
  expect(whole.mean).toBeLessThan(1);
  expect(whole.off).toBeLessThan(0.005);
  // Where the wrap is at this frame, from the core itself.
  const world = compile(scene);
  for (let f = 0; f < frame; f++) step(world);
  const at = frameOf(world).layers[0].strokes.find((st) => st.id === 'wrap')!.xy;
  const xs = Array.from(at).filter((_, i) => i % 2 === 0);
  const ys = Array.from(at).filter((_, i) => i % 2 === 1);
  const inside = difference(ours, lottie, [
    Math.ceil(Math.min(...xs)) + 4,
    Math.ceil(Math.min(...ys)) + 4,
    Math.floor(Math.max(...xs)) - 4,
    Math.floor(Math.max(...ys)) - 4,
  ]);
  expect(inside.ink).toBeGreaterThan(0.9);
  expect(inside.mean).toBeLessThan(3);
  expect(inside.off).toBeLessThan(0.01);
});

test('lottie-web turns and scales an image layer as the mesh does', async ({ page }) => {
  // Hand-made frames of a textured square that turns by 6° and grows 2% a frame,
  // baked into Lottie and drawn by our renderer: the player must agree on the sense
  // of rotation, the anchor and the scale.
  const image = await stripes(64, 64);
  const decoded = await loadImage(Buffer.from(image.split(',')[1], 'base64'));
  const images = new Map([[image, decoded]]);
  const lottie = createLottieBuilder({ fps: 30, scale: 1, images, name: 'turn' });
  const uv = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);
  const frameAt = (f: number): Frame => {
    const a = (6 * f * Math.PI) / 180;
    const k = 1 + 0.02 * f;
    const xy = new Float64Array(8);
    for (let i = 0; i < 8; i += 2) {
      const x = (uv[i] - 0.5) * 64;
      const y = (uv[i + 1] - 0.5) * 64;
      xy[i] = 100 + k * (x * Math.cos(a) - y * Math.sin(a));
      xy[i + 1] = 100 + k * (x * Math.sin(a) + y * Math.cos(a));
    }
    const s: StrokeView = {
      id: 'square',
      layer: 'l',
      dynamic: true,
      closed: true,
      count: 4,
      xy,
      // A hairline in white: the picture is the texture alone.
      width: new Float64Array(4).fill(0.001),
      anchored: new Uint8Array(4),
      rigid: new Uint8Array(4),
      color: '#ffffff',
      opacity: 1,
      fill: null,
      vertices: xy,
      texture: { image, uv },
      triangles: Uint32Array.from([0, 1, 2, 0, 2, 3]),
      tint: null,
    };
    return {
      frame: f,
      width: 200,
      height: 200,
      background: '#ffffff',
      layers: [
        {
          id: 'l',
          name: 'l',
          visible: true,
          running: true,
          strokes: [s],
          brushes: [],
          forces: [],
          particles: [],
        },
      ],
      velocityAt: () => {},
    };
  };
  for (let f = 0; f < 20; f++) lottie.add(frameAt(f));
  const { json, warnings } = lottie.finish();
  expect(warnings).toEqual([]);
  const frame = 15;
  const theirs = await playInLottie(page, json, frame, '.tmp/lottie-turn.png');
  const canvas = createCanvas(200, 200);
  const shown = frameAt(frame);
  draw(canvas.getContext('2d'), shown, { images });
  const ours = await pixels(await canvas.encode('png'));
  // Measured here: a mean of 0.59 and 0.42% of pixels off by more than 64; the turn
  // the wrong way gives 51 and 26%.
  const d = difference(ours, theirs);
  expect(d.ink).toBeGreaterThan(0.1);
  expect(d.mean).toBeLessThan(4);
  expect(d.off).toBeLessThan(0.02);
});
