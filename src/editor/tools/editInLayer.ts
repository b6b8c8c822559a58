import type { Draft } from 'immer';
import type { Scene } from '../../core/index.ts';
import { addLayer, findLayer, freshId, setLayer } from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';

/**
 * Edits the active layer as one undoable command. Where there is no active layer
 * (an empty document, or it was removed), a new layer is added in the same edit,
 * so drawing on an empty canvas just works and one Undo takes both back. An edit
 * of a hidden layer would vanish from view as it lands: the user is told, with a
 * button to show the layer. Returns the layer's id.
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
  const layer = existing === null ? null : findLayer(doc, existing);
  if (layer && !layer.visible) {
    store
      .getState()
      .notify(
        'info',
        `${label}: done on the layer “${layer.name}”, which is hidden, so it does not show.`,
        undefined,
        {
          label: 'Show layer',
          run: () =>
            store.getState().edit(`Show layer ${layer.name}`, setLayer(layer.id, 'visible', true)),
        },
      );
  }
  return layerId;
}
