/**
 * The scene worker: the live world and the painting of the scene canvas, off the
 * main thread, so that stepping and rasterizing a large scene never holds up the
 * pointer, the panels or the stroke being drawn. The main thread sends the
 * document on each edit (patched in, as on the main thread), the play state, the
 * view; this side steps at the scene's fps with the fixed-step clock and paints
 * each new frame into the canvas it was handed.
 */
import {
  compile,
  frameOf,
  patchWorld,
  reset,
  step,
  type Scene,
  type World,
} from '../../core/index.ts';
import { createClock, restartClock, tick } from '../../playback/fixedStep.ts';
import { decodeBitmap } from '../../playback/textures.ts';
import { clampFrame } from '../../playback/playbackRange.ts';
import { paintScene, type ScenePaint } from '../canvas/paintScene.ts';
import { copyFrame, frameBuffers } from './copyFrame.ts';
import { LiveCheckpoints } from './LiveCheckpoints.ts';
import { DRAFT_SCALE, DraftChooser } from './draftPlayback.ts';
import type { FrameNeeds } from './Simulation.ts';
import type { FromWorker, ToWorker } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToWorker>) => void) | null;
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
  requestAnimationFrame?(callback: (now: number) => void): number;
}

const scope = self as unknown as WorkerScope;

let world: World | null = null;
/** The document as last received: what a seek simulates. */
let doc: Scene | null = null;
const checkpoints = new LiveCheckpoints();
/** A seek not done yet: of several in a row (a scrub), only the latest is computed. */
let seekTo: number | null = null;
let playing = false;
const clock = createClock();
let canvas: OffscreenCanvas | null = null;
let ctx: OffscreenCanvasRenderingContext2D | null = null;
let paint: ScenePaint | null = null;
/** Something other than a step changed what the canvas shows. */
let dirty = true;
let scheduled = false;
let needs: FrameNeeds = 'none';
/** The document revision received, and the one the canvas shows. */
let revision = 0;
let paintedRevision = 0;
/** The paint settings received, and the ones the canvas shows. */
let paintId = 0;
let paintedId = 0;
/** Draft playback: whether the canvas shows one, and the half-size canvas it is painted on. */
const drafts = new DraftChooser();
let paintedDraft = false;
let draftCanvas: OffscreenCanvas | null = null;
let draftCtx: OffscreenCanvasRenderingContext2D | null = null;

const bitmaps = new Map<string, ImageBitmap | 'pending' | 'failed'>();
const images = {
  get(url: string): ImageBitmap | undefined {
    const entry = bitmaps.get(url);
    if (entry === undefined) decode(url);
    return typeof entry === 'object' ? entry : undefined;
  },
};

scope.onmessage = (e: MessageEvent<ToWorker>) => {
  try {
    receive(e.data);
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};

function receive(m: ToWorker): void {
  switch (m.type) {
    case 'doc':
      revision = m.revision;
      // A scrub just before the edit happened first: the edit applies where it left off.
      if (!m.fresh) seekNow();
      doc = m.doc;
      if (world && !m.fresh) {
        patchWorld(world, m.doc);
        checkpoints.patched();
      } else {
        seekTo = null;
        world = compile(m.doc);
        checkpoints.compiled(world);
        restartClock(clock);
        announce(0, 0, 0);
      }
      forgetUnused(m.doc.layers.flatMap((l) => l.strokes.map((s) => s.texture?.image ?? '')));
      break;
    case 'playing':
      playing = m.playing;
      restartClock(clock);
      drafts.restart();
      break;
    case 'reset':
      seekTo = null;
      if (world) {
        reset(world);
        checkpoints.compiled(world);
      }
      restartClock(clock);
      announce(0, 0, 0);
      break;
    case 'step':
      seekNow();
      if (world) stepWorld(world);
      announce(1, 0, 0);
      break;
    case 'seek':
      seekTo = clampFrame(m.frame);
      break;
    case 'canvas':
      canvas = m.canvas;
      ctx = canvas.getContext('2d');
      break;
    case 'detach':
      canvas = null;
      ctx = null;
      break;
    case 'paint':
      paint = m.paint;
      paintId = m.id;
      if (canvas && (canvas.width !== m.width || canvas.height !== m.height)) {
        canvas.width = m.width;
        canvas.height = m.height;
        drafts.restart();
      }
      break;
    case 'needs':
      needs = m.needs;
      announce(0, 0, 0);
      return;
    case 'snapshot':
      // The copy shows the frame asked for last.
      if (seekNow()) {
        announce(0, 0, 0);
        schedule();
      }
      if (world) post({ type: 'snapshot', id: m.id, frame: copyFrame(frameOf(world)) });
      return;
  }
  dirty = true;
  schedule();
}

/** How long the last frame's work took, ms. */
let lastFrameMs = 0;

/** One frame of the animation, timed. */
function onFrame(now: number): void {
  scheduled = false;
  const t0 = performance.now();
  try {
    frameWork(now);
  } finally {
    lastFrameMs = performance.now() - t0;
  }
}

/** The steps real time asks for, then a paint if anything changed. */
function frameWork(now: number): void {
  if (!world) return;
  let steps = 0;
  let simMs = 0;
  const t0 = performance.now();
  const sought = seekNow();
  if (sought) simMs = performance.now() - t0;
  if (playing) {
    steps = tick(clock, now, world.scene.fps);
    const t0 = performance.now();
    for (let i = 0; i < steps; i++) stepWorld(world);
    simMs = performance.now() - t0;
    // Keep the clock running while playing, even through frames without a step.
    schedule();
  }
  if (steps === 0 && !dirty) return;
  dirty = false;
  let paintMs = 0;
  if (ctx && paint) {
    const t0 = performance.now();
    const draft = drafts.draft(paint.quality ?? 'auto', playing);
    if (draft) paintDraft(ctx, world, paint);
    else paintScene(ctx, frameOf(world), paint, images);
    paintedRevision = revision;
    paintedId = paintId;
    paintedDraft = draft;
    paintMs = performance.now() - t0;
    drafts.painted(paintMs, draft, playing);
  }
  if (steps > 0 || paintMs > 0 || sought) announce(steps, simMs, paintMs);
}

/** The scene painted at DRAFT_SCALE of the canvas's resolution, then scaled up onto it. */
function paintDraft(
  target: OffscreenCanvasRenderingContext2D,
  w: World,
  full: NonNullable<typeof paint>,
): void {
  const { width, height } = target.canvas;
  const dw = Math.max(1, Math.ceil(width * DRAFT_SCALE));
  const dh = Math.max(1, Math.ceil(height * DRAFT_SCALE));
  if (!draftCanvas) {
    draftCanvas = new OffscreenCanvas(dw, dh);
    draftCtx = draftCanvas.getContext('2d');
  }
  if (draftCanvas.width !== dw || draftCanvas.height !== dh) {
    draftCanvas.width = dw;
    draftCanvas.height = dh;
  }
  const dctx = draftCtx;
  if (!dctx) return paintScene(target, frameOf(w), full, images);
  paintScene(dctx, frameOf(w), { ...full, dpr: full.dpr * DRAFT_SCALE }, images, true);
  target.setTransform(1, 0, 0, 1, 0, 0);
  target.globalAlpha = 1;
  target.imageSmoothingEnabled = true;
  target.drawImage(draftCanvas, 0, 0, dw, dh, 0, 0, dw / DRAFT_SCALE, dh / DRAFT_SCALE);
}

function stepWorld(w: World): void {
  step(w);
  checkpoints.stepped(w);
}

/** Does the pending seek, if any; returns whether there was one. */
function seekNow(): boolean {
  if (seekTo === null || !world || !doc) return false;
  world = checkpoints.seek(world, doc, seekTo);
  seekTo = null;
  restartClock(clock);
  dirty = true;
  return true;
}

function announce(steps: number, simMs: number, paintMs: number): void {
  if (!world) return;
  const copy = needs === 'none' ? null : copyFrame(frameOf(world), needs === 'all');
  const m: FromWorker = {
    type: 'frame',
    frame: world.frame,
    steps,
    simMs,
    paintMs,
    at: performance.now(),
    revision: paintedRevision,
    paintId: paintedId,
    draft: paintedDraft,
    copy,
  };
  // The copies are this message's alone: moved, not cloned.
  scope.postMessage(m, copy ? (frameBuffers(copy) as Transferable[]) : []);
}

function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  // Dedicated workers have animation frames where OffscreenCanvas is supported. A
  // frame that took longer than a display frame goes on at once instead: waiting for
  // the next animation frame would round every slow frame up to whole display frames
  // (a 40 ms paint shown every 50 ms). The canvas commits when the task ends.
  if (lastFrameMs > 20 || typeof scope.requestAnimationFrame !== 'function') {
    setTimeout(() => onFrame(performance.now()), 0);
  } else scope.requestAnimationFrame(onFrame);
}

function decode(url: string): void {
  bitmaps.set(url, 'pending');
  decodeBitmap(url).then(
    (bitmap) => {
      bitmaps.set(url, bitmap);
      dirty = true;
      schedule();
    },
    () => {
      // Drawn without its texture, as on the main thread; not tried again.
      bitmaps.set(url, 'failed');
    },
  );
}

function forgetUnused(used: string[]): void {
  const keep = new Set(used);
  for (const [url, entry] of bitmaps) {
    if (keep.has(url)) continue;
    if (typeof entry === 'object') entry.close();
    bitmaps.delete(url);
  }
}

function post(m: FromWorker): void {
  scope.postMessage(m);
}
