import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { expect, test } from '@playwright/test';
import { runCli } from '../src/cli/runCli.ts';

/*
 * A Lottie file written by `render --out x.json` plays in a real Lottie player:
 * lottie-web (from npm) draws frame N in Chromium, and it matches the renderer's
 * PNG of frame N from `render --out x.png` within a stated bound.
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
    const animation = JSON.parse(readFileSync(json, 'utf8')) as {
      w: number;
      h: number;
      op: number;
    };
    expect(animation.op).toBe(frame + 30);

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
      { data: JSON.parse(readFileSync(json, 'utf8')) as unknown, frame },
    );
    expect(shown).toBe(frame);
    const lottie = await pixels(
      await page.locator('#stage canvas').screenshot({ path: `.tmp/lottie-${example}.png` }),
    );
    const ours = await pixels(readFileSync(png));
    expect([lottie.w, lottie.h]).toEqual([ours.w, ours.h]);

    // The same picture but for anti-aliasing and the resampled outline: the mean
    // difference under 1 of 255 per channel, under 0.5% of pixels off by more than 64
    // (measured here: flag 0.34 and 0.13%, smoke 0.10 and 0.015%).
    let sum = 0;
    let off = 0;
    let ink = 0;
    for (let i = 0; i < ours.data.length; i += 4) {
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(ours.data[i + c] - lottie.data[i + c]));
      sum += d;
      if (d > 64) off++;
      if (ours.data[i] + ours.data[i + 1] + ours.data[i + 2] < 600) ink++;
    }
    const n = ours.data.length / 4;
    // The frame has something in it to compare.
    expect(ink / n).toBeGreaterThan(0.01);
    expect(sum / n).toBeLessThan(1);
    expect(off / n).toBeLessThan(0.005);
  });
}
