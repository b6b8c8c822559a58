/**
 * WorkerSimulation with stand-in workers: a worker that throws, reports an error or
 * stops answering is replaced by a new pair, told the current document (edits
 * included) at the frame that was shown, and the user is told; a failure that keeps
 * coming stops the animation and says so.
 */
import { afterEach, describe, expect, it } from 'vitest';
import {
  MAX_RESTARTS,
  PING_EVERY_MS,
  SILENT_LIMIT_BUSY_MS,
  SILENT_LIMIT_MS,
  WorkerSimulation,
  type WorkerHost,
  type WorkerLike,
} from '../src/editor/live/WorkerSimulation.ts';
import type { FromWorker, ToPainter, ToWorker } from '../src/editor/live/workerMessages.ts';
import { emptyFrame } from '../src/editor/live/copyFrame.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { loadExample } from './support/examples.ts';

class FakeWorker implements WorkerLike {
  received: unknown[] = [];
  onmessage: ((e: MessageEvent) => void) | null = null;
  onerror: ((e: ErrorEvent) => void) | null = null;
  terminated = false;
  postMessage(message: unknown): void {
    if (!this.terminated) this.received.push(message);
  }
  terminate(): void {
    this.terminated = true;
  }
  /** A message from this worker to the main thread. */
  say(m: FromWorker): void {
    this.onmessage?.({ data: m } as MessageEvent);
  }
  fail(message: string): void {
    this.onerror?.({ message, preventDefault() {} } as ErrorEvent);
  }
  of<T extends string>(type: T) {
    return this.received.filter((m) => (m as { type: string }).type === type) as (
      ToWorker | ToPainter
    )[];
  }
}

const sims: WorkerSimulation[] = [];
afterEach(() => {
  for (const s of sims.splice(0)) s.dispose();
});

function harness(doc = loadExample('smoke')) {
  const store = createEditorStore(doc);
  const pairs: { scene: FakeWorker; painter: FakeWorker }[] = [];
  let clock = 0;
  let tick: (() => void) | null = null;
  const host: WorkerHost = {
    createWorkers() {
      const pair = { scene: new FakeWorker(), painter: new FakeWorker() };
      pairs.push(pair);
      return pair;
    },
    now: () => clock,
    every(_ms, callback) {
      tick = callback;
      return () => (tick = null);
    },
  };
  const sim = new WorkerSimulation(store, host);
  sims.push(sim);
  let canvasLost = 0;
  sim.onCanvasLost = () => canvasLost++;
  const current = () => pairs.at(-1)!;
  return {
    store,
    sim,
    pairs,
    current,
    get canvasLost() {
      return canvasLost;
    },
    /** `ms` of time pass, the watchdog ticking every PING_EVERY_MS. */
    pass(ms: number, answer: { scene: boolean; painter: boolean }) {
      for (let t = 0; t < ms; t += PING_EVERY_MS) {
        clock += PING_EVERY_MS;
        tick?.();
        const pair = current();
        for (const from of ['scene', 'painter'] as const) {
          const w = pair[from];
          const ping = w.of('ping').at(-1) as { id: number } | undefined;
          if (answer[from] && ping) w.say({ type: 'pong', id: ping.id });
        }
      }
    },
    /** The painter reports frame `frame` of revision `revision`. */
    shows(frame: number, revision: number, asks = 0) {
      current().painter.say({
        type: 'frame',
        frame,
        steps: 1,
        simMs: 1,
        paintMs: 1,
        at: 0,
        revision,
        paintId: 0,
        draft: false,
        asks,
        copy: null,
      });
    },
    messages: () => store.getState().messages.map((m) => m.text),
  };
}

describe('WorkerSimulation', () => {
  it('gives new workers the document, edits included, at the frame shown', () => {
    const h = harness();
    expect(h.current().scene.of('doc')).toHaveLength(1);
    h.shows(120, 1);
    const brush = h.store.getState().doc.layers[0]!.brushes[0]!;
    h.store.getState().edit('Strength', cmd.setBrush(brush.id, 'strength', 2.5));
    expect(h.current().scene.of('patch')).toHaveLength(1);

    const first = h.current();
    first.scene.fail('out of memory');
    expect(first.scene.terminated && first.painter.terminated).toBe(true);
    expect(h.pairs.length).toBe(2);
    const next = h.current().scene;
    const doc = next.of('doc')[0] as Extract<ToWorker, { type: 'doc' }>;
    expect(doc.fresh).toBe(true);
    expect(doc.doc).toBe(h.store.getState().doc);
    expect(doc.doc.layers[0]!.brushes[0]!.strength).toBe(2.5);
    expect(next.of('seek')).toMatchObject([{ frame: 120 }]);
    expect(next.of('playing')).toHaveLength(1);
    expect(h.current().painter.of('port')).toHaveLength(1);
    expect(h.canvasLost).toBe(1);
    expect(h.messages().at(-1)).toMatch(/out of memory.*started again at frame 120.*as it was/);

    // Edits after the restart start from the document the new worker has.
    h.store.getState().edit('Strength', cmd.setBrush(brush.id, 'strength', 3));
    const patch = next.of('patch')[0] as Extract<ToWorker, { type: 'patch' }>;
    expect(patch.base).toBe(doc.revision);
    // Nothing more reaches the dead pair.
    expect(first.scene.received.at(-1)).toMatchObject({ type: 'patch' });
    first.scene.say({ type: 'error', message: 'late' });
    expect(h.pairs.length).toBe(2);
  });

  it('restarts on an error a worker reports, and asks again for copies under way', async () => {
    const h = harness();
    const copy = h.sim.snapshot();
    h.current().painter.say({ type: 'error', message: 'paint failed' });
    expect(h.pairs.length).toBe(2);
    const ask = h.current().scene.of('snapshot')[0] as { id: number };
    expect(ask).toBeDefined();
    const frame = emptyFrame(10, 10);
    h.current().scene.say({ type: 'snapshot', id: ask.id, frame });
    await expect(copy).resolves.toBe(frame);
  });

  it('takes a worker that stops answering for dead, not one that answers', () => {
    const h = harness();
    h.pass(3 * SILENT_LIMIT_MS, { scene: true, painter: true });
    expect(h.pairs.length).toBe(1);
    h.shows(0, 1);
    h.pass(SILENT_LIMIT_MS + 2 * PING_EVERY_MS, { scene: true, painter: false });
    expect(h.pairs.length).toBe(2);
    expect(h.messages().at(-1)).toMatch(/painter stopped answering/);
  });

  it('waits far longer while a seek or a whole document is under way', () => {
    const h = harness();
    h.shows(0, 1);
    h.sim.seek(5000);
    h.pass(SILENT_LIMIT_MS * 3, { scene: false, painter: true });
    expect(h.pairs.length).toBe(1);
    h.pass(SILENT_LIMIT_BUSY_MS, { scene: false, painter: true });
    expect(h.pairs.length).toBe(2);
  });

  it('stops restarting a failure that keeps coming, and says so', () => {
    const h = harness();
    for (let i = 0; i < MAX_RESTARTS + 1; i++) h.current().scene.fail('broken');
    expect(h.sim.restarts).toBe(MAX_RESTARTS);
    expect(h.pairs.length).toBe(MAX_RESTARTS + 1);
    expect(h.current().scene.terminated).toBe(true);
    expect(h.messages().at(-1)).toMatch(/keeps stopping.*Your work is safe/);
    // The document is the store's, untouched by all this.
    expect(h.store.getState().doc.layers.length).toBeGreaterThan(0);
  });
});
