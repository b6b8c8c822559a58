import { applyPatches, enablePatches } from 'immer';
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

enablePatches();

/** What the live scene needs of its worker: given, so that tests can drive it. */
export interface LiveSceneHost {
  /** To the main thread. */
  post(message: FromWorker): void;
  /** A clock in ms (performance.now()). */
  now(): number;
  /**
   * Calls `callback` with the time at the next display frame; `soon`: at once
   * instead (a timer), as after a frame that took longer than a display frame.
   */
  nextFrame(callback: (now: number) => void, soon: boolean): void;
  /** Calls `callback` after the messages waiting (a message to self). */
  afterMessages(callback: () => void): void;
}

/** The painter's end of the channel, as far as the live scene uses it. */
export interface PainterPort {
  postMessage(message: FrameToPaint, transfer: Transferable[]): void;
  onmessage: ((e: MessageEvent<FromPainter>) => void) | null;
}

/** A frame that took longer than this (ms) is followed at once, not at the next display frame. */
const SLOW_FRAME_MS = 20;

/**
 * The scene worker's state and logic (sceneWorker.ts binds it to the worker): the
 * live world, stepped at the scene's fps with the fixed-step clock, kept to the
 * document by the edits' patches, sought through kept snapshots; a copy of each new
 * frame goes to the painter, one at a time: while it paints one, the steps go on,
 * and the next it is sent is the latest.
 */
export class LiveScene {
  private world: World | null = null;
  /** The document as last received: what a seek simulates, what patches apply to. */
  private doc: Scene | null = null;
  private readonly checkpoints = new LiveCheckpoints();
  /** A seek not done yet: of several in a row (a scrub), only the latest is computed. */
  private seekTo: number | null = null;
  /** The serial of the pending seek, and of the last seek, step or reset done. */
  private seekSerial = 0;
  private asksDone = 0;
  private playing = false;
  private readonly clock = createClock();
  private scheduled = false;
  private needs: FrameNeeds = 'none';
  /** The document revision received. */
  private revision = 0;
  /** The painter's end: frames go there, one at a time. */
  private painter: PainterPort | null = null;
  /**
   * A frame sent and not yet painted. One at a time: a second one waiting at the
   * painter runs its raster after the next frame's paint rather than between them.
   */
  private inFlight = false;
  /** Something changed since the last frame sent: a step, an edit, the view. */
  private dirty = true;
  /** Paint settings received and not yet sent on; whether the field view is on. */
  private settings: PaintSettings | null = null;
  private showField = false;
  /** Steps, and their time, since the last frame sent. */
  private steps = 0;
  private simMs = 0;
  /**
   * Steps real time asked for and not taken yet. They are taken one a task, the next
   * after the messages waiting, so that the painter's ask for a frame is answered
   * after the step under way, not after all of a display frame's steps.
   */
  private owed = 0;
  /** How long the last frame's work took, ms. */
  private lastFrameMs = 0;

  constructor(private readonly host: LiveSceneHost) {}

  /** The frame the world is at (-1 before a document), for tests. */
  get frame(): number {
    return this.world?.frame ?? -1;
  }

  /** The document as last received, for tests; null before one. */
  get document(): Scene | null {
    return this.doc;
  }

  /** The world, for tests; null before a document. */
  get liveWorld(): World | null {
    return this.world;
  }

  /** A message from the main thread. */
  receive(m: ToWorker): void {
    this.guarded(() => this.handle(m));
  }

  private handle(m: ToWorker): void {
    switch (m.type) {
      case 'doc':
        this.revision = m.revision;
        // A scrub just before the edit happened first: the edit applies where it left off.
        if (!m.fresh) this.seekNow();
        this.setDoc(m.doc, m.fresh);
        break;
      case 'patch': {
        if (!this.doc || m.base !== this.revision) {
          // Not the document the patches start from: ask for the whole one.
          this.host.post({ type: 'need-doc' });
          return;
        }
        this.revision = m.revision;
        this.seekNow();
        let next: Scene;
        try {
          next = applyPatches(this.doc, m.patches);
        } catch {
          this.host.post({ type: 'need-doc' });
          return;
        }
        this.setDoc(next, false);
        break;
      }
      case 'playing':
        this.playing = m.playing;
        this.restartSteps();
        break;
      case 'reset':
        this.seekTo = null;
        if (this.world) {
          reset(this.world);
          this.checkpoints.compiled(this.world);
        }
        this.restartSteps();
        this.asksDone = m.serial;
        break;
      case 'step':
        this.seekNow();
        if (this.world) this.stepWorld(this.world);
        this.steps++;
        this.asksDone = m.serial;
        break;
      case 'seek':
        this.seekTo = clampFrame(m.frame);
        this.seekSerial = m.serial;
        break;
      case 'paint':
        this.settings = { id: m.id, width: m.width, height: m.height, paint: m.paint };
        this.showField = m.paint.showField;
        break;
      case 'needs':
        this.needs = m.needs;
        break;
      case 'port':
        this.connect(m.port);
        break;
      case 'ping':
        this.host.post({ type: 'pong', id: m.id });
        return;
      case 'snapshot':
        // The copy shows the frame asked for last (and the canvas does too, soon).
        if (this.seekNow()) this.schedule();
        if (this.world) {
          this.host.post({ type: 'snapshot', id: m.id, frame: copyFrame(frameOf(this.world)) });
        }
        return;
    }
    this.dirty = true;
    this.schedule();
  }

  /** The painter's end of the channel. */
  connect(port: PainterPort): void {
    this.painter = port;
    port.onmessage = (e: MessageEvent<FromPainter>) => this.fromPainter(e.data);
  }

  private fromPainter(m: FromPainter): void {
    if (m.type === 'painted') this.inFlight = false;
    else this.dirty = true;
    this.guarded(() => this.sendFrame());
  }

  /** The document is now `doc`: patched into the world, or (fresh) compiled afresh. */
  private setDoc(doc: Scene, fresh: boolean): void {
    this.doc = doc;
    if (this.world && !fresh) {
      patchWorld(this.world, doc);
      this.checkpoints.patched();
    } else {
      this.seekTo = null;
      this.world = compile(doc);
      this.checkpoints.compiled(this.world);
      this.restartSteps();
    }
  }

  /** One frame of the animation, timed. */
  private onFrame(now: number): void {
    this.scheduled = false;
    const t0 = this.host.now();
    try {
      // A failure here stops the animation, and the worker's error event says so.
      this.frameWork(now);
    } finally {
      this.lastFrameMs = this.host.now() - t0;
    }
  }

  /** The steps real time asks for; the frame to the painter if it is free. */
  private frameWork(now: number): void {
    if (!this.world) return;
    const t0 = this.host.now();
    if (this.seekNow()) this.simMs += this.host.now() - t0;
    if (this.playing) {
      this.owed = Math.min(
        this.owed + tick(this.clock, now, this.world.scene.fps),
        MAX_STEPS_PER_FRAME,
      );
      this.takeStep();
      // Keep the clock running while playing, even through frames without a step.
      this.schedule();
    }
    this.sendFrame();
  }

  /** Real time counts from now: what the clock had, and the steps owed, are dropped. */
  private restartSteps(): void {
    restartClock(this.clock);
    this.owed = 0;
  }

  /** One of the steps owed, if any; the next one after the messages waiting. */
  private takeStep(): void {
    if (!this.world || !this.playing || this.owed === 0) return;
    const t0 = this.host.now();
    this.stepWorld(this.world);
    this.simMs += this.host.now() - t0;
    this.steps++;
    this.owed--;
    this.dirty = true;
    if (this.owed > 0) this.host.afterMessages(() => this.owedStep());
  }

  private owedStep(): void {
    this.guarded(() => {
      // A seek that came in meanwhile first: it drops what is owed, as the clock restarts.
      this.seekNow();
      this.takeStep();
      this.sendFrame();
    });
  }

  /** Sends the painter the current frame, if anything changed and it is not busy. */
  private sendFrame(): void {
    if (!this.world || !this.painter || this.inFlight) return;
    // A seek asked for since the last frame is done first: its frame is the one to show.
    this.seekNow();
    if (!this.dirty) return;
    const frame = frameOf(this.world);
    const copy = copyFrame(frame);
    const m: FrameToPaint = {
      type: 'frame',
      frame: this.world.frame,
      steps: this.steps,
      simMs: this.simMs,
      revision: this.revision,
      asks: this.asksDone,
      settings: this.settings,
      needs: this.needs,
      playing: this.playing,
      fps: this.world.scene.fps,
      copy,
      field: this.showField ? sampleField(frame) : null,
    };
    // Marked sent once it is: a copy that failed leaves the next frame free to go.
    this.painter.postMessage(m, frameBuffers(copy) as Transferable[]);
    this.dirty = false;
    this.inFlight = true;
    this.steps = 0;
    this.simMs = 0;
    this.settings = null;
  }

  private stepWorld(w: World): void {
    step(w);
    this.checkpoints.stepped(w);
  }

  /** Does the pending seek, if any; returns whether there was one. */
  private seekNow(): boolean {
    if (this.seekTo === null || !this.world || !this.doc) return false;
    this.world = this.checkpoints.seek(this.world, this.doc, this.seekTo);
    this.seekTo = null;
    this.asksDone = this.seekSerial;
    this.restartSteps();
    this.dirty = true;
    return true;
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    // A frame that took longer than a display frame goes on at once instead of waiting
    // for the next display frame, which would round every slow frame up to whole ones.
    this.host.nextFrame((now) => this.onFrame(now), this.lastFrameMs > SLOW_FRAME_MS);
  }

  /** Runs `work`; a failure is reported to the main thread rather than thrown. */
  private guarded(work: () => void): void {
    try {
      work();
    } catch (error) {
      this.host.post({
        type: 'error',
        message: error instanceof Error ? error.message : String(error),
      });
    }
  }
}
