/**
 * The editor's undo history and its commands, without a browser: every kind of edit
 * is undone and redone exactly, slider drags merge, no-op edits leave no step, and the
 * constraint-range arithmetic and id allocation hold for random inputs.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Draft } from 'immer';
import { loadScene, type Range, type Scene } from '../src/core/index.ts';
import {
  HISTORY_LIMIT,
  commit,
  emptyHistory,
  redo,
  undo,
  type History,
} from '../src/editor/state/history.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { blankScene, newSeed } from '../src/editor/state/blankScene.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { sceneArb } from './support/sceneArb.ts';

type Recipe = (d: Draft<Scene>) => void;

/** The smoke example plus a second layer with a motion script and a custom particle. */
function baseScene(): Scene {
  const text = readFileSync(new URL('../examples/smoke.json', import.meta.url), 'utf8');
  const r = loadScene(JSON.parse(text));
  if (!r.ok) throw new Error('examples/smoke.json does not load');
  const doc = r.scene;
  const l2 = {
    ...cmd.newStroke(
      's2',
      [
        [10, 10],
        [60, 40],
        [120, 20],
      ],
      { color: '#ff0000' },
    ),
  };
  doc.layers.push({
    ...structuredClone(doc.layers[0]),
    id: 'l2',
    name: 'Second',
    motion: {
      points: [
        [0, 0, 0],
        [30, 10, -5],
      ],
      speed: 1,
    },
    strokes: [{ ...l2, anchors: [[0, 0.1]], rigid: [[0.4, 0.6]] }],
    brushes: [
      cmd.newBrush('b2', 'p1', [
        [0, 0],
        [100, 0],
      ]),
    ],
  });
  doc.particles.push({
    id: 'p1',
    name: 'Custom',
    color: '#ff00ff',
    resolution: 2,
    keyframes: [{ lifetime: 1, field: [0, 1, 0, 1, 0, 1, 0, 1] }],
  });
  // Valid as a document: what the editor would have after opening a file.
  const check = loadScene(JSON.parse(JSON.stringify(doc)));
  if (!check.ok) throw new Error(JSON.stringify(check.errors));
  return check.scene;
}

const copy = (doc: Scene): Scene => JSON.parse(JSON.stringify(doc)) as Scene;

/** Commit, undo, redo, undo again: each time exactly the document before or after. */
function undoRedoExactly(doc: Scene, label: string, recipe: Recipe): Scene {
  const before = copy(doc);
  const done = commit(doc, emptyHistory(), label, recipe);
  expect(done, `${label} should change the document`).not.toBeNull();
  const after = copy(done!.doc);
  expect(after).not.toEqual(before);
  expect(copy(doc), 'the old document is not mutated').toEqual(before);

  const undone = undo(done!.doc, done!.history)!;
  expect(undone.doc).toEqual(before);
  expect(undone.history.past).toHaveLength(0);
  expect(undone.history.future).toHaveLength(1);

  const redone = redo(undone.doc, undone.history)!;
  expect(redone.doc).toEqual(after);
  expect(undo(redone.doc, redone.history)!.doc).toEqual(before);
  return after;
}

describe('every command is undone and redone exactly', () => {
  const doc = baseScene();
  const stroke = cmd.newStroke(
    's9',
    [
      [1, 2, 0.5],
      [30, 40, 0.7],
      [60, 10, 0.2],
    ],
    {
      color: '#00ff00',
      width: 7,
    },
  );
  const cases: [string, Recipe, (after: Scene) => void][] = [
    ['addLayer', cmd.addLayer('l9', 'New'), (a) => expect(a.layers.at(-1)!.id).toBe('l9')],
    [
      'removeLayer',
      cmd.removeLayer('smoke'),
      (a) => expect(a.layers.map((l) => l.id)).toEqual(['l2']),
    ],
    ['clearLayer', cmd.clearLayer('smoke'), (a) => expect(a.layers[0].strokes).toEqual([])],
    [
      'setLayer name',
      cmd.setLayer('smoke', 'name', 'Renamed'),
      (a) => expect(a.layers[0].name).toBe('Renamed'),
    ],
    [
      'setLayer visible',
      cmd.setLayer('l2', 'visible', false),
      (a) => expect(a.layers[1].visible).toBe(false),
    ],
    [
      'setLayer running',
      cmd.setLayer('l2', 'running', false),
      (a) => expect(a.layers[1].running).toBe(false),
    ],
    [
      'setLayer stretch',
      cmd.setLayer('smoke', 'stretch', 9),
      (a) => expect(a.layers[0].stretch).toBe(9),
    ],
    [
      'setLayer rigidity',
      cmd.setLayer('smoke', 'rigidity', 0.9),
      (a) => expect(a.layers[0].rigidity).toBe(0.9),
    ],
    ['moveLayer', cmd.moveLayer('l2', 0), (a) => expect(a.layers[0].id).toBe('l2')],
    [
      'addStroke',
      cmd.addStroke('l2', stroke),
      (a) => expect(a.layers[1].strokes.at(-1)).toEqual(stroke),
    ],
    ['removeStroke', cmd.removeStroke('filament'), (a) => expect(a.layers[0].strokes).toEqual([])],
    [
      'addBrush',
      cmd.addBrush(
        'smoke',
        cmd.newBrush('b9', 'swirl', [
          [0, 0],
          [5, 5],
        ]),
      ),
      (a) => expect(a.layers[0].brushes.at(-1)!.id).toBe('b9'),
    ],
    [
      'removeBrush',
      cmd.removeBrush('rise'),
      (a) => expect(a.layers[0].brushes.map((b) => b.id)).not.toContain('rise'),
    ],
    [
      'translateBrush',
      cmd.translateBrush('b2', 5, -3),
      (a) =>
        expect(a.layers[1].brushes[0].path).toEqual([
          [5, -3],
          [105, -3],
        ]),
    ],
    [
      'setBrush speed',
      cmd.setBrush('rise', 'speed', 7),
      (a) => expect(a.layers[0].brushes[0].speed).toBe(7),
    ],
    [
      'setBrush clockwise',
      cmd.setBrush('rise', 'clockwise', false),
      (a) => expect(a.layers[0].brushes[0].clockwise).toBe(false),
    ],
    [
      'setBrush particle',
      cmd.setBrush('rise', 'particle', 'wind'),
      (a) => expect(a.layers[0].brushes[0].particle).toBe('wind'),
    ],
    [
      'setRandomness',
      cmd.setRandomness('b2', 'size', 0.5),
      (a) => expect(a.layers[1].brushes[0].randomness.size).toBe(0.5),
    ],
    [
      'setFade (new)',
      cmd.setFade('b2', 'strength', 'out', 0.3),
      (a) => expect(a.layers[1].brushes[0].fade.strength).toEqual({ in: 0, out: 0.3 }),
    ],
    [
      'setStroke color',
      cmd.setStroke('s2', 'color', '#123456'),
      (a) => expect(a.layers[1].strokes[0].color).toBe('#123456'),
    ],
    [
      'setStroke fill',
      cmd.setStroke('s2', 'fill', '#abcdef'),
      (a) => expect(a.layers[1].strokes[0].fill).toBe('#abcdef'),
    ],
    [
      'setStroke rigidBody',
      cmd.setStroke('s2', 'rigidBody', true),
      (a) => expect(a.layers[1].strokes[0].rigidBody).toBe(true),
    ],
    [
      'setStroke dynamic',
      cmd.setStroke('s2', 'dynamic', false),
      (a) => expect(a.layers[1].strokes[0].dynamic).toBe(false),
    ],
    [
      'paint anchors',
      cmd.paintConstraint('s2', 'anchors', [0.05, 0.3]),
      (a) => expect(a.layers[1].strokes[0].anchors).toEqual([[0, 0.3]]),
    ],
    [
      'paint rigid',
      cmd.paintConstraint('s2', 'rigid', [0.7, 0.9]),
      (a) =>
        expect(a.layers[1].strokes[0].rigid).toEqual([
          [0.4, 0.6],
          [0.7, 0.9],
        ]),
    ],
    [
      'erase constraints',
      cmd.paintConstraint('s2', 'erase', [0.05, 0.5]),
      (a) => {
        expect(a.layers[1].strokes[0].anchors).toEqual([[0, 0.05]]);
        expect(a.layers[1].strokes[0].rigid).toEqual([[0.5, 0.6]]);
      },
    ],
    [
      'setMotion',
      cmd.setMotion(
        'smoke',
        [
          [0, 0, 0],
          [10, 1, 1],
        ],
        2,
      ),
      (a) =>
        expect(a.layers[0].motion).toEqual({
          points: [
            [0, 0, 0],
            [10, 1, 1],
          ],
          speed: 2,
        }),
    ],
    ['setMotion null', cmd.setMotion('l2', null), (a) => expect(a.layers[1].motion).toBeNull()],
    [
      'setMotionSpeed',
      cmd.setMotionSpeed('l2', 3),
      (a) => expect(a.layers[1].motion!.speed).toBe(3),
    ],
  ];
  for (const [label, recipe, check] of cases) {
    it(label, () => check(undoRedoExactly(doc, label, recipe)));
  }

  it('a long mixed sequence undoes back to the start and redoes to the end', () => {
    let state: { doc: Scene; history: History } = { doc, history: emptyHistory() };
    const snapshots = [copy(doc)];
    for (const [label, recipe] of cases) {
      const next = commit(state.doc, state.history, label, recipe);
      if (!next) continue; // e.g. setMotionSpeed after the motion was removed
      state = next;
      snapshots.push(copy(state.doc));
    }
    expect(state.history.past).toHaveLength(snapshots.length - 1);
    for (let i = snapshots.length - 2; i >= 0; i--) {
      state = undo(state.doc, state.history)!;
      expect(state.doc).toEqual(snapshots[i]);
    }
    expect(undo(state.doc, state.history)).toBeNull();
    for (let i = 1; i < snapshots.length; i++) {
      state = redo(state.doc, state.history)!;
      expect(state.doc).toEqual(snapshots[i]);
    }
    expect(redo(state.doc, state.history)).toBeNull();
  });
});

describe('history', () => {
  const doc = baseScene();

  it('merges edits with one merge key into one step, undone back to the start', () => {
    let s = { doc, history: emptyHistory() };
    for (const v of [3, 4, 5, 6])
      s = commit(
        s.doc,
        s.history,
        'Speed',
        cmd.setBrush('rise', 'speed', v),
        'brush:rise:speed#1',
      )!;
    expect(s.history.past).toHaveLength(1);
    expect(s.doc.layers[0].brushes[0].speed).toBe(6);
    const u = undo(s.doc, s.history)!;
    expect(u.doc).toEqual(copy(doc));
    expect(redo(u.doc, u.history)!.doc).toEqual(copy(s.doc));
  });

  it('does not merge different keys, nor into a step that was undone and redone', () => {
    let s = { doc, history: emptyHistory() };
    s = commit(s.doc, s.history, 'Speed', cmd.setBrush('rise', 'speed', 5), 'k1')!;
    s = commit(s.doc, s.history, 'Size', cmd.setBrush('rise', 'size', 20), 'k2')!;
    expect(s.history.past).toHaveLength(2);
    const u = undo(s.doc, s.history)!;
    s = redo(u.doc, u.history)!;
    s = commit(s.doc, s.history, 'Size', cmd.setBrush('rise', 'size', 30), 'k2')!;
    expect(s.history.past).toHaveLength(3);
  });

  it('an edit that changes nothing adds no step and keeps the document object', () => {
    expect(
      commit(doc, emptyHistory(), 'Same', cmd.setLayer('smoke', 'name', doc.layers[0].name)),
    ).toBeNull();
    expect(commit(doc, emptyHistory(), 'Zero', cmd.translateBrush('rise', 0, 0))).toBeNull();
    expect(commit(doc, emptyHistory(), 'Gone', cmd.setBrush('nope', 'speed', 9))).toBeNull();
    const store = createEditorStore(doc);
    store
      .getState()
      .edit('Same', cmd.setStroke('filament', 'width', doc.layers[0].strokes[0].width));
    expect(store.getState().doc).toBe(doc);
    expect(store.getState().history.past).toHaveLength(0);
  });

  it('a new edit clears redo', () => {
    let s = commit(doc, emptyHistory(), 'A', cmd.setLayer('smoke', 'name', 'A'))!;
    s = undo(s.doc, s.history)!;
    expect(s.history.future).toHaveLength(1);
    s = commit(s.doc, s.history, 'B', cmd.setLayer('smoke', 'name', 'B'))!;
    expect(s.history.future).toHaveLength(0);
    expect(redo(s.doc, s.history)).toBeNull();
    expect(s.doc.layers[0].name).toBe('B');
  });

  it(`keeps the last ${HISTORY_LIMIT} steps`, () => {
    let s = { doc, history: emptyHistory() };
    const extra = 7;
    for (let i = 1; i <= HISTORY_LIMIT + extra; i++) {
      s = commit(s.doc, s.history, 'Rename', cmd.setLayer('smoke', 'name', `n${i}`))!;
    }
    expect(s.history.past).toHaveLength(HISTORY_LIMIT);
    while (s.history.past.length > 0) s = undo(s.doc, s.history)!;
    // The oldest state still reachable is the one after the dropped steps.
    expect(s.doc.layers[0].name).toBe(`n${extra}`);
    expect(s.history.future).toHaveLength(HISTORY_LIMIT);
  });

  it('undo and redo with nothing to do return null', () => {
    expect(undo(doc, emptyHistory())).toBeNull();
    expect(redo(doc, emptyHistory())).toBeNull();
  });

  it('the store keeps its selection valid across undo and redo', () => {
    const store = createEditorStore(doc);
    store.getState().edit('Add layer', cmd.addLayer('l9', 'New'));
    store.getState().set({ activeLayerId: 'l9', selectedBrushId: 'rise' });
    store.getState().edit('Delete brush', cmd.removeBrush('rise'));
    expect(store.getState().selectedBrushId).toBeNull();
    store.getState().undo();
    store.getState().undo();
    expect(store.getState().doc).toEqual(copy(doc));
    expect(store.getState().activeLayerId).not.toBe('l9');
    store.getState().redo();
    store.getState().redo();
    expect(store.getState().doc.layers.at(-1)!.id).toBe('l9');
    expect(store.getState().doc.layers[0].brushes.map((b) => b.id)).not.toContain('rise');
  });

  it('New replaces the document in one step: fresh on do, undo and redo, the old one back exactly', () => {
    const store = createEditorStore(doc);
    store.getState().edit('Add layer', cmd.addLayer('l9', 'New'));
    store.getState().set({ selectedBrushId: 'rise', activeLayerId: 'l9' });
    const before = store.getState().doc;
    const blank = blankScene(42);
    store.getState().replace('New scene', blank);
    let s = store.getState();
    expect(s.doc).toEqual(blank);
    expect(s.docSerial).toBe(1);
    expect(s.activeLayerId).toBe('l1');
    expect(s.selectedBrushId).toBeNull();
    expect(s.history.past.at(-1)).toMatchObject({ label: 'New scene', fresh: true });
    expect(s.history.past).toHaveLength(2);
    store.getState().undo();
    s = store.getState();
    expect(s.doc).toEqual(before);
    expect(s.docSerial).toBe(2);
    expect(s.activeLayerId).toBe(before.layers[0].id);
    store.getState().redo();
    expect(store.getState().doc).toEqual(blank);
    expect(store.getState().docSerial).toBe(3);
    // An ordinary edit's undo does not restart the animation.
    store.getState().edit('Add layer', cmd.addLayer('l2', 'Layer 2'));
    store.getState().undo();
    expect(store.getState().docSerial).toBe(3);
  });

  it('a blank scene loads as it is: one empty layer, the default size, its seed', () => {
    const blank = blankScene(newSeed());
    const r = loadScene(JSON.parse(JSON.stringify(blank)));
    expect(r.ok && r.scene).toEqual(blank);
    expect(blank.layers).toMatchObject([{ id: 'l1', name: 'Layer 1', strokes: [], brushes: [] }]);
    expect(blank.seed).toBeGreaterThan(0);
    expect(blank.seed).toBeLessThan(2 ** 32);
  });

  // Regressions: bugs found while writing these tests, since fixed in commands.ts.
  describe('edits that change nothing add no undo step', () => {
    it('removing something that is not there (a stale UI event)', () => {
      expect(commit(doc, emptyHistory(), 'x', cmd.removeBrush('nope'))).toBeNull();
      expect(commit(doc, emptyHistory(), 'x', cmd.removeStroke('nope'))).toBeNull();
      expect(commit(doc, emptyHistory(), 'x', cmd.removeLayer('nope'))).toBeNull();
    });
    it('clearing a layer that is already empty', () => {
      const cleared = commit(doc, emptyHistory(), 'Clear', cmd.clearLayer('smoke'))!;
      expect(commit(cleared.doc, cleared.history, 'Clear', cmd.clearLayer('smoke'))).toBeNull();
    });
    it('painting a constraint where there already is one, or erasing where there is none', () => {
      expect(
        commit(doc, emptyHistory(), 'x', cmd.paintConstraint('filament', 'anchors', [0.01, 0.02])),
      ).toBeNull();
      expect(
        commit(doc, emptyHistory(), 'x', cmd.paintConstraint('filament', 'erase', [0.4, 0.5])),
      ).toBeNull();
    });
  });

  it('a painted range outside 0..1 is clamped, so the document still loads', () => {
    const s = commit(
      doc,
      emptyHistory(),
      'Anchor',
      cmd.paintConstraint('filament', 'anchors', [-0.05, 0.2]),
    )!;
    expect(loadScene(copy(s.doc)).ok).toBe(true);
  });
});

// ---- ranges ---------------------------------------------------------------------------

const unit = fc.double({ min: 0, max: 1, noNaN: true });
const anyRange = fc.tuple(unit, unit) as fc.Arbitrary<Range>;
const ranges = fc.array(anyRange, { maxLength: 8 });

const inRanges = (rs: readonly Range[], x: number): boolean =>
  rs.some(([a, b]) => Math.min(a, b) <= x && x <= Math.max(a, b));

/** Points never within 1e-9 of an end: addRange joins ranges that close. */
const awayFromEnds = (rs: readonly Range[], x: number): boolean =>
  rs.every(([a, b]) => Math.abs(x - a) > 1e-8 && Math.abs(x - b) > 1e-8);

const wellFormed = (rs: readonly Range[]): void => {
  for (const [a, b] of rs) expect(a).toBeLessThanOrEqual(b);
  for (let i = 1; i < rs.length; i++) expect(rs[i][0]).toBeGreaterThan(rs[i - 1][1] + 1e-9);
};

describe('addRange is a union', () => {
  it('sorted, disjoint, within 0..1, and covering exactly the inputs', () => {
    fc.assert(
      fc.property(ranges, anyRange, fc.array(unit, { maxLength: 20 }), (rs, r, xs) => {
        const frozen = JSON.stringify(rs);
        const out = addRange(rs, r);
        expect(JSON.stringify(rs), 'the input is not changed').toBe(frozen);
        wellFormed(out);
        for (const [a, b] of out) {
          expect(a).toBeGreaterThanOrEqual(0);
          expect(b).toBeLessThanOrEqual(1);
        }
        const all = [...rs, r];
        for (const x of [...xs, ...all.flat()]) {
          if (inRanges(all, x)) expect(inRanges(out, x)).toBe(true);
          else if (awayFromEnds(out, x)) expect(inRanges(out, x)).toBe(false);
        }
      }),
    );
  });

  it('order does not matter, and adding a covered range changes nothing', () => {
    fc.assert(
      fc.property(ranges, anyRange, anyRange, (rs, r, q) => {
        const one = addRange(addRange(rs, r), q);
        expect(addRange(addRange(rs, q), r)).toEqual(one);
        expect(addRange(one, r)).toEqual(one);
      }),
    );
  });
});

describe('subtractRange cuts a range out', () => {
  it('keeps exactly the points outside the cut', () => {
    fc.assert(
      fc.property(ranges, anyRange, fc.array(unit, { maxLength: 20 }), (raw, r, xs) => {
        const rs = raw.reduce<Range[]>((acc, q) => addRange(acc, q), []);
        const out = subtractRange(rs, r);
        wellFormedLoose(out);
        const [lo, hi] = r[0] <= r[1] ? r : [r[1], r[0]];
        for (const x of xs) {
          if (x === lo || x === hi || !awayFromEnds(rs, x)) continue;
          expect(inRanges(out, x)).toBe(inRanges(rs, x) && !(lo < x && x < hi));
        }
        // Never grows, and leaves no zero-length crumb of a range it cut.
        for (const [a, b] of out) expect(rs.some(([c, d]) => c <= a && b <= d)).toBe(true);
        for (const [a, b] of out)
          if (!rs.some(([c, d]) => c === a && d === b)) expect(b).toBeGreaterThan(a);
      }),
    );
  });

  it('takes back an addRange of a range apart from the others', () => {
    fc.assert(
      fc.property(ranges, anyRange, (raw, r) => {
        const [lo, hi] = r[0] <= r[1] ? r : [r[1], r[0]];
        const apart = raw.filter(
          ([a, b]) => Math.max(a, b) < lo - 1e-6 || Math.min(a, b) > hi + 1e-6,
        );
        const base = apart.reduce<Range[]>((acc, q) => addRange(acc, q), []);
        expect(subtractRange(addRange(base, r), r)).toEqual(base);
      }),
    );
  });
});

/** Sorted and non-overlapping (cut pieces may touch where a zero-length cut split a range). */
function wellFormedLoose(rs: readonly Range[]): void {
  for (const [a, b] of rs) expect(a).toBeLessThanOrEqual(b);
  for (let i = 1; i < rs.length; i++) expect(rs[i][0]).toBeGreaterThanOrEqual(rs[i - 1][1]);
}

const { addRange, subtractRange } = cmd;

// ---- ids ------------------------------------------------------------------------------

describe('freshId', () => {
  it('never collides with any id in the scene, and has the prefix', () => {
    const id = fc.constantFrom('l1', 'l2', 's1', 's2', 's3', 'b1', 'b2', 'p1', 'p2', 'x', 'l10');
    fc.assert(
      fc.property(
        sceneArb,
        fc.array(id, { maxLength: 12 }),
        fc.constantFrom('l', 's', 'b', 'p'),
        (sc, extra, prefix) => {
          const doc = structuredClone(sc);
          // Sprinkle ids of every kind on every kind of object: ids are one namespace.
          extra.forEach((e, i) => {
            const l = doc.layers[i % doc.layers.length];
            if (i % 3 === 0) l.strokes.push(cmd.newStroke(e, [[0, 0]], {}));
            else if (i % 3 === 1)
              l.brushes.push(
                cmd.newBrush(e, 'wind', [
                  [0, 0],
                  [1, 1],
                ]),
              );
            else doc.particles.push({ ...doc.particles[0], id: e });
          });
          const used = new Set([
            ...doc.layers.map((l) => l.id),
            ...doc.layers.flatMap((l) => [
              ...l.strokes.map((s) => s.id),
              ...l.brushes.map((b) => b.id),
            ]),
            ...doc.particles.map((p) => p.id),
          ]);
          const fresh = cmd.freshId(doc, prefix);
          expect(fresh.startsWith(prefix)).toBe(true);
          expect(used.has(fresh)).toBe(false);
          // And the next one, after the first is used, differs again.
          doc.layers[0].strokes.push(cmd.newStroke(fresh, [[0, 0]], {}));
          const next = cmd.freshId(doc, prefix);
          expect(next).not.toBe(fresh);
          expect(used.has(next)).toBe(false);
        },
      ),
    );
  });
});
