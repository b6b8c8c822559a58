import type { Simulation } from '../live/Simulation.ts';

/**
 * How long a seek's frame stands for the current one if the simulation reports
 * others (ms): a step or playing may go on from it before it is ever reported alone.
 */
export const TARGET_MS = 250;

/** What the playhead uses of the simulation. */
export type SeekableSimulation = Pick<Simulation, 'frameNumber' | 'frameAsked' | 'seek'>;

/**
 * The timeline's bookkeeping of seeks: which frame the playhead stands at while a
 * seek asked by a scrub or a key is on its way. A worker answers late, and may
 * report the seek and the steps after it as one frame, so the playhead shows the
 * frame asked for until the simulation shows it, goes on from it, or, once no drag
 * holds it, TARGET_MS have passed.
 */
export class Playhead {
  /** The frame last asked for by a scrub or key, until the simulation shows it. */
  private target: number | null = null;
  /** When it was asked for (`now()`). */
  private targetAt = -Infinity;

  constructor(
    private readonly sim: SeekableSimulation,
    private readonly now: () => number = () => performance.now(),
  ) {}

  /**
   * The frame shown, or about to be: the seeks and steps on their way to the worker
   * first (they include the last seek asked for, and the steps after it), then the
   * frame a drag or key asked for, then the one reported.
   */
  current(): number {
    return this.sim.frameAsked ?? this.target ?? this.sim.frameNumber;
  }

  /** Seeks to `frame`, rounded and not before 0; returns the frame the playhead goes to. */
  seek(frame: number): number {
    const f = Math.max(0, Math.round(frame));
    this.target = f === this.sim.frameNumber ? null : f;
    this.targetAt = this.now();
    this.sim.seek(f);
    return f;
  }

  /**
   * The simulation reports `frameNumber`: returns whether the playhead follows it,
   * which it does once no seek of its own is pending. `dragging`: a drag on the
   * strip is under way, and its frame stands however long the simulation takes.
   */
  reported(dragging: boolean): boolean {
    const frame = this.sim.frameNumber;
    const stale = !dragging && this.now() - this.targetAt > TARGET_MS;
    if (this.target === frame || this.sim.frameAsked === null || stale) this.target = null;
    return this.target === null;
  }
}
