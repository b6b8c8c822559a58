import { once } from 'node:events';
import { Worker } from 'node:worker_threads';
import { compile, step, type World } from '../core/sim/world.ts';
import type { Scene } from '../core/index.ts';
import { splitLayers, withLayers } from './splitLayers.ts';
import { ASKED, DONE, QUIT, REPORT, SLOTS, type LayerPositions } from './stepProtocol.ts';

/** A worker that does not answer within this long has died (its error is reported apart). */
const STEP_TIMEOUT_MS = 60_000;

/**
 * A scene stepped on two threads (Node): its layers split in two groups of about
 * equal cost (splitLayers), one stepped here, one on a worker, each in a world of
 * its own. Same frames as one world stepping all layers: layers are independent
 * within a step, and each brush draws from its own random stream.
 */
export interface ParallelWorld {
  /** The world of the layers stepped on this thread. */
  local: World;
  /** Scene layer indices: stepped here, stepped on the worker. */
  groups: [number[], number[]];
  /** One step of every running layer; returns when both threads are done. */
  step(): void;
  /** Every layer's stroke positions, in the scene's order (tests compare them). */
  positions(): Promise<LayerPositions[]>;
  close(): Promise<void>;
}

/** Compiles the scene on both threads; resolves once the worker's world is ready. */
export async function createParallelWorld(scene: Scene): Promise<ParallelWorld> {
  const groups = splitLayers(scene);
  const control = new SharedArrayBuffer(SLOTS * 4);
  const ctrl = new Int32Array(control);
  const worker = new Worker(new URL('./stepWorker.mjs', import.meta.url), {
    workerData: { scene: withLayers(scene, groups[1]), control },
  });
  const [first] = (await once(worker, 'message')) as [unknown];
  if (first !== 'ready') throw new Error(`the step worker sent ${String(first)} first`);
  const local = compile(withLayers(scene, groups[0]));
  let asked = 0;

  const ask = (report: boolean) => {
    const k = ++asked;
    if (report) Atomics.store(ctrl, REPORT, k);
    Atomics.store(ctrl, ASKED, k);
    Atomics.notify(ctrl, ASKED);
    return k;
  };
  const awaitDone = (k: number) => {
    const start = Date.now();
    for (let d = Atomics.load(ctrl, DONE); d !== k; d = Atomics.load(ctrl, DONE)) {
      if (Atomics.wait(ctrl, DONE, d, STEP_TIMEOUT_MS) === 'timed-out') {
        if (Date.now() - start >= STEP_TIMEOUT_MS) throw new Error('the step worker stopped');
      }
    }
  };
  return {
    local,
    groups,
    step() {
      const k = ask(false);
      step(local);
      awaitDone(k);
    },
    async positions() {
      const reply = once(worker, 'message') as Promise<[{ layers: LayerPositions[] }]>;
      awaitDone(ask(true));
      const [{ layers: remote }] = await reply;
      const here: LayerPositions[] = local.layers.map((l) => ({
        id: l.doc.id,
        strokes: l.strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2)),
      }));
      const all: LayerPositions[] = new Array(scene.layers.length);
      groups[0].forEach((i, k) => (all[i] = here[k]));
      groups[1].forEach((i, k) => (all[i] = remote[k]));
      return all;
    },
    async close() {
      Atomics.store(ctrl, ASKED, QUIT);
      Atomics.notify(ctrl, ASKED);
      await worker.terminate();
    },
  };
}
