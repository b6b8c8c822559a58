/**
 * The scene worker: the live world, off the main thread, so that stepping a large
 * scene never holds up the pointer, the panels or the stroke being drawn. The main
 * thread sends the document on each edit (patched in, as on the main thread), the
 * play state, the view; this side steps at the scene's fps with the fixed-step
 * clock and sends the painter (scenePainter.ts) a copy of each new frame, one at a
 * time: while it paints one, the steps go on, and the next it is sent is the latest.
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
import { createClock, MAX_STEPS_PER_FRAME, restartClock, tick } from '../../playback/fixedStep.ts';
import { clampFrame } from '../../playback/playbackRange.ts';
import { copyFrame, frameBuffers, sampleField } from './copyFrame.ts';
import { LiveCheckpoints } from './LiveCheckpoints.ts';
import type { FrameNeeds } from './Simulation.ts';
import type {
  FrameToPaint,
  FromPainter,
  FromWorker,
  PaintSettings,
  ToWorker,
} from './workerMessages.ts';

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
/** The serial of the pending seek, and of the last seek, step or reset done. */
let seekSerial = 0;
let asksDone = 0;
let playing = false;
const clock = createClock();
let scheduled = false;
let needs: FrameNeeds = 'none';
/** The document revision received. */
let revision = 0;
/** The painter's end: frames go there, one at a time. */
let painter: MessagePort | null = null;
/**
 * A frame sent and not yet painted. One at a time: a second one waiting at the
 * painter made things worse (medium, draft: p95 41 → 53 ms), its raster then running
 * after the next frame's paint rather than between them.
 */
let inFlight = false;
/** Something changed since the last frame sent: a step, an edit, the view. */
let dirty = true;
/** Paint settings received and not yet sent on; whether the field view is on. */
let settings: PaintSettings | null = null;
let showField = false;
/** Steps, and their time, since the last frame sent. */
let steps = 0;
let simMs = 0;
/**
 * Steps real time asked for and not taken yet. They are taken one a task, the next
 * after a message to self, so that the painter's ask for a frame is answered after
 * the step under way, not after all of an animation frame's steps (up to 4 of them:
 * 20–30 ms on the medium scene, that the painter sat idle).
 */
let owed = 0;
const nextStep = new MessageChannel();
nextStep.port1.onmessage = () => {
  try {
    // A seek that came in meanwhile first: it drops what is owed, as the clock restarts.
    seekNow();
    takeStep();
    sendFrame();
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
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
        restartSteps();
      }
      break;
    case 'playing':
      playing = m.playing;
      restartSteps();
      break;
    case 'reset':
      seekTo = null;
      if (world) {
        reset(world);
        checkpoints.compiled(world);
      }
      restartSteps();
      asksDone = m.serial;
      break;
    case 'step':
      seekNow();
      if (world) stepWorld(world);
      steps++;
      asksDone = m.serial;
      break;
    case 'seek':
      seekTo = clampFrame(m.frame);
      seekSerial = m.serial;
      break;
    case 'paint':
      settings = { id: m.id, width: m.width, height: m.height, paint: m.paint };
      showField = m.paint.showField;
      break;
    case 'needs':
      needs = m.needs;
      break;
    case 'port':
      painter = m.port;
      painter.onmessage = (e: MessageEvent<FromPainter>) => fromPainter(e.data);
      break;
    case 'snapshot':
      // The copy shows the frame asked for last (and the canvas does too, soon).
      if (seekNow()) schedule();
      if (world) post({ type: 'snapshot', id: m.id, frame: copyFrame(frameOf(world)) });
      return;
  }
  dirty = true;
  schedule();
}

function fromPainter(m: FromPainter): void {
  if (m.type === 'painted') inFlight = false;
  else dirty = true;
  try {
    sendFrame();
  } catch (error) {
    post({ type: 'error', message: error instanceof Error ? error.message : String(error) });
  }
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

/** The steps real time asks for; the frame to the painter if it is free. */
function frameWork(now: number): void {
  if (!world) return;
  const t0 = performance.now();
  if (seekNow()) simMs += performance.now() - t0;
  if (playing) {
    owed = Math.min(owed + tick(clock, now, world.scene.fps), MAX_STEPS_PER_FRAME);
    takeStep();
    // Keep the clock running while playing, even through frames without a step.
    schedule();
  }
  sendFrame();
}

/** Real time counts from now: what the clock had, and the steps owed, are dropped. */
function restartSteps(): void {
  restartClock(clock);
  owed = 0;
}

/** One of the steps owed, if any; the next one after the messages waiting. */
function takeStep(): void {
  if (!world || !playing || owed === 0) return;
  const t0 = performance.now();
  stepWorld(world);
  simMs += performance.now() - t0;
  steps++;
  owed--;
  dirty = true;
  if (owed > 0) nextStep.port2.postMessage(null);
}

/** Sends the painter the current frame, if anything changed and it is not busy. */
function sendFrame(): void {
  if (!world || !painter || inFlight) return;
  // A seek asked for since the last frame is done first: its frame is the one to show.
  seekNow();
  if (!dirty) return;
  const frame = frameOf(world);
  const copy = copyFrame(frame);
  const m: FrameToPaint = {
    type: 'frame',
    frame: world.frame,
    steps,
    simMs,
    revision,
    asks: asksDone,
    settings,
    needs,
    playing,
    fps: world.scene.fps,
    copy,
    field: showField ? sampleField(frame) : null,
  };
  // Marked sent once it is: a copy that failed leaves the next frame free to go.
  painter.postMessage(m, frameBuffers(copy) as Transferable[]);
  dirty = false;
  inFlight = true;
  steps = 0;
  simMs = 0;
  settings = null;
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
  asksDone = seekSerial;
  restartSteps();
  dirty = true;
  return true;
}

function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  // A frame that took longer than a display frame goes on at once instead of waiting
  // for the next animation frame, which would round every slow frame up to whole
  // display frames. Workers without animation frames go by timers.
  if (lastFrameMs > 20 || typeof scope.requestAnimationFrame !== 'function') {
    setTimeout(() => onFrame(performance.now()), 0);
  } else scope.requestAnimationFrame(onFrame);
}

function post(m: FromWorker): void {
  scope.postMessage(m);
}
