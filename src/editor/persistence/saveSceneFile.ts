/**
 * Save: write the document as a v1 scene file — to the file it came from or was last
 * saved to (File System Access API), else as a download named after it.
 */
import { formatSceneError, parseSceneText, saveScene } from '../../core/index.ts';
import type { EditorStore } from '../state/editorStore.ts';
import {
  DEFAULT_FILE_NAME,
  SCENE_FILE_TYPES,
  currentFile,
  errorText,
  fileAccess,
  isAbort,
} from './sceneFile.ts';

let busy = false;
/** The last "Saved …" message, replaced by the next so repeated Ctrl+S does not pile them up. */
let savedMessage: number | null = null;

export interface SaveOptions {
  /** Ask where to save even if the document has a file already (Ctrl+Shift+S). */
  saveAs?: boolean;
}

export async function saveSceneFile(store: EditorStore, options: SaveOptions = {}): Promise<void> {
  if (busy) return;
  busy = true;
  try {
    await save(store, options);
  } finally {
    busy = false;
  }
}

async function save(store: EditorStore, { saveAs = false }: SaveOptions): Promise<void> {
  const { doc, notify } = store.getState();
  const text = saveScene(doc);
  const name = currentFile.name ?? DEFAULT_FILE_NAME;
  let savedAs: string;

  const fs = fileAccess();
  if (fs) {
    let handle = saveAs ? null : currentFile.handle;
    try {
      handle ??= await fs.showSaveFilePicker({ suggestedName: name, types: SCENE_FILE_TYPES });
    } catch (err) {
      if (!isAbort(err)) notify('error', `Could not save ${name}`, [errorText(err)]);
      return;
    }
    try {
      const writable = await handle.createWritable();
      await writable.write(text);
      await writable.close();
    } catch (err) {
      // Permission taken back, file moved: the next Save asks for a place again.
      if (currentFile.handle === handle) currentFile.handle = null;
      if (!isAbort(err)) notify('error', `Could not save ${handle.name}`, [errorText(err)]);
      return;
    }
    currentFile.handle = handle;
    currentFile.name = handle.name;
    savedAs = `Saved ${handle.name}`;
  } else {
    download(text, name);
    currentFile.name = name;
    savedAs = `Saved ${name} to your downloads`;
  }

  const { dismiss } = store.getState();
  if (savedMessage !== null) dismiss(savedMessage);
  // The file is written either way; if the loader would refuse it (a document grown
  // past the format's limits), say so now rather than when someone opens it.
  const check = parseSceneText(text);
  if (check.ok) notify('info', savedAs);
  else {
    notify(
      'error',
      `${savedAs}, but it will not open again until this is fixed`,
      check.errors.map(formatSceneError),
    );
  }
  savedMessage = store.getState().messages.at(-1)?.id ?? null;
}

function download(text: string, name: string): void {
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // Revoked later, not at once: some browsers start reading the blob after click() returns.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
