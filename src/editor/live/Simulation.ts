import type { FrameSnapshot } from './copyFrame.ts';

/**
 * The live animation as the editor's UI sees it, wherever it runs: on the main
 * thread (LiveSimulation) or in a worker (WorkerSimulation). It follows the
 * store's document and play state by itself.
 */
export type FrameNeeds = 'none' | 'brushes' | 'all';

export interface Simulation {
  /** Frames stepped since compile or the last Reset. */
  readonly frameNumber: number;
  /** The recovery tool: every stroke back to its drawn shape. */
  reset(): void;
  /** One step, whatever the clock (for stepping while paused). */
  stepOnce(): void;
  /**
   * Shows frame `frame` of the document as it is now: simulated from its start (from
   * a kept snapshot where one is), so it equals what playing from frame 0 shows
   * (LiveCheckpoints). The timeline's scrub; asynchronous in a worker, where only
   * the latest of several seeks in a row is computed.
   */
  seek(frame: number): void;
  /**
   * The frame the simulation will show once it has done what it was asked (a seek to
   * f and k steps after it: f + k), or null once the frame reported (`frameNumber`)
   * reflects all of it. A worker reports frames of its own choosing (a seek and the
   * steps after it may come as one), so what moves on from the current frame (the
   * timeline's keys) starts from here.
   */
  readonly frameAsked: number | null;
  /**
   * The frame as the tools see it: the live one on the main thread; from a worker,
   * the latest copy it sent, with what `needFrames` asked for (nothing until asked).
   */
  frame(): FrameSnapshot;
  /** What the tools need of each frame: nothing, the brushes (handles), or all. */
  needFrames(needs: FrameNeeds): void;
  /** A copy of the current frame (for tests and exports that read positions). */
  snapshot(): Promise<FrameSnapshot>;
  /**
   * Calls back once the scene canvas shows the current document: the tools keep
   * their marks of a finished gesture until then, so what was drawn never blinks.
   */
  whenPainted(callback: () => void): void;
  /** Called after each new frame (a step or a reset). */
  subscribe(listener: () => void): () => void;
  dispose(): void;
}
