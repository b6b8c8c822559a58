/**
 * New: a blank scene in place of the current one, as one undoable step, so nothing
 * is lost (Undo brings the old scene back whole). The file Save wrote to is forgotten:
 * the next Save asks where to put the new scene instead of overwriting the old file.
 */
import { blankScene, newSeed } from '../state/blankScene.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { currentFile } from './sceneFile.ts';

export function startNewScene(store: EditorStore): void {
  store.getState().replace('New scene', blankScene(newSeed()));
  currentFile.name = null;
  currentFile.handle = null;
}
