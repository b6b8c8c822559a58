import type { Scene } from '../../core/index.ts';
import type { FrameSnapshot } from './copyFrame.ts';
import type { ScenePaint } from '../canvas/paintScene.ts';
import type { FrameNeeds } from './Simulation.ts';

/** Main thread → scene worker. */
export type ToWorker =
  /**
   * The document, numbered: frames report the number of the one they show. `fresh`:
   * a document loaded whole (Open), started at frame 0 rather than patched in.
   */
  | { type: 'doc'; doc: Scene; revision: number; fresh: boolean }
  | { type: 'playing'; playing: boolean }
  | { type: 'reset' }
  | { type: 'step' }
  /** Show this frame of the document, simulated from its start (the timeline's scrub). */
  | { type: 'seek'; frame: number }
  /** The scene canvas, transferred; the worker paints it from then on. */
  | { type: 'canvas'; canvas: OffscreenCanvas }
  | { type: 'detach' }
  /** Backing store size in device px, and what to paint. */
  /** `id` numbers the paints sent, so a frame can say which one it shows. */
  | { type: 'paint'; id: number; width: number; height: number; paint: ScenePaint }
  | { type: 'snapshot'; id: number }
  /** Whether each frame's report carries a copy of the frame, and how much of it. */
  | { type: 'needs'; needs: FrameNeeds };

/** Scene worker → main thread. */
export type FromWorker =
  /** After each painted or stepped frame: where the animation is, and what it cost. */
  | {
      type: 'frame';
      frame: number;
      steps: number;
      simMs: number;
      paintMs: number;
      at: number;
      /** The revision of the document the canvas shows. */
      revision: number;
      /** The id of the paint (view and overlays) the canvas shows; 0 before the first. */
      paintId: number;
      /** Whether the canvas shows a draft (draftPlayback.ts). */
      draft: boolean;
      copy: FrameSnapshot | null;
    }
  | { type: 'snapshot'; id: number; frame: FrameSnapshot }
  | { type: 'error'; message: string };
