/**
 * The scene worker's logic (LiveScene) driven by hand: display frames, owed steps and
 * the painter's answers come when the test says, so each order of events is checked
 * as it happens in the worker, without a browser or time.
 */
import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type Scene } from '../src/core/index.ts';
import { LiveScene, type PainterPort } from '../src/editor/live/LiveScene.ts';
import type { FrameSnapshot } from '../src/editor/live/copyFrame.ts';
import type {
  FrameToPaint,
  FromPainter,
  FromWorker,
  ToWorker,
} from '../src/editor/live/workerMessages.ts';
import type { ScenePaint } from '../src/editor/live/paintScene.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { loadExample } from './support/examples.ts';
import { TEST_PAINT } from './support/scenePaint.ts';

const PAINT: ScenePaint = TEST_PAINT;

/** A LiveScene with its worker faked: every callback waits in a queue the test runs. */
function harness() {
  const toMain: FromWorker[] = [];
  const painted: FrameToPaint[] = [];
  const frames: ((now: number) => void)[] = [];
  const tasks: (() => void)[] = [];
  let clock = 0;
  const scene = new LiveScene({
    post: (m) => toMain.push(m),
    now: () => clock,
    nextFrame: (callback) => frames.push(callback),
    afterMessages: (callback) => tasks.push(callback),
  });
  const port: PainterPort = {
    postMessage: (m) => painted.push(m),
    onmessage: null,
  };
  let revision = 0;
  let serial = 0;
  const h = {
    scene,
    toMain,
    painted,
    frames,
    tasks,
    send(m: ToWorker) {
      // What postMessage does to a message: a structured-clone copy.
      scene.receive(structuredClone(m));
    },
    doc(doc: Scene, fresh = false) {
      h.send({ type: 'doc', doc, revision: ++revision, fresh });
    },
    patch(change: { patches: import('immer').Patch[] }) {
      const base = revision;
      h.send({ type: 'patch', patches: change.patches, base, revision: ++revision });
    },
    seek(frame: number) {
      h.send({ type: 'seek', frame, serial: ++serial });
      return serial;
    },
    get serial() {
      return serial;
    },
    /** The painter says it painted the frame in flight. */
    painterDone(m: FromPainter = { type: 'painted' }) {
      port.onmessage?.({ data: m } as MessageEvent<FromPainter>);
    },
    /** The next display frame, `ms` after the clock's time. */
    displayFrame(ms = 0) {
      clock += ms;
      const due = frames.splice(0);
      for (const f of due) f(clock);
    },
    /** The tasks queued after the messages (owed steps). */
    runTasks() {
      while (tasks.length > 0) tasks.shift()!();
    },
    lastPainted(): FrameToPaint {
      const m = painted.at(-1);
      if (!m) throw new Error('no frame sent to the painter');
      return m;
    },
  };
  scene.receive({ type: 'port', port: port as unknown as MessagePort });
  h.send({ type: 'paint', id: 1, width: 640, height: 360, paint: PAINT });
  return h;
}

const xy = (layers: FrameSnapshot['layers'] | ReturnType<typeof frameOf>['layers']) =>
  layers.flatMap((l) => l.strokes.flatMap((s) => Array.from(s.xy.subarray(0, 2 * s.count))));

describe('LiveScene (the scene worker)', () => {
  it('sends the painter one frame at a time, and then the latest', () => {
    const h = harness();
    h.doc(loadExample('smoke'), true);
    h.send({ type: 'playing', playing: true });
    h.displayFrame();
    expect(h.painted).toHaveLength(1);
    expect(h.lastPainted().frame).toBe(0);
    // The painter is busy: steps go on, nothing more is sent.
    for (let i = 0; i < 5; i++) {
      h.displayFrame(1000 / 60);
      h.runTasks();
    }
    expect(h.painted).toHaveLength(1);
    expect(h.scene.frame).toBe(5);
    // Painted: the next frame sent is the latest, with the steps it took.
    h.painterDone();
    expect(h.painted).toHaveLength(2);
    expect(h.lastPainted().frame).toBe(5);
    expect(h.lastPainted().steps).toBe(5);
    // Nothing changed since: a painter free again is sent nothing.
    h.painterDone();
    expect(h.painted).toHaveLength(2);
  });

  it('takes owed steps one a task, answering the painter between them', () => {
    const h = harness();
    h.doc(loadExample('smoke'), true);
    h.send({ type: 'playing', playing: true });
    h.displayFrame();
    h.painterDone();
    // Four display frames' worth of time at once: four steps owed, one taken now.
    h.displayFrame((4 * 1000) / 30);
    expect(h.scene.frame).toBe(1);
    expect(h.tasks).toHaveLength(1);
    // The painter asked meanwhile: it gets frame 1, not frame 4 after all of them.
    h.painterDone();
    expect(h.lastPainted().frame).toBe(1);
    h.runTasks();
    expect(h.scene.frame).toBe(4);
    h.painterDone();
    expect(h.lastPainted().frame).toBe(4);
  });

  it('computes only the latest of several seeks, and shows what playing from 0 shows', () => {
    const doc = loadExample('smoke');
    const h = harness();
    h.doc(doc, true);
    h.displayFrame();
    h.seek(30);
    const last = h.seek(50);
    h.painterDone();
    const frame = h.lastPainted();
    expect(frame.frame).toBe(50);
    expect(frame.asks).toBe(last);
    const reference = compile(doc);
    for (let i = 0; i < 50; i++) step(reference);
    expect(xy(frame.copy.layers)).toEqual(xy(frameOf(reference).layers));
  });

  it('a seek that came in while steps were owed drops them', () => {
    const h = harness();
    h.doc(loadExample('smoke'), true);
    h.send({ type: 'playing', playing: true });
    h.displayFrame();
    h.displayFrame((4 * 1000) / 30);
    expect(h.tasks).toHaveLength(1);
    h.seek(10);
    h.runTasks();
    expect(h.scene.frame).toBe(10);
  });

  it('patches an edit in during play: the world goes on where it was', () => {
    const store = createEditorStore(loadExample('smoke'));
    const h = harness();
    h.doc(store.getState().doc, true);
    h.send({ type: 'playing', playing: true });
    h.displayFrame();
    for (let i = 0; i < 20; i++) {
      h.displayFrame(1000 / 30);
      h.runTasks();
    }
    const at = h.scene.frame;
    const brush = store.getState().doc.layers[0]!.brushes[0]!;
    const world = h.scene.liveWorld!;
    const particlesBefore = world.layers[0]!.particles.count;
    expect(particlesBefore).toBeGreaterThan(0);
    const untouched = world.layers[0]!.strokes[0]!;

    const strokeDoc = h.scene.document!.layers[0]!.strokes[0];
    store.getState().edit('Strength', cmd.setBrush(brush.id, 'strength', brush.strength * 1.5));
    h.patch(store.getState().docChange!);
    // What the edit left alone is the same object: patchWorld skips it by identity.
    expect(h.scene.document!.layers[0]!.strokes[0]).toBe(strokeDoc);
    expect(h.toMain.filter((m) => m.type === 'need-doc')).toEqual([]);
    expect(h.scene.frame).toBe(at);
    expect(h.scene.liveWorld).toBe(world);
    // The brush kept its live particles; the strokes kept their state.
    expect(world.layers[0]!.particles.count).toBe(particlesBefore);
    expect(world.layers[0]!.strokes[0]).toBe(untouched);
    expect(world.layers[0]!.brushes[0]!.doc.strength).toBe(brush.strength * 1.5);
    h.painterDone();
    expect(h.lastPainted().revision).toBe(2);
  });

  it('keeps the document equal to the main thread’s through edits, undo and redo', () => {
    const store = createEditorStore(loadExample('flag'));
    const h = harness();
    h.doc(store.getState().doc, true);
    const s = () => store.getState();
    const brush = s().doc.layers.find((l) => l.brushes.length > 0)!.brushes[0]!;
    const edits: (() => void)[] = [
      () => s().edit('Strength', cmd.setBrush(brush.id, 'strength', 2), 'drag'),
      () => s().edit('Strength', cmd.setBrush(brush.id, 'strength', 3), 'drag'),
      () => s().edit('Add layer', cmd.addLayer('l-x', 'Second')),
      () => s().undo(),
      () => s().undo(),
      () => s().redo(),
    ];
    for (const edit of edits) {
      edit();
      h.patch(s().docChange!);
      expect(h.scene.document).toEqual(s().doc);
    }
    expect(h.toMain.filter((m) => m.type === 'need-doc')).toEqual([]);
  });

  it('steps an edited document exactly as whole documents do', () => {
    const store = createEditorStore(loadExample('hair'));
    const byPatch = harness();
    const byDoc = harness();
    byPatch.doc(store.getState().doc, true);
    byDoc.doc(store.getState().doc, true);
    const brush = store.getState().doc.layers[0]!.brushes[0]!;
    for (let round = 0; round < 3; round++) {
      for (let i = 0; i < 15; i++) {
        byPatch.send({ type: 'step', serial: 0 });
        byDoc.send({ type: 'step', serial: 0 });
      }
      store.getState().edit('Speed', cmd.setBrush(brush.id, 'speed', brush.speed + round + 1));
      byPatch.patch(store.getState().docChange!);
      byDoc.doc(store.getState().doc);
    }
    for (let i = 0; i < 15; i++) {
      byPatch.send({ type: 'step', serial: 0 });
      byDoc.send({ type: 'step', serial: 0 });
    }
    const a = frameOf(byPatch.scene.liveWorld!);
    const b = frameOf(byDoc.scene.liveWorld!);
    expect(a.frame).toBe(60);
    expect(xy(a.layers)).toEqual(xy(b.layers));
  });

  it('asks for the whole document when patches do not start from its own', () => {
    const store = createEditorStore(loadExample('smoke'));
    const h = harness();
    h.doc(store.getState().doc, true);
    const brush = store.getState().doc.layers[0]!.brushes[0]!;
    store.getState().edit('Strength', cmd.setBrush(brush.id, 'strength', 2));
    const before = h.scene.document;
    h.send({ type: 'patch', patches: store.getState().docChange!.patches, base: 7, revision: 8 });
    expect(h.toMain).toEqual([{ type: 'need-doc' }]);
    expect(h.scene.document).toBe(before);
    // Patches that do not fit the document: the same answer, the document as it was.
    h.send({
      type: 'patch',
      patches: [{ op: 'replace', path: ['layers', 9, 'name'], value: 'x' }],
      base: 1,
      revision: 2,
    });
    expect(h.toMain).toEqual([{ type: 'need-doc' }, { type: 'need-doc' }]);
    expect(h.scene.document).toBe(before);
  });

  it('reports a failure to the main thread instead of dying', () => {
    const h = harness();
    h.doc(loadExample('smoke'), true);
    // A world the step cannot take: a layer whose strokes were taken away.
    (h.scene.liveWorld as unknown as { layers: unknown }).layers = null;
    h.send({ type: 'step', serial: 1 });
    expect(h.toMain.at(-1)?.type).toBe('error');
  });
});
