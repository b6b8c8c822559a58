/**
 * The editor's state: the document (the only thing saved), its undo history, and
 * the UI state around it (tool, modes, selection, view toggles). A vanilla zustand
 * store, so canvas tools and the animation loop use it as React components do.
 * Every change to the document goes through `edit`, which records it for undo.
 */
import type { PlaybackQuality } from './playbackQuality.ts';
import { createStore } from 'zustand/vanilla';
import type { Draft, Patch } from 'immer';
import type { ForceKind, Scene } from '../../core/index.ts';
import {
  commit,
  commitReplace,
  emptyHistory,
  redo,
  undo,
  type Change,
  type History,
} from './history.ts';

/**
 * One of the global tools. Each has its entry in `EDITOR_TOOLS` (tools/editorTools.ts),
 * where the type check asks for it; named here, so that the store imports no tool.
 */
export type Tool = 'draw' | 'energy' | 'motion' | 'design';
/** What the pointer does in the Draw tool. */
export type DrawMode = 'brush' | 'select' | 'anchor' | 'rigidity' | 'erase' | 'texture';

export interface DrawStyle {
  color: string;
  width: number;
  opacity: number;
  dynamic: boolean;
  /** Keep the drawn shape exactly: the flow moves and turns the stroke as a whole (rigidBody.ts). */
  rigidBody: boolean;
  /** Fill new closed strokes with this colour, or leave them unfilled (null). */
  fill: string | null;
}

export interface ViewOptions {
  showParticles: boolean;
  showField: boolean;
  showFill: boolean;
}

export interface EditorState {
  doc: Scene;
  /**
   * Counts the documents loaded whole (Open, New, and undoing or redoing New): the
   * live animation starts each one at frame 0, as the command line and the player
   * do, where an edit patches the world.
   */
  docSerial: number;
  history: History;
  /**
   * The last change of the document and its patches (an edit, undo or redo), for the
   * scene worker to apply to its copy; null after a document loaded or replaced whole.
   */
  docChange: DocChange | null;
  tool: Tool;
  drawMode: DrawMode;
  drawStyle: DrawStyle;
  /** The particle type new energy brushes emit: 'wind' | 'swirl' | 'smoke' | a custom id. */
  brushParticle: string;
  activeLayerId: string | null;
  selectedBrushId: string | null;
  /** What a gesture in the Energy brush tool places: a static force of this kind, or (null) a brush. */
  forceKind: ForceKind | null;
  selectedForceId: string | null;
  /** The stroke the Draw tool's Select mode picked: the Draw toolbar edits it. */
  selectedStrokeId: string | null;
  view: ViewOptions;
  playing: boolean;
  /** Draft playback: a view preference, not part of the document. */
  playbackQuality: PlaybackQuality;
  /** Messages to show the user (load errors, storage errors), newest last. */
  messages: Message[];
}

/** `from` became `to` by `patches` (immer's, in order). */
export interface DocChange {
  from: Scene;
  to: Scene;
  patches: Patch[];
}

/** Something the user can do about a message, shown as a button in its banner. */
export interface MessageAction {
  label: string;
  run(): void;
}

export interface Message {
  id: number;
  kind: 'error' | 'info';
  text: string;
  details?: string[];
  action?: MessageAction;
}

export interface EditorActions {
  /** Change the document as one undoable command. */
  edit(label: string, recipe: (draft: Draft<Scene>) => void, mergeKey?: string): void;
  undo(): void;
  redo(): void;
  /** Replace the document (Open, restore): a fresh history, the first layer active. */
  load(doc: Scene): void;
  /**
   * Replace the document as one undoable command (New): the animation starts it at
   * frame 0, its first layer active, nothing selected; Undo brings the old one back.
   */
  replace(label: string, doc: Scene): void;
  set(partial: Partial<Omit<EditorState, 'doc' | 'history' | 'docChange'>>): void;
  notify(kind: 'error' | 'info', text: string, details?: string[], action?: MessageAction): void;
  dismiss(id: number): void;
}

export type EditorStore = ReturnType<typeof createEditorStore>;

let messageId = 0;

export function createEditorStore(doc: Scene) {
  return createStore<EditorState & EditorActions>()((set, get) => ({
    doc,
    docSerial: 0,
    history: emptyHistory(),
    docChange: null,
    tool: 'draw',
    drawMode: 'brush',
    drawStyle: {
      color: '#1d4ed8',
      width: 3,
      opacity: 1,
      dynamic: true,
      rigidBody: false,
      fill: null,
    },
    brushParticle: 'smoke',
    activeLayerId: doc.layers[0]?.id ?? null,
    selectedBrushId: null,
    forceKind: null,
    selectedForceId: null,
    selectedStrokeId: null,
    view: { showParticles: true, showField: false, showFill: true },
    playing: true,
    playbackQuality: defaultPlaybackQuality(),
    messages: [],

    edit(label, recipe, mergeKey) {
      const s = get();
      const result = commit(s.doc, s.history, label, recipe, mergeKey ?? null);
      if (result) set(keepSelectionValid(result.doc, changed(s.doc, result), s));
    },
    undo() {
      const s = get();
      const fresh = s.history.past.at(-1)?.fresh === true;
      const result = undo(s.doc, s.history);
      if (result)
        set(afterReplace(fresh, keepSelectionValid(result.doc, changed(s.doc, result), s), s));
    },
    redo() {
      const s = get();
      const fresh = s.history.future.at(-1)?.fresh === true;
      const result = redo(s.doc, s.history);
      if (result)
        set(afterReplace(fresh, keepSelectionValid(result.doc, changed(s.doc, result), s), s));
    },
    replace(label, next) {
      const s = get();
      const result = commitReplace(s.doc, s.history, label, next);
      if (result) set(afterReplace(true, changed(s.doc, result), s));
    },
    load(next) {
      set({
        doc: next,
        docSerial: get().docSerial + 1,
        history: emptyHistory(),
        docChange: null,
        activeLayerId: next.layers[0]?.id ?? null,
        selectedBrushId: null,
        selectedForceId: null,
        selectedStrokeId: null,
      });
    },
    set(partial) {
      set(partial);
    },
    notify(kind, text, details, action) {
      const message: Message = { id: ++messageId, kind, text, details };
      if (action) message.action = action;
      set({ messages: [...get().messages, message] });
    },
    dismiss(id) {
      set({ messages: get().messages.filter((m) => m.id !== id) });
    },
  }));
}

/**
 * Auto, except in an automated browser (browser tests, benchmarks), which starts at
 * Full: what a test compares must not depend on how fast the machine paints; the
 * tests and benchmarks of draft playback choose it themselves.
 */
function defaultPlaybackQuality(): PlaybackQuality {
  return typeof navigator !== 'undefined' && navigator.webdriver ? 'full' : 'auto';
}

/** The store's fields for a change of the document from `from`. */
function changed(
  from: Scene,
  change: Change,
): { doc: Scene; history: History; docChange: DocChange } {
  return {
    doc: change.doc,
    history: change.history,
    docChange: { from, to: change.doc, patches: change.patches },
  };
}

/**
 * After the document was replaced whole (`fresh`): a new animation from frame 0, its
 * first layer active, no selection (the old ids may name other things in it).
 */
function afterReplace<T extends { doc: Scene }>(
  fresh: boolean,
  change: T,
  s: EditorState,
): T & Partial<EditorState> {
  if (!fresh) return change;
  return {
    ...change,
    docSerial: s.docSerial + 1,
    activeLayerId: change.doc.layers[0]?.id ?? null,
    selectedBrushId: null,
    selectedForceId: null,
    selectedStrokeId: null,
  };
}

/** After a document change, drop a selection or active layer that no longer exists. */
function keepSelectionValid<T extends object>(
  doc: Scene,
  change: T,
  s: EditorState,
): T & Partial<EditorState> {
  const layerIds = new Set(doc.layers.map((l) => l.id));
  const brushIds = new Set(doc.layers.flatMap((l) => l.brushes.map((b) => b.id)));
  const out: T & Partial<EditorState> = { ...change };
  if (s.activeLayerId === null || !layerIds.has(s.activeLayerId))
    out.activeLayerId = doc.layers.at(-1)?.id ?? null;
  if (s.selectedBrushId !== null && !brushIds.has(s.selectedBrushId)) out.selectedBrushId = null;
  if (
    s.selectedForceId !== null &&
    !doc.layers.some((l) => (l.forces ?? []).some((f) => f.id === s.selectedForceId))
  )
    out.selectedForceId = null;
  if (
    s.selectedStrokeId !== null &&
    !doc.layers.some((l) => l.strokes.some((st) => st.id === s.selectedStrokeId))
  )
    out.selectedStrokeId = null;
  return out;
}
