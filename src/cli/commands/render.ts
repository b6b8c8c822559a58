import { mkdir, readdir, stat } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { clipFrames, planClip, type Clip } from '../../clip/clipFrames.ts';
import { describeLoopJump, type LoopJump } from '../../clip/loopMeter.ts';
import { describeLoop } from '../../clip/planLoop.ts';
import { createGifEncoder } from '../../export/createGifEncoder.ts';
import {
  formatFrameStep,
  MAX_OUTPUT_SIDE,
  OUTPUT_FORMATS,
  type OutputFormat,
} from '../../export/formats.ts';
import { createLottieBuilder } from '../../export/lottie.ts';
import { svgFrame } from '../../export/svgFrame.ts';
import { pngSequenceName } from '../../export/node/writePngSequence.ts';
import { printable, type Scene } from '../../core/index.ts';
import type { Io } from '../Io.ts';
import { loadTextures } from '../loadTextures.ts';
import { outputKind } from '../outputKind.ts';
import { progressBar } from '../progressBar.ts';
import { readScene } from '../readScene.ts';
import { renderPictures, type PictureJob } from '../renderPictures.ts';
import { startRenderWorker, type RenderWorker } from '../renderPipeline.ts';
import { refuseDestructiveOutput, writeFileSafely } from '../safeOutput.ts';
import { fileErrorMessage, UserError } from '../UserError.ts';

export interface RenderOptions {
  out: string;
  /** Frames to render; default 2 s at the scene's fps. */
  frames: number | null;
  /** Playback rate of the output; default the scene's fps. */
  fps: number | null;
  scale: number;
  /** A seamless loop: after a warm-up, whole periods of the brushes, the end blended into the start. */
  loop: boolean;
  /** Overwrite a scene file given as --out. */
  force: boolean;
  /** 1: all on this thread; 2 or more: frames drawn on a worker while this one encodes. */
  threads: number;
}

/** Takes each kept frame's picture (see picturesFor); `finish` writes the file. */
interface Sink {
  /** Output frame rate (GIF may thin the frames out). */
  fps: number;
  /** Frame i's picture (i 0-based); the bytes are reused once the promise settles. */
  add(bytes: Uint8Array, i: number): Promise<void>;
  finish(): Promise<void>;
}

/**
 * `render FILE --out OUT [--frames N] [--fps F] [--scale S] [--loop]`: runs the scene for
 * N frames (frame 0 is the document's shapes, then one step per frame) and
 * writes them as GIF, WebM, MP4, a PNG sequence, or a PNG of the last frame.
 * With --loop the frames are a seamless loop (see planLoop; N, if given, is rounded
 * up to whole periods), and the seam is measured and printed.
 */
export async function render(io: Io, file: string, options: RenderOptions): Promise<void> {
  const { scene, warnings } = await readScene(file);
  for (const w of warnings) io.stderr.write(`warning: ${w}\n`);
  const kind = await outputKind(options.out);
  if (OUTPUT_FORMATS[kind].animated && !sceneMoves(scene)) {
    io.stderr.write(
      `warning: ${file}: nothing in the scene moves (no running layer has an energy brush, a force or a motion), so every frame is the same picture\n`,
    );
  }
  // The worker loads while this thread checks the output and sets up the encoder;
  // it draws pictures, which vector formats do not take.
  const worker =
    options.threads >= 2 && OUTPUT_FORMATS[kind].takes !== 'frame' ? startRenderWorker() : null;
  try {
    await renderTo(io, file, scene, kind, worker, options);
  } finally {
    // Stops a worker that was not used (an error, one thread after all); one that
    // finished has stopped already.
    await worker?.stop();
  }
}

async function renderTo(
  io: Io,
  file: string,
  scene: Scene,
  kind: OutputFormat,
  worker: RenderWorker | null,
  options: RenderOptions,
): Promise<void> {
  const fps = options.fps ?? scene.fps;
  // A GIF above 50 fps keeps every k-th frame; a loop must be a whole number of those.
  const clip = planClip(scene, {
    frames: options.frames ?? undefined,
    keep: keepFor(kind, fps),
    loop: options.loop,
  });
  const { loop, frames } = clip;
  const width = Math.round(scene.width * options.scale);
  const height = Math.round(scene.height * options.scale);
  if (width < 1 || height < 1 || width > MAX_OUTPUT_SIDE || height > MAX_OUTPUT_SIDE) {
    throw new UserError(
      `--scale ${options.scale} makes a ${width}×${height} picture; each side must be 1 to ${MAX_OUTPUT_SIDE} px`,
    );
  }
  await checkWritable(options.out, kind);
  await refuseDestructiveOutput({
    input: file,
    out: options.out,
    targets: kind === 'png-sequence' ? await sequenceTargets(options.out, frames) : [options.out],
    what: OUTPUT_FORMATS[kind].noun,
    force: options.force,
  });
  const images = await loadTextures(scene, file);

  if (kind === 'lottie') {
    await renderLottie(io, scene, clip, fps, options, images);
    return;
  }
  if (kind === 'svg') {
    await renderSvg(io, scene, clip, options.out);
    return;
  }
  const job: PictureJob = {
    scene,
    clip,
    scale: options.scale,
    width,
    height,
    format: OUTPUT_FORMATS[kind].takes === 'png' ? 'png' : 'rgba',
  };
  const sink = await createSink(kind, options.out, width, height, fps);
  const progress = progressBar(io.stderr, 'render', frames);
  const onFrame = (done: number) => progress.update(done);
  let written = 0;
  let jump: LoopJump | null;
  // Without a second thread (or if the worker cannot start), all on this one.
  const failed = worker && (await worker.start(job, file));
  if (failed) {
    io.stderr.write(
      `note: rendering on one thread: the worker thread did not start (${printable(failed)})\n`,
    );
  }
  const pictures =
    worker && !failed ? worker.pictures(onFrame) : renderPictures(job, images, onFrame);
  try {
    for (;;) {
      const next = await pictures.next();
      if (next.done) {
        jump = next.value;
        break;
      }
      await sink.add(next.value.bytes, next.value.index);
      written++;
      // Native buffers (pixels read back, encoded frames) are freed by finalizers
      // that only run when the event loop turns; a loop of promise continuations
      // alone never lets it, and memory grows by a frame's worth every frame.
      await new Promise((resolve) => setImmediate(resolve));
    }
    await sink.finish();
  } finally {
    progress.end();
    // After a failed write: ends the worker (a finished generator ignores this).
    await pictures.return(null);
  }
  const what =
    kind === 'png'
      ? `frame ${frames - 1}`
      : `${written} frames at ${round2(sink.fps)} fps (${round2(written / sink.fps)} s` +
        (written < frames ? `; every ${ordinal(Math.round(frames / written))} of ${frames})` : ')');
  io.stderr.write(`wrote ${options.out}: ${what}, ${width}×${height}\n`);
  if (loop && jump) {
    io.stderr.write(`${describeLoop(loop, scene.fps)}\n${describeLoopJump(jump)}\n`);
  }
}

/** `--out x.json`: the frames baked into a Lottie animation (see export/lottie.ts). */
async function renderLottie(
  io: Io,
  scene: Scene,
  clip: Clip,
  fps: number,
  options: RenderOptions,
  images: Awaited<ReturnType<typeof loadTextures>>,
): Promise<void> {
  const { loop, frames } = clip;
  // The images give the textures their pixel size.
  const lottie = createLottieBuilder({ fps, scale: options.scale, images });
  const progress = progressBar(io.stderr, 'render', frames);
  let jump: LoopJump | null;
  try {
    const taken = clipFrames(scene, clip, (done) => progress.update(done));
    for (;;) {
      const next = taken.next();
      if (next.done) {
        jump = next.value;
        break;
      }
      lottie.add(next.value.frame);
    }
  } finally {
    progress.end();
  }
  const { json, warnings } = lottie.finish();
  for (const w of warnings) io.stderr.write(`warning: ${printable(w)}\n`);
  const bytes = new TextEncoder().encode(JSON.stringify(json));
  await writeOut(options.out, bytes);
  const seconds = frames / fps;
  io.stderr.write(
    `wrote ${options.out}: Lottie, ${frames} frames at ${round2(fps)} fps (${round2(seconds)} s), ` +
      `${json.w}×${json.h}, ${json.layers.length} layers, ${Math.round(bytes.length / 1024)} KiB ` +
      `(${Math.round(bytes.length / 1024 / seconds)} KiB per second)\n`,
  );
  if (loop && jump) {
    io.stderr.write(`${describeLoop(loop, scene.fps)}\n${describeLoopJump(jump)}\n`);
  }
}

/** `--out x.svg`: the last frame as vector paths, at the scene's size (see export/svgFrame.ts). */
async function renderSvg(io: Io, scene: Scene, clip: Clip, out: string): Promise<void> {
  const { frames } = clip;
  const progress = progressBar(io.stderr, 'render', frames);
  let svg = '';
  let textures = 0;
  try {
    // The clip keeps only its last frame. A frame is a view of the world until its
    // next step: write it out now.
    for (const { frame } of clipFrames(scene, clip, (done) => progress.update(done)))
      ({
        svg,
        skipped: { textures },
      } = svgFrame(frame));
  } finally {
    progress.end();
  }
  if (textures > 0)
    io.stderr.write(
      `warning: ${textures} textured strokes: the SVG has their fill and outline, not their picture\n`,
    );
  await writeOut(out, new TextEncoder().encode(svg));
  io.stderr.write(`wrote ${out}: frame ${frames - 1} as SVG, ${scene.width}×${scene.height}\n`);
}

/** The frames an output keeps: every frame, every k-th (a GIF above 50 fps), or only the last (a still). */
function keepFor(kind: OutputFormat, fps: number): number | 'last' {
  return OUTPUT_FORMATS[kind].animated ? formatFrameStep(kind, fps) : 'last';
}

async function createSink(
  kind: Exclude<OutputFormat, 'lottie' | 'svg'>,
  out: string,
  width: number,
  height: number,
  fps: number,
): Promise<Sink> {
  switch (kind) {
    case 'png':
      return {
        fps,
        add: (png) => writeOut(out, png),
        finish: async () => {},
      };
    case 'png-sequence':
      await mkdir(out, { recursive: true }).catch((e) => {
        throw new UserError(fileErrorMessage(e, out) ?? `${out}: ${(e as Error).message}`);
      });
      return {
        fps,
        add: (png, i) => writeOut(join(out, pngSequenceName(i)), png),
        finish: async () => {},
      };
    case 'gif': {
      // Above 50 fps keep every k-th frame, so the GIF still plays in real time.
      const keep = formatFrameStep(kind, fps);
      const gif = createGifEncoder(width, height, fps / keep);
      return {
        fps: fps / keep,
        add: async (rgba) => gif.addFrame(rgba),
        finish: () => writeOut(out, gif.finish()),
      };
    }
    case 'webm':
    case 'mp4': {
      // Loaded only for video: mediabunny and the WebCodecs addon are large.
      const { installWebCodecs } = await import('../../export/node/installWebCodecs.ts');
      const { createVideoEncoder } = await import('../../export/createVideoEncoder.ts');
      await installWebCodecs();
      const video = await createVideoEncoder(kind, width, height, fps);
      return {
        fps,
        add: (rgba) => video.addFrame(rgba),
        finish: async () => writeOut(out, await video.finish()),
      };
    }
  }
}

/** The files of the folder that a sequence of `frames` PNGs will replace (one listing, not a stat per frame). */
async function sequenceTargets(folder: string, frames: number): Promise<string[]> {
  const targets: string[] = [];
  for (const name of await readdir(folder).catch(() => [])) {
    const index = Number(/^frame-(\d+)\.png$/.exec(name)?.[1] ?? NaN);
    if (index < frames && pngSequenceName(index) === name) targets.push(join(folder, name));
  }
  return targets;
}

/** Fails before the rendering, not after it, when the output cannot be written. */
async function checkWritable(out: string, kind: OutputFormat): Promise<void> {
  // A PNG sequence's folder is created with its parents; a file needs its folder.
  if (kind === 'png-sequence') return;
  const folder = dirname(resolve(out));
  const info = await stat(folder).catch(() => null);
  if (!info?.isDirectory()) throw new UserError(`--out ${out}: folder ${folder} does not exist`);
  const existing = await stat(out).catch(() => null);
  if (existing?.isDirectory()) throw new UserError(`--out ${out}: is a folder`);
}

/** Every output goes through a temporary file, so a failed render leaves the old one whole. */
function writeOut(path: string, bytes: Uint8Array): Promise<void> {
  return writeFileSafely(path, bytes);
}

function round2(v: number): number {
  return Math.round(v * 100) / 100;
}

function ordinal(n: number): string {
  const tens = n % 100;
  const suffix = tens >= 11 && tens <= 13 ? 'th' : (['th', 'st', 'nd', 'rd'][n % 10] ?? 'th');
  return `${n}${suffix}`;
}

/** Whether anything can move: a running layer with a brush, a static force or a motion. */
export function sceneMoves(scene: Scene): boolean {
  return scene.layers.some(
    (l) => l.running && (l.brushes.length > 0 || (l.forces ?? []).length > 0 || l.motion !== null),
  );
}
