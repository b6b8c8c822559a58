/**
 * `PNG of this frame`: the frame on the canvas now, at the export's size and
 * background, without the editing overlays.
 */
import type { Scene } from '../../core/index.ts';
import { drawableFrame } from '../live/copyFrame.ts';
import type { Simulation } from '../live/Simulation.ts';
import { FORMATS, outputSize, type ExportSettings } from './exportSettings.ts';
import { decodeTextures, paint } from './renderAnimation.ts';

export async function renderCurrentFrame(
  scene: Scene,
  sim: Simulation,
  settings: ExportSettings,
): Promise<{ blob: Blob; frame: number }> {
  const images = await decodeTextures(scene);
  // A copy of the frame on the canvas, taken after the (asynchronous) decoding.
  const frame = drawableFrame(await sim.snapshot());
  const { width, height } = outputSize(frame, settings.scale);
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('the browser gave no 2D canvas to draw the image on');
  paint(ctx, frame, settings, settings.transparent && FORMATS.png.transparency, images);
  const blob = await new Promise<Blob | null>((resolve) =>
    canvas.toBlob(resolve, FORMATS.png.mime),
  );
  if (!blob) throw new Error('the browser could not encode the PNG');
  return { blob, frame: frame.frame };
}
