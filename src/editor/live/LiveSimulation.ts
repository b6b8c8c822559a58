/**
 * The live animation behind the editor's canvas: a world compiled from the store's
 * document, patched (not restarted) on every edit so the animation reacts at once,
 * and stepped at the scene's fps by a fixed-step clock while playing.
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
import { createClock, restartClock, tick, type FixedStepClock } from '../../player/fixedStep.ts';
import type { EditorStore } from '../state/editorStore.ts';

export class LiveSimulation {
  world: World;
  private clock: FixedStepClock = createClock();
  private unsubscribe: () => void;

  constructor(private store: EditorStore) {
    this.world = compile(store.getState().doc);
    this.unsubscribe = store.subscribe((s, prev) => {
      if (s.doc !== prev.doc) patchWorld(this.world, s.doc);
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
    for (let i = 0; i < steps; i++) step(this.world);
    return steps;
  }

  /** One step, whatever the clock (for stepping while paused). */
  stepOnce(): void {
    step(this.world);
  }

  /** The recovery tool: every stroke back to its drawn shape. */
  reset(): void {
    reset(this.world);
    restartClock(this.clock);
  }

  frame(): Frame {
    return frameOf(this.world);
  }

  dispose(): void {
    this.unsubscribe();
  }
}
