import { useEffect, useId, useLayoutEffect, useRef, useState, type KeyboardEvent } from 'react';
import type { Draft } from 'immer';
import { useStore } from 'zustand';
import type { Layer, Scene } from '../../core/index.ts';
import {
  addLayer,
  clearLayer,
  freshId,
  moveLayer,
  removeLayer,
  setLayer,
} from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { ArrowDownIcon, ArrowUpIcon, ClearIcon, PlusIcon, TrashIcon } from '../controls/Icons.tsx';

/*
 * The layer panel (the paper's "Layer panel"). The list shows the front layer on
 * top, as drawing tools do: the document draws its layers in order, so the list is
 * the document's layers reversed, and a new layer goes just in front of the active one.
 *
 * Move layer up / down (or Alt+↑ / Alt+↓ on a focused row) moves a layer one place
 * toward the front (later in `doc.layers`, higher in the list) or the back, as one
 * undoable edit; the buttons move the active layer and are disabled at the ends.
 *
 * The last layer cannot be removed (`Remove layer` is disabled then; `Clear layer`
 * empties it): there is always a layer to draw on. A document opened with no layers
 * shows a hint to add one.
 */

type Direction = 'up' | 'down';

/** Move a layer one place toward the front ('up') or the back; false at the end. */
function moveOnePlace(store: EditorStore, id: string, direction: Direction): boolean {
  const { doc, edit } = store.getState();
  const from = doc.layers.findIndex((l) => l.id === id);
  if (from < 0) return false;
  const to = direction === 'up' ? from + 1 : from - 1;
  if (to < 0 || to >= doc.layers.length) return false;
  edit(`Move layer ${doc.layers[from].name} ${direction}`, moveLayer(id, to));
  return true;
}

/** "Layer N" with the first N not taken, so names stay distinct as layers come and go. */
function freshLayerName(doc: Scene): string {
  const names = new Set(doc.layers.map((l) => l.name));
  let n = doc.layers.length + 1;
  while (names.has(`Layer ${n}`)) n++;
  return `Layer ${n}`;
}

export function LayerPanel({ store }: { store: EditorStore }) {
  const layers = useStore(store, (s) => s.doc.layers);
  const activeId = useStore(store, (s) => s.activeLayerId);
  const active = layers.find((l) => l.id === activeId) ?? null;
  const activeIndex = active ? layers.indexOf(active) : -1;

  const add = () => {
    const { doc, activeLayerId } = store.getState();
    const id = freshId(doc, 'l');
    const at = doc.layers.findIndex((l) => l.id === activeLayerId);
    // One undo step: add it, then put it just in front of the active layer.
    store.getState().edit('Add layer', (d: Draft<Scene>) => {
      addLayer(id, freshLayerName(doc))(d);
      if (at >= 0) moveLayer(id, at + 1)(d);
    });
    store.getState().set({ activeLayerId: id });
  };

  const remove = () => {
    if (!active || layers.length <= 1) return;
    const index = layers.indexOf(active);
    // The layer behind takes over (or the one in front, when it was the back one).
    const next = layers[index - 1] ?? layers[index + 1];
    store.getState().edit(`Remove layer ${active.name}`, removeLayer(active.id));
    store.getState().set({ activeLayerId: next?.id ?? null });
  };

  const clear = () => {
    if (!active) return;
    store.getState().edit(`Clear layer ${active.name}`, clearLayer(active.id));
  };

  return (
    <aside className="layers" aria-label="Layers">
      <div className="panel-head">
        <h2>Layers</h2>
      </div>
      {layers.length === 0 ? (
        <p className="empty">No layers yet. Add a layer to draw on.</p>
      ) : (
        <ul className="layer-list">
          {[...layers].reverse().map((layer) => (
            <LayerRow key={layer.id} store={store} layer={layer} active={layer.id === activeId} />
          ))}
        </ul>
      )}
      <div className="panel-foot" role="group" aria-label="Layer actions">
        <button
          type="button"
          className="icon-button"
          aria-label="Add layer"
          title="Add layer"
          onClick={add}
        >
          <PlusIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Move layer up"
          title="Move layer up: toward the front (Alt+↑)"
          disabled={!active || activeIndex >= layers.length - 1}
          onClick={() => active && moveOnePlace(store, active.id, 'up')}
        >
          <ArrowUpIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Move layer down"
          title="Move layer down: toward the back (Alt+↓)"
          disabled={!active || activeIndex <= 0}
          onClick={() => active && moveOnePlace(store, active.id, 'down')}
        >
          <ArrowDownIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Clear layer"
          title={
            active
              ? `Clear layer: remove the strokes, brushes and forces of ${active.name}`
              : 'Clear layer'
          }
          disabled={!active}
          onClick={clear}
        >
          <ClearIcon />
        </button>
        <button
          type="button"
          className="icon-button"
          aria-label="Remove layer"
          title={
            layers.length <= 1
              ? 'The last layer cannot be removed'
              : `Remove layer ${active?.name ?? ''}`
          }
          disabled={!active || layers.length <= 1}
          onClick={remove}
        >
          <TrashIcon />
        </button>
      </div>
    </aside>
  );
}

interface RowProps {
  store: EditorStore;
  layer: Layer;
  active: boolean;
}

function LayerRow({ store, layer, active }: RowProps) {
  const nameId = useId();
  const [renaming, setRenaming] = useState(false);
  const row = useRef<HTMLLIElement>(null);
  // A moved row is put elsewhere in the list, which can take the focus away from it.
  const refocus = useRef(false);
  useLayoutEffect(() => {
    if (!refocus.current) return;
    refocus.current = false;
    if (document.activeElement !== row.current) row.current?.focus();
  });

  const activate = () => store.getState().set({ activeLayerId: layer.id });
  const toggle = (key: 'visible' | 'running', value: boolean) => {
    const what = key === 'visible' ? (value ? 'Show' : 'Hide') : value ? 'Run' : 'Stop';
    store.getState().edit(`${what} layer ${layer.name}`, setLayer(layer.id, key, value));
  };

  const onKey = (e: KeyboardEvent<HTMLLIElement>) => {
    if (e.target !== e.currentTarget) return;
    // Space is left to the play/pause shortcut.
    if (e.key === 'Enter') {
      e.preventDefault();
      activate();
    } else if (e.altKey && (e.key === 'ArrowUp' || e.key === 'ArrowDown')) {
      e.preventDefault();
      refocus.current = moveOnePlace(store, layer.id, e.key === 'ArrowUp' ? 'up' : 'down');
    } else if (e.key === 'F2') {
      e.preventDefault();
      setRenaming(true);
    }
  };

  const strokes = layer.strokes.length;
  const brushes = layer.brushes.length;
  const forces = layer.forces?.length ?? 0;
  const summary =
    `${strokes} ${strokes === 1 ? 'stroke' : 'strokes'} · ${brushes} ${brushes === 1 ? 'brush' : 'brushes'}` +
    (forces > 0 ? ` · ${forces} ${forces === 1 ? 'force' : 'forces'}` : '');

  return (
    <li
      ref={row}
      className={active ? 'layer active' : 'layer'}
      aria-labelledby={nameId}
      aria-current={active ? 'true' : undefined}
      tabIndex={0}
      onClick={activate}
      onKeyDown={onKey}
    >
      <input
        type="checkbox"
        className="icon-check eye"
        aria-label="Visible"
        title={layer.visible ? 'Visible: click to hide' : 'Hidden: click to show'}
        checked={layer.visible}
        onClick={(e) => e.stopPropagation()}
        onChange={(e) => toggle('visible', e.currentTarget.checked)}
      />
      <input
        type="checkbox"
        className="icon-check run"
        aria-label="Running"
        title={layer.running ? 'Running: click to stop its animation' : 'Stopped: click to run'}
        checked={layer.running}
        onClick={(e) => e.stopPropagation()}
        onChange={(e) => toggle('running', e.currentTarget.checked)}
      />
      <div className="layer-text">
        {renaming ? (
          <RenameInput
            name={layer.name}
            onDone={(name) => {
              setRenaming(false);
              if (name !== null && name !== layer.name) {
                store.getState().edit('Rename layer', setLayer(layer.id, 'name', name));
              }
              row.current?.focus();
            }}
          />
        ) : null}
        {/* The name stays in the tree while renaming: it labels the row. */}
        <span
          id={nameId}
          className="layer-name"
          hidden={renaming}
          onDoubleClick={(e) => {
            e.stopPropagation();
            activate();
            setRenaming(true);
          }}
        >
          {layer.name}
        </span>
        <span className="layer-summary" aria-hidden="true">
          {summary}
        </span>
      </div>
    </li>
  );
}

/** The name as a text field: Enter (or leaving it) commits, Esc cancels; blank is no name. */
function RenameInput({ name, onDone }: { name: string; onDone(name: string | null): void }) {
  const input = useRef<HTMLInputElement>(null);
  const done = useRef(false);
  useEffect(() => {
    input.current?.focus();
    input.current?.select();
  }, []);
  const finish = (value: string | null) => {
    // Enter then blur would finish twice.
    if (done.current) return;
    done.current = true;
    const trimmed = value?.trim() ?? '';
    onDone(trimmed === '' ? null : trimmed);
  };
  return (
    <input
      ref={input}
      className="rename"
      aria-label="Layer name"
      defaultValue={name}
      maxLength={200}
      onClick={(e) => e.stopPropagation()}
      onKeyDown={(e) => {
        e.stopPropagation();
        if (e.key === 'Enter') finish(e.currentTarget.value);
        else if (e.key === 'Escape') finish(null);
      }}
      onBlur={(e) => finish(e.currentTarget.value)}
    />
  );
}
