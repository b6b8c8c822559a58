/**
 * The export itself, as the worker runs it: simulate the document from its drawn
 * shapes (the same frames as the command line's `render`), draw each kept frame
 * with the renderer's `draw` on an OffscreenCanvas, and encode. Needs only what
 * workers have (OffscreenCanvas, createImageBitmap, fetch, WebCodecs).
 */
import { zipSync } from 'fflate';
import type { VideoCodec } from 'mediabunny';
import type { Frame, Scene } from '../../core/index.ts';
import { clipFrames, keptFrames, planClip } from '../../clip/clipFrames.ts';
import { describeLoopJump, type LoopJump } from '../../clip/loopMeter.ts';
import { describeLoop } from '../../clip/planLoop.ts';
import { createGifEncoder } from '../../export/createGifEncoder.ts';
import { isAnimated } from '../../export/formats.ts';
import { createLottieBuilder } from '../../export/lottie.ts';
import { createVideoEncoder } from '../../export/createVideoEncoder.ts';
import { draw } from '../../render/index.ts';
import { decodeBitmap, textureUrls } from '../../playback/textures.ts';
import { FORMATS, QUALITIES, outputSize, type ExportSettings } from './exportSettings.ts';

export interface ExportResult {
  bytes: Uint8Array;
  mime: string;
  extension: string;
  frames: number;
  width: number;
  height: number;
  fps: number;
  /** e.g. 'avc' for an MP4 of H.264. */
  codec: string | null;
  /** The loop's make-up and its seam, for people. */
  loop: string | null;
  /** What the format could not say (Lottie: a texture left out, and why). */
  warnings: string[];
}

export type ProgressReport = (done: number, total: number) => void;

/** Renders and encodes an animated export (GIF, MP4, WebM, PNG sequence, Lottie). */
export async function renderAnimation(
  scene: Scene,
  settings: ExportSettings,
  onProgress: ProgressReport,
): Promise<ExportResult> {
  const format = settings.format;
  if (!isAnimated(format)) {
    throw new Error(`${FORMATS[format].label} is not an animation`);
  }
  const { width, height } = outputSize(scene, settings.scale);
  const k = Math.max(1, Math.round(settings.frameStep));
  const fps = scene.fps / k;
  const clip = planClip(scene, {
    frames: Math.max(1, Math.round(settings.seconds * scene.fps)),
    start: settings.start,
    keep: k,
    loop: settings.loop,
  });
  const { loop } = clip;
  const count = keptFrames(clip);
  const transparent = settings.transparent && FORMATS[format].transparency;
  const images = await decodeTextures(scene);

  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d', { willReadFrequently: format === 'gif' });
  if (!ctx) throw new Error('this browser gives workers no 2D canvas');
  const pixels = () => ctx.getImageData(0, 0, width, height).data;
  const quality = QUALITIES.find((q) => q.value === settings.quality) ?? QUALITIES[3];

  let add: (i: number) => Promise<void>;
  let finish: () => Promise<Uint8Array>;
  let codec: string | null = null;
  /** Lottie takes the frames' shapes, not their pixels. */
  const lottie =
    format === 'lottie'
      ? createLottieBuilder({ fps, scale: settings.scale, background: !transparent, images })
      : null;
  let warnings: string[] = [];
  if (format === 'lottie') {
    add = async () => {};
    finish = async () => {
      const result = lottie!.finish();
      warnings = result.warnings;
      return new TextEncoder().encode(JSON.stringify(result.json));
    };
  } else if (format === 'gif') {
    const gif = createGifEncoder(width, height, fps, {
      palette: settings.gifPalette,
      maxColors: quality.gifColors,
      dither: settings.dither,
      transparent,
    });
    add = async () => gif.addFrame(pixels());
    finish = async () => gif.finish();
  } else if (format === 'png-sequence') {
    const files: Record<string, Uint8Array> = {};
    add = async (i) => {
      const blob = await canvas.convertToBlob({ type: FORMATS.png.mime });
      files[`frame-${String(i).padStart(4, '0')}.png`] = new Uint8Array(await blob.arrayBuffer());
    };
    // PNGs are compressed already: store them (level 0) instead of deflating again.
    finish = async () => zipSync(files, { level: 0 });
  } else {
    const { QUALITY_LOW, QUALITY_MEDIUM, QUALITY_HIGH, QUALITY_VERY_HIGH } =
      await import('mediabunny');
    const bitrate = {
      draft: QUALITY_LOW,
      good: QUALITY_MEDIUM,
      high: QUALITY_HIGH,
      best: QUALITY_VERY_HIGH,
    }[settings.quality];
    const video = await createVideoEncoder(format, width, height, fps, {
      bitrate,
      codec: (settings.videoCodec as VideoCodec | null) ?? undefined,
    });
    codec = video.codec;
    // Even sizes hand the canvas to WebCodecs as it is; odd ones are padded from pixels.
    const addCanvas = video.addCanvas;
    add = addCanvas ? () => addCanvas(canvas) : () => video.addFrame(pixels());
    finish = () => video.finish();
  }

  const frames = clipFrames(scene, clip);
  let written = 0;
  let jump: LoopJump | null;
  for (;;) {
    const next = frames.next();
    if (next.done) {
      jump = next.value;
      break;
    }
    const { frame } = next.value;
    if (lottie) lottie.add({ ...frame, background: settings.background });
    else paint(ctx, frame, settings, transparent, images);
    await add(written);
    written++;
    onProgress(written, count);
  }
  const bytes = await finish();
  return {
    bytes,
    mime: FORMATS[format].mime,
    extension: FORMATS[format].extension,
    frames: written,
    width,
    height,
    fps,
    codec,
    loop: loop && jump ? `${describeLoop(loop, scene.fps)}; ${describeLoopJump(jump)}` : null,
    warnings,
  };
}

/** One frame, drawn as the command line draws it, on the chosen background. */
export function paint(
  ctx: OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D,
  frame: Frame,
  settings: Pick<ExportSettings, 'scale' | 'background'>,
  transparent: boolean,
  images: Map<string, ImageBitmap>,
): void {
  draw(
    ctx,
    { ...frame, background: settings.background },
    {
      scale: settings.scale,
      background: !transparent,
      images,
    },
  );
}

/** Every texture as an ImageBitmap; one that fails to decode costs its texture only. */
export async function decodeTextures(scene: Scene): Promise<Map<string, ImageBitmap>> {
  const images = new Map<string, ImageBitmap>();
  await Promise.all(
    textureUrls(scene).map(async (url) => {
      try {
        images.set(url, await decodeBitmap(url));
      } catch {
        // Drawn without its texture, as on the canvas.
      }
    }),
  );
  return images;
}
