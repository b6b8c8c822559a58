/**
 * The painter: the scene canvas, painted off the main thread beside the scene worker
 * that steps the world (sceneWorker.ts). Its logic is `FramePainter`; this file binds
 * it to the worker's messages.
 */
import { decodeBitmap } from '../../playback/textures.ts';
import { FramePainter } from './FramePainter.ts';
import type { FromWorker, ToPainter } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToPainter>) => void) | null;
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

const painter = new FramePainter({
  post: (m, transfer) => scope.postMessage(m, transfer),
  now: () => performance.now(),
  decode: decodeBitmap,
});

scope.onmessage = (e: MessageEvent<ToPainter>) => painter.receive(e.data);
