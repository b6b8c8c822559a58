import { availableParallelism, loadavg } from 'node:os';
import { Worker } from 'node:worker_threads';
import type { LoopJump } from '../clip/loopMeter.ts';
import type { Picture, PictureJob } from './renderPictures.ts';

/** What the render worker posts, in this order: ready, then progress and pictures, then done. */
export type WorkerMessage =
  | { type: 'ready' }
  | { type: 'progress'; done: number }
  | { type: 'picture'; index: number; bytes: Uint8Array<ArrayBuffer> }
  | { type: 'done'; jump: LoopJump | null };

/**
 * Pictures the worker may run ahead of the encoder: enough to ride out an uneven
 * frame or a collection on either side, and memory stays at a few frames
 * (4 × 1.9 MB at 800×600).
 */
const QUEUE_DEPTH = 4;

/**
 * Threads `render` uses when not told: two where the machine has two cores and,
 * over the last minute, about one of them idle (load average ≤ cores − 1). With
 * every core busy the second thread only adds its start-up and the hand-offs:
 * measured here with two other jobs on both cores (load 5.5–5.9), smoke's 600-frame
 * MP4 took 10.4 s on two threads and 9.1 s on one.
 */
export function defaultThreads(): number {
  const cores = availableParallelism();
  return cores >= 2 && loadavg()[0] <= cores - 1 ? 2 : 1;
}

export interface RenderWorker {
  /**
   * Gives the worker its job: it decodes the textures and starts drawing. Resolves
   * null once it has, or why it could not start (then render on this thread
   * instead; the worker is gone).
   */
  start(job: PictureJob, file: string): Promise<string | null>;
  /**
   * The pictures, in order; returns the loop's seam measure. A picture's bytes are
   * valid until the next is asked for (they go back to the worker to be refilled).
   * Ends the worker when done or abandoned.
   */
  pictures(onFrame: (done: number) => void): AsyncGenerator<Picture, LoopJump | null, undefined>;
  /** Ends the worker (when the render fails, or needs none, before taking the pictures). */
  stop(): Promise<void>;
}

/**
 * Starts the render pipeline's second thread: a worker that simulates, draws and
 * reads out the frames (renderWorker.ts) while this thread encodes and writes
 * them. The split is where the time is: on the examples, encoding a video frame
 * takes longer than stepping, drawing and reading it out together, so a worker
 * that only simulated would save a few percent (see the commit that made this).
 * The pictures are the same bytes as renderPictures' on this thread: the same
 * code draws them from the same frames.
 *
 * The worker starts loading at once (its modules take a few hundred ms) and waits
 * for its job; until it has one it does not keep the process alive.
 */
export function startRenderWorker(): RenderWorker {
  // Built (lib/cli/renderPipeline.js), the worker is plain JavaScript; run from the
  // sources, its .mjs entry registers tsx first.
  const entry = import.meta.url.endsWith('.ts') ? './renderWorker.mjs' : './renderWorker.js';
  const worker = new Worker(new URL(entry, import.meta.url));
  worker.unref();
  const inbox: WorkerMessage[] = [];
  let failure: Error | null = null;
  let wake: (() => void) | null = null;
  const notify = () => {
    wake?.();
    wake = null;
  };
  worker.on('message', (m: WorkerMessage) => {
    inbox.push(m);
    notify();
  });
  worker.on('error', (e) => {
    failure ??= e;
    notify();
  });
  worker.on('exit', (code) => {
    failure ??= new Error(`the render worker stopped (exit code ${code})`);
    notify();
  });
  const next = async (): Promise<WorkerMessage> => {
    for (;;) {
      const m = inbox.shift();
      if (m) return m;
      if (failure) throw failure;
      await new Promise<void>((resolve) => (wake = resolve));
    }
  };
  const stop = async () => {
    await worker.terminate();
  };
  return {
    async start(job, file) {
      worker.ref();
      worker.postMessage({ job, file, depth: QUEUE_DEPTH });
      const failed = await next().then(
        (m) => (m.type === 'ready' ? null : `it sent '${m.type}' first`),
        (e: unknown) => (e instanceof Error ? e.message : String(e)),
      );
      if (failed !== null) await stop();
      return failed;
    },
    stop,
    async *pictures(onFrame) {
      try {
        for (;;) {
          const m = await next();
          if (m.type === 'progress') onFrame(m.done);
          else if (m.type === 'picture') {
            yield { index: m.index, bytes: m.bytes };
            // Taken (the sink keeps no reference to it): the worker may draw one more,
            // into the same buffer.
            worker.postMessage(m.bytes.buffer, [m.bytes.buffer]);
          } else if (m.type === 'done') return m.jump;
        }
      } finally {
        await stop();
      }
    },
  };
}
