import { rigidityFromStrength } from './rigidityScale.ts';
import { SCENE_VERSION } from './scene.ts';
import type { SceneError } from './sceneError.ts';

export type MigrationResult =
  { ok: true; doc: Record<string, unknown> } | { ok: false; errors: SceneError[] };

/**
 * One numbered step from a format version to the next. `migrate` receives a document
 * of version `from` that nothing has validated yet (it may be missing fields or hold
 * the wrong types), must not change it, and returns the document of version `to`
 * (the runner sets its `version`) or the errors that stop it; a step that throws is
 * turned into an error too.
 */
export interface Migration {
  from: number;
  to: number;
  /** What changed, for the record: "strokes' `thickness` became `width`". */
  description: string;
  migrate(doc: Record<string, unknown>): MigrationResult;
}

/**
 * Version 2: a layer's rigidity is on an even scale (rigidityScale.ts). A version 1
 * file's value was the constraint's strength itself; it becomes the value whose
 * strength that is, so the file plays as it did. Values that are not numbers in 0..1
 * are left for the loader to report at their paths.
 */
const evenRigidity: Migration = {
  from: 1,
  to: 2,
  description: "layers' rigidity: the constraint's strength s → the even scale's r",
  migrate(doc) {
    if (!Array.isArray(doc.layers)) return { ok: true, doc };
    const layers = doc.layers.map((layer: unknown) => {
      if (typeof layer !== 'object' || layer === null || Array.isArray(layer)) return layer;
      const l = layer as Record<string, unknown>;
      // Version 1's default, for a layer that left it out.
      const s = l.rigidity === undefined ? 0.6 : l.rigidity;
      if (typeof s !== 'number' || !(s >= 0 && s <= 1)) return layer;
      return { ...l, rigidity: rigidityFromStrength(s) };
    });
    return { ok: true, doc: { ...doc, layers } };
  },
};

/**
 * The steps from every older version to the current one, in order, each with
 * before/after fixtures in test/fixtures/scenes.
 */
export const MIGRATIONS: readonly Migration[] = [evenRigidity];

/**
 * Bring a document of version `from` up to `target` through `steps`. Fails with an
 * error at `version` when no chain of steps leads there.
 */
export function migrateScene(
  doc: Record<string, unknown>,
  from: number,
  steps: readonly Migration[] = MIGRATIONS,
  target: number = SCENE_VERSION,
): MigrationResult {
  let current = doc;
  let version = from;
  // Each step must raise the version, so this ends within steps.length rounds.
  while (version < target) {
    const step = steps.find((s) => s.from === version);
    if (!step || !(step.to > step.from) || step.to > target) {
      return fail(`files of version ${version} cannot be read by this version of Energy Brushes`);
    }
    let result: MigrationResult;
    try {
      result = step.migrate(current);
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      return fail(`migration from version ${step.from} to ${step.to} failed: ${why}`);
    }
    if (result?.ok !== true) {
      return result?.ok === false && Array.isArray(result.errors) && result.errors.length > 0
        ? result
        : fail(`migration from version ${step.from} to ${step.to} gave no document`);
    }
    if (typeof result.doc !== 'object' || result.doc === null || Array.isArray(result.doc)) {
      return fail(`migration from version ${step.from} to ${step.to} gave no document`);
    }
    current = { ...result.doc, version: step.to };
    version = step.to;
  }
  return { ok: true, doc: current };
}

function fail(message: string): MigrationResult {
  return { ok: false, errors: [{ path: 'version', message }] };
}
