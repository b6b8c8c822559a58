/**
 * The layer-step worker: steps its group of layers (a world of its own, compiled
 * from the scene with only those layers) each time the main thread asks, through
 * a shared Int32Array (stepProtocol.ts). It blocks between
 * steps, so a step costs no message, only a wake-up.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { compile, step } from '../core/sim/world.ts';
import type { Scene } from '../core/index.ts';
import { ASKED, DONE, QUIT, REPORT, type LayerPositions } from './stepProtocol.ts';

const port = parentPort;
if (!port) throw new Error('stepWorker.ts runs as a worker thread');
const { scene, control } = workerData as { scene: Scene; control: SharedArrayBuffer };
const ctrl = new Int32Array(control);
const world = compile(scene);
port.postMessage('ready');

let seen = 0;
for (;;) {
  Atomics.wait(ctrl, ASKED, seen);
  const asked = Atomics.load(ctrl, ASKED);
  if (asked === QUIT) break;
  seen = asked;
  if (Atomics.load(ctrl, REPORT) === asked) {
    const layers: LayerPositions[] = world.layers.map((l) => ({
      id: l.doc.id,
      strokes: l.strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2)),
    }));
    port.postMessage({ frame: world.frame, layers });
  } else {
    step(world);
  }
  Atomics.store(ctrl, DONE, asked);
  Atomics.notify(ctrl, DONE);
}
