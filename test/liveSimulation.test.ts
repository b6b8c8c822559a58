/**
 * The main-thread simulation (the editor's ?worker=0 path) follows the store: an
 * edit is patched into the running world, a document loaded whole starts at frame 0.
 */
import { describe, expect, it } from 'vitest';
import { compile, frameOf, step } from '../src/core/index.ts';
import { LiveSimulation } from '../src/editor/live/LiveSimulation.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { loadExample } from './support/examples.ts';

describe('LiveSimulation', () => {
  it('patches an edit in and goes on; starts an opened document at frame 0', () => {
    const store = createEditorStore(loadExample('smoke'));
    const sim = new LiveSimulation(store);
    for (let i = 0; i < 40; i++) sim.stepOnce();
    expect(sim.frameNumber).toBe(40);

    store.getState().edit('Add layer', cmd.addLayer('l-test', 'Second'));
    expect(sim.frameNumber).toBe(40);
    expect(sim.frame().layers).toHaveLength(2);

    const fire = loadExample('fire');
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
