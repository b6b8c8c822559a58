/**
 * The live animation on the main thread: a world compiled from the store's
 * document, patched (not restarted) on every edit so the animation reacts at once,
 * and stepped at the scene's fps by a fixed-step clock while playing. The editor
 * runs it in a worker instead where the browser can (WorkerSimulation); the tests
 * of the tools use this one directly.
 */
import {
  compile,
  frameOf,
  patchWorld,
  reset,
  step,
  type Frame,
  type World,
} from '../../core/index.ts';
import { createClock, restartClock, tick, type FixedStepClock } from '../../playback/fixedStep.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { clampFrame } from '../../playback/playbackRange.ts';
import { copyFrame, type FrameSnapshot } from './copyFrame.ts';
import { LiveCheckpoints } from './LiveCheckpoints.ts';
import type { Simulation } from './Simulation.ts';

export class LiveSimulation implements Simulation {
  world: World;
  private clock: FixedStepClock = createClock();
  private unsubscribe: () => void;
  private readonly listeners = new Set<() => void>();
  private readonly checkpoints = new LiveCheckpoints();

  constructor(private store: EditorStore) {
    this.world = compile(store.getState().doc);
    this.checkpoints.compiled(this.world);
    this.unsubscribe = store.subscribe((s, prev) => {
      if (s.docSerial !== prev.docSerial) {
        // Loaded whole (Open): from frame 0, compiled once (not patched, then reset).
        this.world = compile(s.doc);
        this.checkpoints.compiled(this.world);
        restartClock(this.clock);
        this.changed();
      } else if (s.doc !== prev.doc) {
        patchWorld(this.world, s.doc);
        this.checkpoints.patched();
      }
      if (s.playing !== prev.playing) restartClock(this.clock);
    });
  }

  /** Advance by the real time since the last call (ms, requestAnimationFrame's clock); returns steps taken. */
  advance(now: number): number {
    if (!this.store.getState().playing) {
      this.clock.last = null;
      return 0;
    }
    const steps = tick(this.clock, now, this.world.scene.fps);
    for (let i = 0; i < steps; i++) this.stepWorld();
    if (steps > 0) this.changed();
    return steps;
  }

  get frameNumber(): number {
    return this.world.frame;
  }

  stepOnce(): void {
    this.stepWorld();
    this.changed();
  }

  /** On this thread what is asked is done at once. */
  readonly frameAsked = null;

  seek(frame: number): void {
    this.world = this.checkpoints.seek(this.world, this.store.getState().doc, clampFrame(frame));
    restartClock(this.clock);
    this.changed();
  }

  reset(): void {
    reset(this.world);
    this.checkpoints.compiled(this.world);
    restartClock(this.clock);
    this.changed();
  }

  /** The current frame: a view on the world's arrays, valid until the next step. */
  frame(): Frame {
    return frameOf(this.world);
  }

  /** The scene is painted on this thread, in the same animation frame as the overlay. */
  whenPainted(callback: () => void): void {
    callback();
  }

  /** The live frame is always at hand here. */
  needFrames(): void {}

  snapshot(): Promise<FrameSnapshot> {
    return Promise.resolve(copyFrame(this.frame()));
  }

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  dispose(): void {
    this.unsubscribe();
  }

  private stepWorld(): void {
    step(this.world);
    this.checkpoints.stepped(this.world);
  }

  private changed(): void {
    for (const l of this.listeners) l();
  }
}
