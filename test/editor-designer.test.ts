import { describe, expect, it } from 'vitest';
import { emptyScene, PARTICLE_PRESETS, type Scene } from '../src/core/index.ts';
import { defaultLayer } from '../src/core/format/sceneDefaults.ts';
import { addParticles, newBrush, saveParticle, addBrush } from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { Designer } from '../src/editor/designer/designer.ts';
import {
  addKeyframe,
  commitRaw,
  draftFromPreset,
  duplicateKeyframe,
  moveKeyframe,
  newDraft,
  particleIdFor,
  removeKeyframe,
  setLifetime,
  toParticle,
} from '../src/editor/designer/designDraft.ts';
import { formatDivergence } from '../src/editor/designer/formatDivergence.ts';
import {
  DEFAULT_PREVIEW_FORCES,
  keyframeIndexAt,
  previewForces,
  previewScene,
  SETTLE_FRAMES,
  startPreview,
} from '../src/editor/designer/previewScene.ts';
import { compile, frameOf, loadScene, step, type StaticForce } from '../src/core/index.ts';

function sceneWithLayer(): Scene {
  return { ...emptyScene(), layers: [defaultLayer('l1', 'Layer 1')] };
}

/** A draft whose active key-frame flows up (local +y) everywhere inside the disk. */
function upward(d = newDraft('Up')) {
  const n = d.resolution;
  const raw = new Float64Array(2 * n * n);
  for (let k = 0; k < n * n; k++) raw[2 * k + 1] = 1;
  return commitRaw(d, raw);
}

describe('design drafts', () => {
  it('key-frames: add, duplicate, reorder and remove, keeping one active', () => {
    let d = newDraft();
    d = setLifetime(d, 0, 3);
    d = addKeyframe(d);
    expect(d.keyframes.map((k) => k.lifetime)).toEqual([3, 3]);
    expect(d.active).toBe(1);
    d = setLifetime(d, 1, 7);
    d = duplicateKeyframe(d);
    expect(d.keyframes.map((k) => k.lifetime)).toEqual([3, 7, 7]);
    expect(d.keyframes[2].raw).not.toBe(d.keyframes[1].raw); // a copy, not shared
    d = setLifetime(d, 2, 9);
    d = moveKeyframe(d, -1);
    expect(d.keyframes.map((k) => k.lifetime)).toEqual([3, 9, 7]);
    expect(d.active).toBe(1);
    expect(moveKeyframe({ ...d, active: 0 }, -1).keyframes).toBe(d.keyframes);
    d = removeKeyframe(d);
    expect(d.keyframes.map((k) => k.lifetime)).toEqual([3, 7]);
    d = removeKeyframe(removeKeyframe(d));
    expect(d.keyframes).toHaveLength(1); // a particle keeps one
  });

  it('a finished sketch is projected: divergence before and after, below 1e-3 of it', () => {
    const d = draftFromPreset(PARTICLE_PRESETS[0]);
    for (const k of d.keyframes) {
      expect(k.divergenceRaw).toBeGreaterThan(1);
      expect(k.divergenceProjected).toBeLessThan(1e-3 * k.divergenceRaw);
    }
  });

  it('its particle loads as a valid scene particle', () => {
    const p = toParticle(draftFromPreset(PARTICLE_PRESETS[2]), 'ripple');
    const r = loadScene({ ...emptyScene(), particles: [p] });
    expect(r.ok).toBe(true);
    expect(p.keyframes).toHaveLength(3);
  });

  it('ids come from names, never a built-in or a taken one', () => {
    expect(particleIdFor('Hot Ember!', new Set())).toBe('hot-ember');
    expect(particleIdFor('Smoke', new Set())).toBe('smoke-2');
    expect(particleIdFor('Up', new Set(['up', 'up-2']))).toBe('up-3');
    expect(particleIdFor('  ', new Set())).toBe('particle');
  });

  it('divergences read as people write them', () => {
    expect(formatDivergence(30.94)).toBe('30.9');
    expect(formatDivergence(7.67e-5)).toBe('7.7 × 10⁻⁵');
    expect(formatDivergence(0)).toBe('0');
  });

  it('the preview scene is valid and its particle crosses the test stroke', () => {
    const p = toParticle(upward(), 'preview-particle');
    const sc = previewScene(p);
    expect(loadScene(sc).ok).toBe(true);
    const w = compile(sc);
    const y0 = w.layers[0].strokes[0].s.xy[2 * 15 + 1];
    for (let k = 0; k < 70; k++) step(w);
    // The particle travels up (−y on screen) and its field pushes along its travel.
    expect(w.layers[0].strokes[0].s.xy[2 * 15 + 1]).toBeLessThan(y0 - 1);
    expect([0, 4, 5, 12, 13].map((a) => keyframeIndexAt([5, 8], a))).toEqual([0, 0, 1, 1, 0]);
  });
});

describe('designer preview with static forces', () => {
  const particle = toParticle(upward(), 'preview-particle');
  const layerForces: StaticForce[] = [
    { id: 'g', kind: 'gravity', strength: 5, direction: [1, 0], path: [], size: 80 },
    {
      id: 'w',
      kind: 'wind',
      strength: 20,
      direction: [0, 1],
      path: [
        [0, 0],
        [900, 0],
      ],
      size: 40,
    },
    { id: 'a', kind: 'attractor', strength: 20, direction: [0, 1], path: [[400, 300]], size: 80 },
  ];
  /** The middle of the test stroke's samples, and its anchored first sample. */
  const middleAndEnd = (xy: Float64Array, count: number) => {
    const m = count >> 1;
    return { mid: [xy[2 * m], xy[2 * m + 1]], end: [xy[0], xy[1]] };
  };

  it('takes its own gravity, and the layer’s gravity forces when asked; other kinds are counted out', () => {
    expect(previewForces(DEFAULT_PREVIEW_FORCES, layerForces)).toEqual({ forces: [], leftOut: 0 });
    const own = previewForces({ ...DEFAULT_PREVIEW_FORCES, gravity: true, gravityAngle: 180 }, []);
    expect(own.forces).toEqual([
      {
        id: 'preview-gravity',
        kind: 'gravity',
        strength: 10,
        direction: [-1, 0],
        path: [],
        size: 80,
      },
    ]);
    const both = previewForces(
      { ...DEFAULT_PREVIEW_FORCES, gravity: true, layerForces: true },
      layerForces,
    );
    expect(both.forces.map((f) => [f.id, f.kind, f.direction])).toEqual([
      ['layer-g', 'gravity', [1, 0]],
      ['preview-gravity', 'gravity', [0, 1]],
    ]);
    expect(both.leftOut).toBe(2);
    // The scene with them is a valid document.
    expect(loadScene(previewScene(particle, both.forces)).ok).toBe(true);
  });

  it('without forces starts at once from the drawn stroke, as before', () => {
    const { world, start } = startPreview(previewScene(particle));
    expect(start).toBe(0);
    expect(world.frame).toBe(0);
  });

  it('under gravity, the test stroke has sagged and come to rest before the particle starts', () => {
    const { forces } = previewForces({ ...DEFAULT_PREVIEW_FORCES, gravity: true }, []);
    const sc = previewScene(particle, forces);
    const { world, start } = startPreview(sc);
    expect(start).toBe(SETTLE_FRAMES);
    const s = frameOf(world).layers[0].strokes[0];
    const { mid, end } = middleAndEnd(s.xy, s.count);
    // Anchored ends stay at the drawn height; the middle hangs well below (y down).
    expect(end[1]).toBeCloseTo(100, 6);
    expect(mid[1] - end[1]).toBeGreaterThan(10);
    // At rest: a few more frames without the particle's reach barely move it.
    const before = Array.from(s.xy.slice(0, 2 * s.count));
    const probe = compile({ ...sc, layers: sc.layers.map((l) => ({ ...l, brushes: [] })) });
    for (let i = 0; i < SETTLE_FRAMES + 10; i++) step(probe);
    const after = probe.layers[0].strokes[0].s.xy;
    let moved = 0;
    for (let i = 0; i < before.length; i++) moved = Math.max(moved, Math.abs(after[i] - before[i]));
    expect(moved).toBeLessThan(0.5);
    // The brush is in, and emits its particle on the next step.
    expect(frameOf(world).layers[0].particles).toHaveLength(0);
    step(world);
    expect(frameOf(world).layers[0].particles).toHaveLength(1);
  });

  it('sags the other way under a gravity pulling up', () => {
    const { forces } = previewForces(
      { ...DEFAULT_PREVIEW_FORCES, gravity: true, gravityAngle: -90 },
      [],
    );
    const s = frameOf(startPreview(previewScene(particle, forces)).world).layers[0].strokes[0];
    const { mid, end } = middleAndEnd(s.xy, s.count);
    expect(end[1] - mid[1]).toBeGreaterThan(10);
  });
});

describe('particle commands', () => {
  it('saveParticle adds, then replaces by id; each is undoable', () => {
    const store = createEditorStore(sceneWithLayer());
    const a = toParticle(upward(), 'up');
    store.getState().edit('Save', saveParticle(a));
    expect(store.getState().doc.particles.map((p) => p.id)).toEqual(['up']);
    store.getState().edit('Edit', saveParticle({ ...a, name: 'Upward' }));
    expect(store.getState().doc.particles).toHaveLength(1);
    expect(store.getState().doc.particles[0].name).toBe('Upward');
    store.getState().undo();
    expect(store.getState().doc.particles[0].name).toBe('Up');
    store.getState().undo();
    expect(store.getState().doc.particles).toEqual([]);
  });

  it('addParticles adds several in one step and skips ids already there', () => {
    const store = createEditorStore(sceneWithLayer());
    const a = toParticle(upward(), 'a');
    store.getState().edit('Save', saveParticle(a));
    store.getState().edit(
      'Import',
      addParticles([
        { ...a, name: 'dup' },
        { ...a, id: 'b' },
      ]),
    );
    expect(store.getState().doc.particles.map((p) => [p.id, p.name])).toEqual([
      ['a', 'Up'],
      ['b', 'Up'],
    ]);
    expect(store.getState().history.past).toHaveLength(2);
  });
});

describe('the designer and the document', () => {
  it('Save particle: one undo step, the id from its name, the brush type of new brushes', () => {
    const store = createEditorStore(sceneWithLayer());
    const designer = new Designer(store);
    designer.open(upward());
    const id = designer.saveAsNew();
    expect(id).toBe('up');
    const s = store.getState();
    expect(s.doc.particles.map((p) => p.id)).toEqual(['up']);
    expect(s.history.past.map((e) => e.label)).toEqual(['Save particle Up']);
    expect(s.brushParticle).toBe('up');
    expect(designer.draft.sourceId).toBe('up');
  });

  it('a saved design writes each change through, live; selecting a key-frame adds no step', () => {
    const store = createEditorStore(sceneWithLayer());
    const designer = new Designer(store);
    designer.open(upward());
    designer.saveAsNew();
    store.getState().edit(
      'Brush',
      addBrush(
        'l1',
        newBrush('b1', 'up', [
          [0, 0],
          [100, 0],
        ]),
      ),
    );
    designer.update(addKeyframe(designer.draft), 'Add key-frame to');
    expect(store.getState().doc.particles[0].keyframes).toHaveLength(2);
    const steps = store.getState().history.past.length;
    designer.update({ ...designer.draft, active: 0 }, 'Select key-frame');
    expect(store.getState().history.past).toHaveLength(steps);
    // Typing a name is one step however many keys.
    for (const name of ['D', 'Do', 'Dow', 'Down'])
      designer.update({ ...designer.draft, name }, 'Rename particle', 'particle-name');
    expect(store.getState().history.past).toHaveLength(steps + 1);
    expect(store.getState().doc.particles[0].name).toBe('Down');
  });

  it('undo and redo in the editor flow back into the design; undoing its save unlinks it', () => {
    const store = createEditorStore(sceneWithLayer());
    const designer = new Designer(store);
    designer.open(upward());
    designer.saveAsNew();
    designer.update(setLifetime(designer.draft, 0, 12), 'Change lifetime in');
    expect(designer.draft.keyframes[0].lifetime).toBe(12);
    store.getState().undo();
    expect(designer.draft.keyframes[0].lifetime).toBe(6);
    store.getState().redo();
    expect(designer.draft.keyframes[0].lifetime).toBe(12);
    store.getState().undo();
    store.getState().undo(); // the save
    expect(store.getState().doc.particles).toEqual([]);
    expect(designer.draft.sourceId).toBeNull();
    expect(designer.draft.keyframes[0].lifetime).toBe(6); // the design lives on, unsaved
  });

  it('an unsaved design never touches the document', () => {
    const store = createEditorStore(sceneWithLayer());
    const designer = new Designer(store);
    designer.open(newDraft());
    designer.update(upward(designer.draft));
    designer.update(addKeyframe(designer.draft));
    expect(store.getState().doc.particles).toEqual([]);
    expect(store.getState().history.past).toEqual([]);
  });
});
