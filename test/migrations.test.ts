import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { MIGRATIONS, migrateScene, type Migration } from '../src/core/format/migrations.ts';
import { loadScene, loadSceneWith } from '../src/core/load/loadScene.ts';
import { SCENE_VERSION } from '../src/core/format/scene.ts';

const fixture = (name: string): Record<string, unknown> =>
  JSON.parse(readFileSync(new URL(`./fixtures/scenes/${name}`, import.meta.url), 'utf8'));

const isRecord = (v: unknown): v is Record<string, unknown> =>
  typeof v === 'object' && v !== null && !Array.isArray(v);

/**
 * A made-up version 0, to exercise the mechanism until a real step exists: strokes said
 * `thickness` for `width`, the scene `size: [w, h]` for `width` and `height`. Written the
 * way real steps must be: defensive about types, copying instead of mutating.
 */
const v0to1: Migration = {
  from: 0,
  to: 1,
  description: 'strokes: thickness → width; scene: size [w, h] → width, height',
  migrate(doc) {
    const { size, ...rest } = doc;
    const out: Record<string, unknown> = { ...rest };
    if (size !== undefined) {
      if (!Array.isArray(size) || size.length !== 2) {
        return { ok: false, errors: [{ path: 'size', message: 'must be [width, height]' }] };
      }
      [out.width, out.height] = size;
    }
    if (Array.isArray(doc.layers)) {
      out.layers = doc.layers.map((layer) => {
        if (!isRecord(layer) || !Array.isArray(layer.strokes)) return layer;
        const strokes = layer.strokes.map((s) => {
          if (!isRecord(s) || !('thickness' in s)) return s;
          const { thickness, ...stroke } = s;
          return { ...stroke, width: thickness };
        });
        return { ...layer, strokes };
      });
    }
    return { ok: true, doc: out };
  },
};

describe('the real migration list', () => {
  it('is a chain of numbered steps ending at the current version', () => {
    // Each step must go up by one to the next.
    let version = MIGRATIONS.length ? MIGRATIONS[0].from : SCENE_VERSION;
    for (const step of MIGRATIONS) {
      expect(step.from).toBe(version);
      expect(step.to).toBe(version + 1);
      version = step.to;
    }
    expect(version).toBe(SCENE_VERSION);
  });
});

describe('migrateScene', () => {
  const before = fixture('v0-thickness.before.json');
  const after = fixture('v0-thickness.after.json');

  it('turns the before fixture into the after fixture, without touching its input', () => {
    const copy = structuredClone(before);
    const r = migrateScene(before, 0, [v0to1], 1);
    expect(r).toEqual({ ok: true, doc: after });
    expect(before).toEqual(copy);
  });

  it('is what loadScene runs for an older file: the result loads like the after fixture', () => {
    // The made-up step to version 1, then the real ones to this version.
    const migrated = loadSceneWith(before, [v0to1, ...MIGRATIONS]);
    expect(migrated.ok).toBe(true);
    expect(migrated).toEqual(loadScene(after));
  });

  it('chains steps in order', () => {
    const v1to2: Migration = {
      from: 1,
      to: 2,
      description: 'adds a marker',
      migrate: (doc) => ({ ok: true, doc: { ...doc, marker: 'v2' } }),
    };
    const r = migrateScene(before, 0, [v1to2, v0to1], 2);
    expect(r).toEqual({ ok: true, doc: { ...after, version: 2, marker: 'v2' } });
  });

  it('passes on the errors a step returns', () => {
    const bad = { ...before, size: 'big' };
    expect(loadSceneWith(bad, [v0to1])).toEqual({
      ok: false,
      errors: [{ path: 'size', message: 'must be [width, height]' }],
    });
  });

  it('validates what a step returns like any file', () => {
    const sloppy: Migration = {
      ...v0to1,
      migrate: (doc) => ({ ok: true, doc: { ...doc, width: -5 } }),
    };
    expect(loadSceneWith(before, [sloppy, ...MIGRATIONS])).toEqual({
      ok: false,
      errors: [{ path: 'width', message: 'must be at least 1' }],
    });
  });

  it('turns a step that throws or returns garbage into an error at version', () => {
    const throws: Migration = {
      ...v0to1,
      migrate: () => {
        throw new Error('oops');
      },
    };
    expect(migrateScene(before, 0, [throws])).toEqual({
      ok: false,
      errors: [{ path: 'version', message: 'migration from version 0 to 1 failed: oops' }],
    });
    const garbage = { ...v0to1, migrate: () => undefined } as unknown as Migration;
    expect(loadSceneWith(before, [garbage])).toEqual({
      ok: false,
      errors: [{ path: 'version', message: 'migration from version 0 to 1 gave no document' }],
    });
  });

  it('refuses versions no chain of steps reaches, and steps that do not advance', () => {
    const missing = {
      ok: false,
      errors: [
        {
          path: 'version',
          message: 'files of version 0 cannot be read by this version of Energy Brushes',
        },
      ],
    };
    expect(migrateScene(before, 0, [])).toEqual(missing);
    expect(loadScene(before)).toEqual(missing);
    const stuck: Migration = { ...v0to1, to: 0 };
    expect(migrateScene(before, 0, [stuck])).toEqual(missing);
    const overshoot: Migration = { ...v0to1, to: 5 };
    expect(migrateScene(before, 0, [overshoot])).toEqual(missing);
    expect(migrateScene(before, -3, [v0to1]).ok).toBe(false);
  });
});
