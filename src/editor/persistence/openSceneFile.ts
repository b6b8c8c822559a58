/**
 * Open: pick a scene file, load it through the scene loader, and replace the document
 * only if it loaded. A file that fails shows the loader's errors (JSON paths) and
 * leaves the current work as it is.
 */
import { formatSceneError, parseSceneText } from '../../core/index.ts';
import type { EditorStore } from '../state/editorStore.ts';
import {
  SCENE_FILE_TYPES,
  currentFile,
  pickWithInput,
  errorText,
  fileAccess,
  isAbort,
  type FileHandle,
} from './sceneFile.ts';

/**
 * Bigger than any scene within the loader's limits (64 MiB of images, 2 M points):
 * reading a bigger file would only freeze the tab before refusing it.
 */
const MAX_FILE_BYTES = 256 * 1024 * 1024;

/** A file picker is open: a second Ctrl+O must not stack another. */
let pickerOpen = false;

export async function openSceneFile(store: EditorStore): Promise<void> {
  const picked = await pickFile(store);
  if (picked) await openPicked(store, picked.file, picked.handle);
}

async function openPicked(
  store: EditorStore,
  file: File,
  handle: FileHandle | null,
): Promise<void> {
  const { notify } = store.getState();
  if (file.size > MAX_FILE_BYTES) {
    notify('error', `Could not open ${file.name}`, [
      `the file is ${Math.round(file.size / 2 ** 20)} MB; a scene file is at most ${MAX_FILE_BYTES / 2 ** 20} MB`,
    ]);
    return;
  }
  let text: string;
  try {
    text = await file.text();
  } catch (err) {
    notify('error', `Could not open ${file.name}`, [
      `the file could not be read: ${errorText(err)}`,
    ]);
    return;
  }
  const result = parseSceneText(text);
  if (!result.ok) {
    notify('error', `Could not open ${file.name}`, result.errors.map(formatSceneError));
    return;
  }
  store.getState().load(result.scene);
  currentFile.name = file.name;
  currentFile.handle = handle;
  if (result.warnings.length > 0) {
    notify('info', `Opened ${file.name}`, result.warnings.map(formatSceneError));
  }
}

async function pickFile(
  store: EditorStore,
): Promise<{ file: File; handle: FileHandle | null } | null> {
  const fs = fileAccess();
  if (fs) {
    if (pickerOpen) return null;
    pickerOpen = true;
    try {
      const [handle] = await fs.showOpenFilePicker({ types: SCENE_FILE_TYPES, multiple: false });
      return handle ? { file: await handle.getFile(), handle } : null;
    } catch (err) {
      if (isAbort(err)) return null;
      // A picker refused here (an embedded frame, a policy): the upload input still works.
      if (!(err instanceof DOMException && err.name === 'SecurityError')) {
        store.getState().notify('error', 'Could not open the file', [errorText(err)]);
        return null;
      }
    } finally {
      pickerOpen = false;
    }
  }
  const file = await pickWithInput('.json,application/json');
  return file ? { file, handle: null } : null;
}
