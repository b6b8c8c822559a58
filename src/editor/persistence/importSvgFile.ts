/**
 * Import: an SVG drawing's layers added to the scene, fitted to its size, as one
 * undoable edit (from the top bar's Import, or a file dropped on the canvas). A file
 * the importer refuses says why and changes nothing; what it converted or skipped
 * is listed in the note that says what was imported.
 */
import { importSvg, SvgError } from '../../import/importSvg.ts';
import { addImportedLayers } from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { errorText, pickWithInput } from './sceneFile.ts';

/** Bigger files are refused before they are read (the importer reads at most 16 MB of text). */
const MAX_FILE_BYTES = 64 * 1024 * 1024;

/** Whether a dropped or picked file is an SVG drawing. */
export function isSvgFile(file: File): boolean {
  return file.type === 'image/svg+xml' || /\.svg$/i.test(file.name);
}

export async function importSvgFile(store: EditorStore): Promise<void> {
  const file = await pickWithInput('.svg,image/svg+xml');
  if (file) await importSvgPicked(store, file);
}

export async function importSvgPicked(store: EditorStore, file: File): Promise<void> {
  const { notify } = store.getState();
  const fail = (why: string) => notify('error', `Could not import ${file.name}`, [why]);
  if (file.size > MAX_FILE_BYTES)
    return fail(
      `the file is ${Math.round(file.size / 2 ** 20)} MB; SVG import reads at most 16 MB`,
    );
  let text: string;
  try {
    text = await file.text();
  } catch (err) {
    return fail(`the file could not be read: ${errorText(err)}`);
  }
  const { doc } = store.getState();
  let result;
  try {
    result = importSvg(text, { width: doc.width, height: doc.height });
  } catch (err) {
    if (err instanceof SvgError) return fail(err.message);
    throw err;
  }
  const layers = result.scene.layers.filter((l) => l.strokes.length > 0);
  if (layers.length === 0) return fail('it has no shapes to import');
  const before = new Set(doc.layers.map((l) => l.id));
  store.getState().edit(`Import ${file.name}`, addImportedLayers(layers));
  const added = store.getState().doc.layers.filter((l) => !before.has(l.id));
  if (added[0]) store.getState().set({ activeLayerId: added[0].id });
  const strokes = added.reduce((n, l) => n + l.strokes.length, 0);
  notify(
    'info',
    `Imported ${file.name}: ${added.length} ${added.length === 1 ? 'layer' : 'layers'}, ${strokes} strokes`,
    result.warnings,
  );
}
