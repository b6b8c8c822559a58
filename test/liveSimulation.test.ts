/**
 * The main-thread simulation (the editor's ?worker=0 path) follows the store: an
 * edit is patched into the running world, a document loaded whole starts at frame 0.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { compile, frameOf, loadScene, step, type Scene } from '../src/core/index.ts';
import { LiveSimulation } from '../src/editor/live/LiveSimulation.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';

function example(name: string): Scene {
  const r = loadScene(JSON.parse(readFileSync(`examples/${name}.json`, 'utf8')));
  if (!r.ok) throw new Error(`examples/${name}.json does not load`);
  return r.scene;
}

describe('LiveSimulation', () => {
  it('patches an edit in and goes on; starts an opened document at frame 0', () => {
    const store = createEditorStore(example('smoke'));
    const sim = new LiveSimulation(store);
    for (let i = 0; i < 40; i++) sim.stepOnce();
    expect(sim.frameNumber).toBe(40);

    store.getState().edit('Add layer', cmd.addLayer('l-test', 'Second'));
    expect(sim.frameNumber).toBe(40);
    expect(sim.frame().layers).toHaveLength(2);

    const fire = example('fire');
    store.getState().load(fire);
    expect(sim.frameNumber).toBe(0);
    // Exactly what the command line renders: the same positions after the same steps.
    for (let i = 0; i < 30; i++) sim.stepOnce();
    const reference = compile(fire);
    for (let i = 0; i < 30; i++) step(reference);
    const xy = (f: ReturnType<typeof frameOf>) =>
      f.layers.flatMap((l) => l.strokes.flatMap((s) => Array.from(s.xy.subarray(0, 2 * s.count))));
    expect(xy(sim.frame())).toEqual(xy(frameOf(reference)));
    sim.dispose();
  });
});
