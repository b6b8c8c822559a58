import { useStore } from 'zustand';
import type { EditorStore } from '../state/editorStore.ts';
import { withKeys } from '../keys/bindings.ts';
import { EDITOR_TOOLS, toolAction } from '../tools/editorTools.ts';

/** The tooltip: the hint, with the tool's first key if it has one. */
function title(tool: (typeof EDITOR_TOOLS)[number]): string {
  const key = tool.keys[0];
  return key ? withKeys(tool.hint, toolAction(tool.id, key.drawMode)) : tool.hint;
}

/** The global toolbar (Figure 9c): the editor's tools (`EDITOR_TOOLS`), one of them active. */
export function GlobalToolbar({ store }: { store: EditorStore }) {
  const tool = useStore(store, (s) => s.tool);
  return (
    <div className="tools" role="toolbar" aria-orientation="vertical" aria-label="Tools">
      {EDITOR_TOOLS.map((t) => (
        <button
          key={t.id}
          type="button"
          className="tool"
          aria-label={t.name}
          aria-pressed={tool === t.id}
          title={title(t)}
          onClick={() => store.getState().set({ tool: t.id })}
        >
          <t.icon />
          <span className="tool-name" aria-hidden="true">
            {t.short}
          </span>
        </button>
      ))}
    </div>
  );
}
