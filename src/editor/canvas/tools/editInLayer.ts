import type { Draft } from 'immer';
import type { Scene } from '../../../core/index.ts';
import { addLayer, findLayer, freshId } from '../../state/commands.ts';
import type { EditorStore } from '../../state/editorStore.ts';

/**
 * Edits the active layer as one undoable command. Where there is no active layer
 * (an empty document, or it was removed), a new layer is added in the same edit,
 * so drawing on an empty canvas just works and one Undo takes both back.
 * Returns the layer's id.
 */
export function editInLayer(
  store: EditorStore,
  label: string,
  recipe: (layerId: string) => (draft: Draft<Scene>) => void,
): string {
  const { doc, activeLayerId } = store.getState();
  const existing = activeLayerId !== null && findLayer(doc, activeLayerId) ? activeLayerId : null;
  const layerId = existing ?? freshId(doc, 'l');
  const name = `Layer ${doc.layers.length + 1}`;
  store.getState().edit(label, (d) => {
    if (existing === null) addLayer(layerId, name)(d);
    recipe(layerId)(d);
  });
  if (existing === null) store.getState().set({ activeLayerId: layerId });
  return layerId;
}
