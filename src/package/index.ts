/**
 * `energy-brushes`: the engine, as the package publishes it. Documents in, frames out,
 * pictures on a canvas you pass in. Nothing here touches the DOM or Node: it runs in
 * a browser, a worker, Node, Deno or Bun alike.
 *
 * ```ts
 * import { loadScene, compile, step, frameOf, draw } from 'energy-brushes';
 *
 * const loaded = loadScene(JSON.parse(text));
 * if (!loaded.ok) throw new Error(loaded.errors.map(formatSceneError).join('\n'));
 * const world = compile(loaded.scene);
 * for (let i = 0; i < 60; i++) step(world);
 * draw(canvas.getContext('2d'), frameOf(world), { scale: 1 });
 * ```
 *
 * @module energy-brushes
 */
export * from '../core/index.ts';
export {
  draw,
  DEFAULT_DRAW_OPTIONS,
  particleColor,
  ANCHOR_COLOR,
  RIGID_COLOR,
} from '../render/index.ts';
export { FORCE_COLORS, forceHandle } from '../render/index.ts';
export type { DrawOptions, Canvas2D, DrawableImage, ImageLookup } from '../render/index.ts';
export { planClip, clipFrames, keptFrames } from '../clip/clipFrames.ts';
export type { Clip, ClipFrame, ClipOptions } from '../clip/clipFrames.ts';
export { planLoop, describeLoop } from '../clip/planLoop.ts';
export type { LoopPlan, LoopOptions, PeriodPart } from '../clip/planLoop.ts';
export { describeLoopJump } from '../clip/loopMeter.ts';
export type { LoopJump } from '../clip/loopMeter.ts';
export { importSvg, SvgError } from '../import/importSvg.ts';
export type { SvgImport, SvgImportOptions } from '../import/importSvg.ts';
export { svgFrame } from '../export/svgFrame.ts';
export { createLottieBuilder } from '../export/lottie.ts';
export type { LottieAnimation, LottieOptions, LottieResult } from '../export/lottie.ts';
