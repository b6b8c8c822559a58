/**
 * The scene worker: the live world and the painting of the scene canvas, off the
 * main thread, so that stepping and rasterizing a large scene never holds up the
 * pointer, the panels or the stroke being drawn. The main thread sends the
 * document on each edit (patched in, as on the main thread), the play state, the
 * view; this side steps at the scene's fps with the fixed-step clock, and each new
 * frame is painted into the canvas it was handed: by a paint worker of its own
 * (paintWorker.ts, which holds the canvas), so that the next steps run while a frame
 * is painted, or, where no worker can be started from here, by this thread.
 */
import { compile, frameOf, patchWorld, reset, step, type World } from '../../core/index.ts';
import { MAX_STEPS_PER_FRAME, createClock, restartClock, tick } from '../../player/fixedStep.ts';
import type { ScenePaint } from '../canvas/paintScene.ts';
import { copyFrame, frameBuffers, type FrameSnapshot } from './copyFrame.ts';
import { ScenePainter } from './ScenePainter.ts';
import { sampleField } from './sampledField.ts';
import type { FrameNeeds } from './Simulation.ts';
import type { FromPainter, FromWorker, ToPainter, ToWorker } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToWorker>) => void) | null;
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
  requestAnimationFrame?(callback: (now: number) => void): number;
}

const scope = self as unknown as WorkerScope;

let world: World | null = null;
let playing = false;
const clock = createClock();
let attached = false;
let paint: ScenePaint | null = null;
/** The backing store's size, device px. */
let width = 0;
let height = 0;
/** Something other than a step changed what the canvas shows. */
let dirty = true;
let scheduled = false;
let needs: FrameNeeds = 'none';
/** The document revision received, and the one the canvas shows. */
let revision = 0;
let paintedRevision = 0;
/** Steps taken, and their time, since the last paint began: the next paint shows them. */
let pendingSteps = 0;
let pendingSimMs = 0;

/**
 * Who paints: a paint worker where this worker can start one, so that stepping and
 * painting overlap on two cores; otherwise this thread, between steps.
 */
const remote = startPainter();
const local = remote ? null : new ScenePainter(repaint);
/**
 * The paints sent to the paint worker and not answered yet, oldest first: the
 * revision and steps each shows. Two at most: the next frame waits there while the
 * painter paints one, so it never idles until this thread, busy stepping, gets to
 * send another; more would only age the frames it shows.
 */
const inFlight: { revision: number; steps: number; simMs: number; stale: boolean }[] = [];
const MAX_IN_FLIGHT = 2;

scope.onmessage = (e: MessageEvent<ToWorker>) => {
  try {
    receive(e.data);
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};

function receive(m: ToWorker): void {
  switch (m.type) {
    case 'doc': {
      revision = m.revision;
      if (world) patchWorld(world, m.doc);
      else world = compile(m.doc);
      const used = m.doc.layers.flatMap((l) => l.strokes.map((s) => s.texture?.image ?? ''));
      if (remote) toPainter({ type: 'images', used });
      else local?.forgetUnused(used);
      break;
    }
    case 'playing':
      playing = m.playing;
      restartClock(clock);
      break;
    case 'reset':
      if (world) reset(world);
      restartClock(clock);
      // The frames being painted are from before: not to be reported as where it is.
      for (const job of inFlight) job.stale = true;
      announce(0, 0, 0);
      break;
    case 'step':
      if (world) step(world);
      announce(1, 0, 0);
      break;
    case 'canvas':
      attached = true;
      if (remote) toPainter({ type: 'canvas', canvas: m.canvas }, [m.canvas]);
      else local?.attach(m.canvas);
      break;
    case 'detach':
      attached = false;
      if (remote) toPainter({ type: 'detach' });
      else local?.detach();
      break;
    case 'paint':
      paint = m.paint;
      width = m.width;
      height = m.height;
      break;
    case 'needs':
      needs = m.needs;
      announce(0, 0, 0);
      return;
    case 'snapshot':
      if (world) post({ type: 'snapshot', id: m.id, frame: copyFrame(frameOf(world)) });
      return;
  }
  repaint();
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

/** The steps real time asks for, then a paint if anything changed and the painter is free. */
function frameWork(now: number): void {
  if (!world) return;
  if (playing) {
    // At most MAX_STEPS_PER_FRAME steps per painted frame, as when one thread does
    // both: a painter that falls behind slows the animation down rather than leave
    // the steps that it cannot show to take the cores it needs.
    const steps = tick(
      clock,
      now,
      world.scene.fps,
      Math.max(0, MAX_STEPS_PER_FRAME - pendingSteps),
    );
    const t0 = performance.now();
    for (let i = 0; i < steps; i++) step(world);
    pendingSteps += steps;
    pendingSimMs += performance.now() - t0;
    // Keep the clock running while playing, even through frames without a step.
    schedule();
  }
  // While the paint worker has its fill, steps add up; its answer sends the next paint.
  if ((pendingSteps > 0 || dirty) && inFlight.length < MAX_IN_FLIGHT) startPaint();
}

/** Paints the world as it is now: here, or by handing a copy to the paint worker. */
function startPaint(): void {
  if (!world) return;
  const steps = pendingSteps;
  const simMs = pendingSimMs;
  pendingSteps = 0;
  pendingSimMs = 0;
  dirty = false;
  if (!attached || !paint) {
    if (steps > 0) announce(steps, simMs, 0);
    return;
  }
  if (local) {
    const paintMs = local.paint(frameOf(world), paint, width, height);
    if (paintMs > 0) paintedRevision = revision;
    if (steps > 0 || paintMs > 0) announce(steps, simMs, paintMs);
    return;
  }
  const frame = frameOf(world);
  const copy = copyFrame(frame);
  // The field is a function of the live particles: it travels sampled, when it is shown.
  const field = paint.showField ? sampleField(frame) : null;
  inFlight.push({ revision, steps, simMs, stale: false });
  toPainter(
    { type: 'paint', frame: copy, field, width, height, paint },
    frameBuffers(copy) as Transferable[],
  );
}

function fromPainter(m: FromPainter): void {
  switch (m.type) {
    case 'painted': {
      const job = inFlight.shift();
      if (!job) return;
      if (m.paintMs > 0) paintedRevision = job.revision;
      if (job.steps > 0 || m.paintMs > 0) {
        announce(job.steps, job.simMs, m.paintMs, job.stale ? undefined : m.frame);
      }
      // The world moved on meanwhile: send it at once, the painter has room.
      if (pendingSteps > 0 || dirty) startPaint();
      return;
    }
    case 'decoded':
      repaint();
      return;
    case 'error':
      inFlight.length = 0;
      post({ type: 'error', message: m.message });
  }
}

/**
 * Tells the main thread where the animation is and what the frame cost; with the
 * copy the tools asked for: of the frame just painted when there is one (the copy
 * the paint worker hands back), so the tools see what the canvas shows.
 */
function announce(steps: number, simMs: number, paintMs: number, painted?: FrameSnapshot): void {
  if (!world) return;
  let copy: FrameSnapshot | null = null;
  if (needs !== 'none') {
    if (!painted) copy = copyFrame(frameOf(world), needs === 'all');
    else if (needs === 'all') copy = painted;
    else copy = { ...painted, layers: painted.layers.map((l) => ({ ...l, strokes: [] })) };
  }
  const m: FromWorker = {
    type: 'frame',
    frame: painted ? painted.frame : world.frame,
    steps,
    simMs,
    paintMs,
    at: performance.now(),
    revision: paintedRevision,
    copy,
  };
  // The copies are this message's alone: moved, not cloned.
  scope.postMessage(m, copy ? (frameBuffers(copy) as Transferable[]) : []);
}

/** Something besides a step changed what the canvas should show. */
function repaint(): void {
  dirty = true;
  schedule();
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

function startPainter(): Worker | null {
  // Nested workers: Chromium 69+, Firefox, Safari 15+. Without, this thread paints.
  if (typeof Worker === 'undefined') return null;
  try {
    const w = new Worker(new URL('./paintWorker.ts', import.meta.url), {
      type: 'module',
      name: 'Energy Brushes paint',
    });
    w.onmessage = (e: MessageEvent<FromPainter>) => fromPainter(e.data);
    w.onerror = (e) => {
      inFlight.length = 0;
      post({ type: 'error', message: `painting failed: ${e.message || 'paint worker error'}` });
    };
    return w;
  } catch {
    return null;
  }
}

function toPainter(m: ToPainter, transfer: Transferable[] = []): void {
  remote?.postMessage(m, transfer);
}

function post(m: FromWorker): void {
  scope.postMessage(m);
}
