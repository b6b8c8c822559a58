/**
 * Time to draw one frame with the renderer in Node: @napi-rs/canvas (Skia, CPU).
 */
import { performance } from 'node:perf_hooks';
import { createCanvas } from '@napi-rs/canvas';
import { frameOf, type World } from '../src/core/index.ts';
import { draw, type DrawOptions } from '../src/render/index.ts';
import { stats, type Stats } from './measure.ts';

export interface RenderTimes {
  frameOf: Stats;
  fills: Stats;
  overlays: Stats;
}

type Shown = Pick<DrawOptions, 'showFill' | 'showParticles' | 'showField'>;
const FILLS: Shown = { showFill: true };
/** Overlays on top of the fills: particle icons and the velocity field view. */
const OVERLAYS: Shown = { showFill: true, showParticles: true, showField: true };

/**
 * `n` draws of the world's current frame into a width×height canvas, with fills and
 * no overlays, then with particles and field; `frameOf` (building the frame) apart.
 * Reading back one pixel makes sure the drawing is done, not just queued.
 */
export function timeRender(world: World, n: number): RenderTimes {
  const { width, height } = world.scene;
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const frame = frameOf(world);
  const once = (options: Shown) => {
    const t0 = performance.now();
    draw(ctx, frame, options);
    ctx.getImageData(0, 0, 1, 1);
    return performance.now() - t0;
  };
  const series = (options: Shown) => {
    once(options); // first draw: shaders, glyph caches, allocations
    const out: number[] = [];
    for (let i = 0; i < n; i++) out.push(once(options));
    return stats(out);
  };
  const frames: number[] = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    frameOf(world);
    frames.push(performance.now() - t0);
  }
  return { frameOf: stats(frames), fills: series(FILLS), overlays: series(OVERLAYS) };
}
