import { cloneWorld, compile, step, type Scene, type World } from '../core/index.ts';

/** Frames between two kept snapshots, at first (doubled when the budget is spent). */
export const CHECKPOINT_EVERY = 120;
/** Snapshots kept at most; a world of a large scene is a few MB. */
export const MAX_CHECKPOINTS = 24;

/**
 * Snapshots of a world at regular frames, so that a seek does not re-simulate from
 * frame 0 every time. The core is deterministic, so a world cloned at frame k and
 * stepped to n equals one compiled and stepped to n, bit for bit (test/checkpoints);
 * a snapshot is a copy of the world's state that shares its documents (cloneWorld).
 */
export class Checkpoints {
  private snapshots = new Map<number, World>();
  private every: number;

  constructor(
    private readonly scene: Scene,
    every = CHECKPOINT_EVERY,
    private readonly max = MAX_CHECKPOINTS,
  ) {
    this.every = Math.max(1, Math.floor(every));
  }

  /** Frames of the kept snapshots, ascending. */
  get frames(): number[] {
    return [...this.snapshots.keys()].sort((a, b) => a - b);
  }

  has(frame: number): boolean {
    return this.snapshots.has(frame);
  }

  /** Keeps a snapshot of `world` if its frame is due one (call after each step). */
  offer(world: World): void {
    if (world.frame % this.every !== 0 || this.snapshots.has(world.frame)) return;
    this.keep(world);
  }

  /** Keeps a snapshot of `world` whatever its frame (e.g. the loop's start). */
  keep(world: World): void {
    this.snapshots.set(world.frame, cloneWorld(world, true));
    if (this.snapshots.size > this.max) this.thin();
  }

  /**
   * A world at `frame`: `current` stepped forward when it is the nearest start, else
   * a copy of the latest snapshot at or before `frame` (or a fresh compile), stepped.
   * Snapshots due on the way are kept.
   */
  worldAt(frame: number, current: World | null = null): World {
    const target = Math.max(0, Math.floor(frame));
    let best = -1;
    for (const f of this.snapshots.keys()) if (f <= target && f > best) best = f;
    let world: World;
    if (current && current.frame <= target && current.frame >= best) world = current;
    else if (best >= 0) world = cloneWorld(this.snapshots.get(best)!);
    else world = compile(this.scene);
    while (world.frame < target) {
      step(world);
      this.offer(world);
    }
    return world;
  }

  /** Over budget: keep every other interval's snapshot (and any kept by hand at odd frames). */
  private thin(): void {
    this.every *= 2;
    for (const f of this.frames) {
      if (this.snapshots.size <= this.max) break;
      if (f % this.every !== 0) this.snapshots.delete(f);
    }
  }
}
