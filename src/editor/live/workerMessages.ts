import type { Patch } from 'immer';
import type { Scene } from '../../core/index.ts';
import type { FieldSamples, FrameSnapshot } from './copyFrame.ts';
import type { ScenePaint } from './paintScene.ts';
import type { FrameNeeds } from './Simulation.ts';

/**
 * The editor's animation runs on two workers (WorkerSimulation): the scene worker
 * (sceneWorker.ts) keeps the world and steps it; the painter (scenePainter.ts) owns
 * the scene canvas and paints the frames the scene worker sends it, one at a time,
 * over a MessageChannel of their own. Stepping and painting then take a core each.
 */

/** The backing store's size in device px and what to paint; `id` numbers the paints sent. */
export interface PaintSettings {
  id: number;
  width: number;
  height: number;
  paint: ScenePaint;
}

/** Main thread → scene worker. */
export type ToWorker =
  /**
   * The document, numbered: frames report the number of the one they show. `fresh`:
   * a document loaded whole (Open), started at frame 0 rather than patched in.
   */
  | { type: 'doc'; doc: Scene; revision: number; fresh: boolean }
  /**
   * An edit, undo or redo: immer's patches from revision `base` to `revision`. The
   * worker applies them to its copy, so what did not change keeps its identity and
   * `patchWorld` skips it; a worker without revision `base` answers `need-doc`.
   */
  | { type: 'patch'; patches: Patch[]; base: number; revision: number }
  | { type: 'playing'; playing: boolean }
  /**
   * Back to frame 0; one step; show a frame of the document, simulated from its start
   * (the timeline's scrub). `serial` numbers these requests, so that a frame can say
   * up to which one it reflects.
   */
  | { type: 'reset'; serial: number }
  | { type: 'step'; serial: number }
  | { type: 'seek'; frame: number; serial: number }
  /** What to paint; passed on to the painter with the next frame. */
  | ({ type: 'paint' } & PaintSettings)
  | { type: 'snapshot'; id: number }
  /** Whether each frame's report carries a copy of the frame, and how much of it. */
  | { type: 'needs'; needs: FrameNeeds }
  /** The scene worker's end of the channel to the painter. */
  | { type: 'port'; port: MessagePort }
  /** Are you there? Answered by a `pong` with the same id (WorkerSimulation's watchdog). */
  | { type: 'ping'; id: number };

/** Main thread → painter. */
export type ToPainter =
  /** The scene canvas, transferred; the painter paints it from then on. */
  | { type: 'canvas'; canvas: OffscreenCanvas }
  | { type: 'detach' }
  /** The painter's end of the channel to the scene worker. */
  | { type: 'port'; port: MessagePort }
  | { type: 'ping'; id: number };

/** Scene worker → painter: a frame to paint, and what to report of it. */
export interface FrameToPaint {
  type: 'frame';
  frame: number;
  /** Steps taken, and their time, since the last frame sent. */
  steps: number;
  simMs: number;
  /** The revision of the document the frame is of. */
  revision: number;
  /** The serial of the last seek, step or reset done before the frame (0: none). */
  asks: number;
  /** The paint settings, when they changed since the last frame sent. */
  settings: PaintSettings | null;
  needs: FrameNeeds;
  playing: boolean;
  /** The scene's frame rate: how often frames are due (draft playback's budget). */
  fps: number;
  copy: FrameSnapshot;
  /** The velocity field at the field view's grid points, when the view shows it. */
  field: FieldSamples | null;
}

/** Painter → scene worker. */
export type FromPainter =
  /** The frame sent was painted (or dropped): the next may come. */
  | { type: 'painted' }
  /** The canvas or a texture arrived: send the current frame again. */
  | { type: 'again' };

/** Scene worker or painter → main thread. */
export type FromWorker =
  /** From the painter, after each frame it was sent: where the animation is, what it cost. */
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
      /** The serial of the last seek, step or reset the frame reflects. */
      asks: number;
      copy: FrameSnapshot | null;
    }
  | { type: 'snapshot'; id: number; frame: FrameSnapshot }
  /** Patches did not apply: send the whole document. */
  | { type: 'need-doc' }
  /** The answer to a `ping`. */
  | { type: 'pong'; id: number }
  | { type: 'error'; message: string };
