import type { Scene, World } from '../../core/index.ts';
import { Checkpoints } from '../../playback/checkpoints.ts';

/** The editor keeps snapshots closer than the player: a scrub back costs at most this many steps. */
export const LIVE_CHECKPOINT_EVERY = 60;

/**
 * What the timeline's seek needs of the live world: the player's kept snapshots
 * (Checkpoints) of the document as it is now, so that a seek to frame n shows the
 * document simulated from its start to n, exactly what playing from frame 0 shows.
 *
 * The live world is *pure* while it is the current document compiled (or reset, or
 * sought) and stepped: its frames are then the seek's frames, and they are kept as
 * snapshots on the way. An edit patches the world where it is (as the editor does
 * when paused), so it no longer equals a fresh run of the edited document; the
 * snapshots of the old document are dropped, and the next seek runs the edited one
 * from its start (from frame 0, or from a snapshot kept since).
 */
export class LiveCheckpoints {
  private checkpoints: Checkpoints | null = null;
  private pure = false;

  /** The world was compiled from `scene` (or reset): frame 0 of the current document. */
  compiled(world: World): void {
    this.checkpoints = new Checkpoints(world.scene, LIVE_CHECKPOINT_EVERY);
    this.checkpoints.keep(world);
    this.pure = true;
  }

  /** An edit was patched into the running world. */
  patched(): void {
    this.checkpoints = null;
    this.pure = false;
  }

  /** After each step of the live world: keeps the snapshots due, while they are the document's. */
  stepped(world: World): void {
    if (this.pure) this.checkpoints?.offer(world);
  }

  /** Whether the live world's frames are the seek's (no edit since its frame 0). */
  get isPure(): boolean {
    return this.pure;
  }

  /**
   * The world at `frame` of `scene` (the current document): the live world stepped
   * on when it is pure and the nearest start, else from a snapshot or frame 0. The
   * live world may be the one returned (stepped in place) or left as it was.
   */
  seek(live: World, scene: Scene, frame: number): World {
    if (!this.checkpoints) {
      this.checkpoints = new Checkpoints(scene, LIVE_CHECKPOINT_EVERY);
    }
    const world = this.checkpoints.worldAt(frame, this.pure ? live : null);
    this.pure = true;
    return world;
  }
}
