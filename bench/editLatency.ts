/**
 * Issue 24's edit latency: one step of a slider drag (a brush's strength) on the
 * medium scene, from the store's edit to the scene worker's world patched. The
 * worker's side is `LiveScene` itself, in this process; `structuredClone` stands for
 * postMessage (a browser clones a message the same way: serialized on one side,
 * deserialized on the other). Each step goes both ways in turns, as the editor sent
 * it before (the whole document) and as it sends it now (the edit's patches).
 */
import { performance } from 'node:perf_hooks';
import type { Scene } from '../src/core/index.ts';
import { LiveScene } from '../src/editor/live/LiveScene.ts';
import type { ToWorker } from '../src/editor/live/workerMessages.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { stats, type Stats } from './measure.ts';

interface Printer {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
  ms(value: number): string;
}

/** The figure for one slider step, main thread to worker and patchWorld. */
const TARGET_MS = 2;

function workerScene(): LiveScene {
  return new LiveScene({
    post: () => {},
    now: () => performance.now(),
    nextFrame: () => {},
    afterMessages: () => {},
  });
}

function send(scene: LiveScene, m: ToWorker): void {
  scene.receive(structuredClone(m));
}

/** Prints the table and returns the summary lines. */
export function editLatency(name: string, doc: Scene, quick: boolean, p: Printer): string[] {
  const edits = quick ? 10 : 80;
  const warm = quick ? 10 : 120;
  const store = createEditorStore(doc);
  const byDoc = workerScene();
  const byPatch = workerScene();
  let revision = 1;
  for (const s of [byDoc, byPatch]) {
    send(s, { type: 'doc', doc, revision, fresh: true });
    for (let i = 0; i < warm; i++) send(s, { type: 'step', serial: 0 });
  }
  const brush = doc.layers.flatMap((l) => l.brushes)[0];
  if (!brush) throw new Error(`${name}: no brush to drag the strength of`);
  const times = { edit: [] as number[], doc: [] as number[], patch: [] as number[] };
  for (let i = 0; i < edits; i++) {
    const strength = brush.strength * (1 + 0.01 * ((i % 20) + 1));
    const t0 = performance.now();
    store.getState().edit('Brush strength', cmd.setBrush(brush.id, 'strength', strength), 'drag');
    const t1 = performance.now();
    const { doc: now, docChange } = store.getState();
    const base = revision++;
    const ways = [
      () => send(byDoc, { type: 'doc', doc: now, revision, fresh: false }),
      () => send(byPatch, { type: 'patch', patches: docChange!.patches, base, revision }),
    ];
    // In turns, so that a change of load hits both alike.
    const order = i % 2 === 0 ? [0, 1] : [1, 0];
    for (const w of order) {
      const t = performance.now();
      ways[w]!();
      (w === 0 ? times.doc : times.patch).push(performance.now() - t);
    }
    times.edit.push(t1 - t0);
  }
  const cell = (s: Stats) => `${p.ms(s.median)} (${p.ms(s.p10)}–${p.ms(s.p90)})`;
  const edit = stats(times.edit);
  const whole = stats(times.doc);
  const patch = stats(times.patch);
  const total = edit.median + patch.median;
  p.heading(`edit latency — one slider step on ${name}, store to worker and patchWorld`);
  console.log(
    `  median (p10–p90) of ${edits} steps of a brush-strength drag; structuredClone stands for postMessage`,
  );
  p.printTable(
    ['part', 'time'],
    [
      ['edit: immer commit, main thread', cell(edit)],
      ['to the worker, the whole document', cell(whole)],
      ['to the worker, the edit’s patches', cell(patch)],
    ],
  );
  const verdict = total <= TARGET_MS ? 'met' : 'MISSED';
  console.log(
    `  edit + patches ${p.ms(total)}, target ≤ ${TARGET_MS} ms: ${verdict}; ` +
      `whole document ÷ patches ${(whole.median / patch.median).toFixed(0)}×`,
  );
  return [
    `edit ${name}: ${p.ms(total)} with patches (target ≤ ${TARGET_MS} ms: ${verdict}), ` +
      `${p.ms(edit.median + whole.median)} with the whole document`,
  ];
}
