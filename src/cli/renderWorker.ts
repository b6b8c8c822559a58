/**
 * The render worker: simulates, draws and reads out the frames of a render (the
 * job, its first message) and posts each kept picture to the main thread, which encodes
 * and writes them. It runs at most `depth` pictures ahead of the encoder: the
 * main thread sends a credit back for each picture it has taken, with the picture's
 * buffer to fill again (so neither thread allocates and collects 2 MB a frame).
 */
import { once } from 'node:events';
import { parentPort } from 'node:worker_threads';
import { loadTextures } from './loadTextures.ts';
import { renderPictures, type PictureJob } from './renderPictures.ts';
import type { WorkerMessage } from './renderPipeline.ts';

const port = parentPort;
if (!port) throw new Error('renderWorker.ts runs as a worker thread');
const [{ job, file, depth }] = (await once(port, 'message')) as [
  { job: PictureJob; file: string; depth: number },
];

let credits = depth;
/** Buffers the main thread is done with. */
const spare: ArrayBuffer[] = [];
let wake: (() => void) | null = null;
port.on('message', (returned: ArrayBuffer) => {
  credits++;
  spare.push(returned);
  wake?.();
  wake = null;
});

const post = (m: WorkerMessage, transfer: ArrayBuffer[] = []) => port.postMessage(m, transfer);

const images = await loadTextures(job.scene, file);
post({ type: 'ready' });
const pictures = renderPictures(job, images, (done) => post({ type: 'progress', done }));
for (;;) {
  const next = await pictures.next();
  if (next.done) {
    post({ type: 'done', jump: next.value });
    break;
  }
  // Native buffers (the read-back pixels) are freed by finalizers, which run only
  // when the event loop turns; waiting for a credit turns it, and so does this.
  await new Promise((resolve) => setImmediate(resolve));
  while (credits === 0) await new Promise<void>((resolve) => (wake = resolve));
  credits--;
  // The canvas's buffers belong to the addon and cannot be transferred: copy into one
  // of ours (on this thread, which has the lighter load) and hand that over.
  const bytes = ownCopy(next.value.bytes);
  post({ type: 'picture', index: next.value.index, bytes }, [bytes.buffer]);
}
/** `data` in a transferable buffer: a spare one of its size, or a new one. */
function ownCopy(data: Uint8Array): Uint8Array<ArrayBuffer> {
  const k = spare.findIndex((b) => b.byteLength === data.length);
  const bytes = k >= 0 ? new Uint8Array(spare.splice(k, 1)[0]) : new Uint8Array(data.length);
  bytes.set(data);
  return bytes;
}

// Let the port close once the last messages are out.
port.unref();
