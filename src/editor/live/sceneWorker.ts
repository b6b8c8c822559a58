/**
 * The scene worker: the live world, off the main thread, so that stepping a large
 * scene never holds up the pointer, the panels or the stroke being drawn. Its logic
 * is `LiveScene`; this file binds it to the worker's messages and clocks.
 */
import { LiveScene } from './LiveScene.ts';
import type { FromWorker, ToWorker } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToWorker>) => void) | null;
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
  requestAnimationFrame?(callback: (now: number) => void): number;
}

const scope = self as unknown as WorkerScope;

const owed: (() => void)[] = [];
const nextTask = new MessageChannel();
nextTask.port1.onmessage = () => owed.shift()?.();

const scene = new LiveScene({
  post: (m) => scope.postMessage(m),
  now: () => performance.now(),
  nextFrame(callback, soon) {
    // Workers without animation frames go by timers.
    if (soon || typeof scope.requestAnimationFrame !== 'function') {
      setTimeout(() => callback(performance.now()), 0);
    } else scope.requestAnimationFrame(callback);
  },
  afterMessages(callback) {
    owed.push(callback);
    nextTask.port2.postMessage(null);
  },
});

scope.onmessage = (e: MessageEvent<ToWorker>) => scene.receive(e.data);
