// PLACEHOLDER being replaced by the loader helper: the signatures below are the contract.
import type { Scene } from './scene.ts';

/** One thing wrong with a document, at a JSON path such as `layers[0].strokes[2].width`. */
export interface SceneError {
  path: string;
  message: string;
}

export type LoadResult =
  | { ok: true; scene: Scene; warnings: SceneError[] }
  | { ok: false; errors: SceneError[] };

/** Validate and normalise an unknown value into a Scene; never throws. */
export function loadScene(_input: unknown): LoadResult {
  return { ok: false, errors: [{ path: '', message: 'not implemented' }] };
}

/** JSON text → loadScene; a syntax error becomes a SceneError at path ''. */
export function parseSceneText(text: string): LoadResult {
  try {
    return loadScene(JSON.parse(text));
  } catch (e) {
    return { ok: false, errors: [{ path: '', message: `not valid JSON: ${(e as Error).message}` }] };
  }
}

/** The scene as JSON text (unknown fields included). */
export function saveScene(scene: Scene): string {
  return JSON.stringify(scene, null, 2) + '\n';
}

/** `layers[0].width: must be a positive number` */
export function formatSceneError(e: SceneError): string {
  return e.path ? `${e.path}: ${e.message}` : e.message;
}
