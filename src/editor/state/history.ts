import { applyPatches, enablePatches, produceWithPatches, type Draft, type Patch } from 'immer';
import type { Scene } from '../../core/index.ts';

enablePatches();

/** One undoable change to the document. */
export interface HistoryEntry {
  label: string;
  /** Patches that redo the change, in order. */
  redo: Patch[];
  /** Patches that undo it, in order. */
  undo: Patch[];
  /** Consecutive edits with the same key (a slider drag) merge into one entry. */
  mergeKey: string | null;
  /**
   * The change replaced the whole document (New): doing or undoing it starts the
   * animation afresh, at frame 0, as opening a file does, instead of patching it.
   */
  fresh?: boolean;
}

export interface History {
  past: HistoryEntry[];
  future: HistoryEntry[];
}

/** How many steps of undo are kept. */
export const HISTORY_LIMIT = 500;

export function emptyHistory(): History {
  return { past: [], future: [] };
}

/**
 * A change of the document, the new one and the patches that made it from the old:
 * the scene worker applies them to its copy (WorkerSimulation), so that what did not
 * change keeps its identity there as here, and an edit crosses as a few values.
 */
export interface Change {
  doc: Scene;
  history: History;
  patches: Patch[];
}

/**
 * Apply `recipe` to the document as one command: returns the new document and
 * history, or null when the recipe changed nothing (no empty undo steps).
 * An edit with the same mergeKey as the last one joins it, so dragging a slider
 * from 1 to 5 is undone in one step, back to 1.
 */
export function commit(
  doc: Scene,
  history: History,
  label: string,
  recipe: (draft: Draft<Scene>) => void,
  mergeKey: string | null = null,
): Change | null {
  const [next, redo, undo] = produceWithPatches(doc, recipe);
  if (redo.length === 0) return null;
  const last = history.past.at(-1);
  if (mergeKey !== null && last && last.mergeKey === mergeKey && history.future.length === 0) {
    const merged: HistoryEntry = {
      label: last.label,
      redo: [...last.redo, ...redo],
      undo: [...undo, ...last.undo],
      mergeKey,
    };
    return {
      doc: next,
      history: { past: [...history.past.slice(0, -1), merged], future: [] },
      patches: redo,
    };
  }
  const past = [...history.past, { label, redo, undo, mergeKey }];
  if (past.length > HISTORY_LIMIT) past.splice(0, past.length - HISTORY_LIMIT);
  return { doc: next, history: { past, future: [] }, patches: redo };
}

/**
 * Replace the whole document by `next` as one command (New): one undo step that
 * brings the old document back whole. Null when `next` is the document already.
 */
export function commitReplace(
  doc: Scene,
  history: History,
  label: string,
  next: Scene,
): Change | null {
  if (next === doc) return null;
  // A recipe that returns a value replaces the root: one patch each way, path [].
  const [replaced, redo, undo] = produceWithPatches(doc, () => next);
  const past = [...history.past, { label, redo, undo, mergeKey: null, fresh: true }];
  if (past.length > HISTORY_LIMIT) past.splice(0, past.length - HISTORY_LIMIT);
  return { doc: replaced, history: { past, future: [] }, patches: redo };
}

export function undo(doc: Scene, history: History): Change | null {
  const entry = history.past.at(-1);
  if (!entry) return null;
  return {
    doc: applyPatches(doc, entry.undo),
    patches: entry.undo,
    history: {
      past: history.past.slice(0, -1),
      future: [...history.future, { ...entry, mergeKey: null }],
    },
  };
}

export function redo(doc: Scene, history: History): Change | null {
  const entry = history.future.at(-1);
  if (!entry) return null;
  return {
    doc: applyPatches(doc, entry.redo),
    patches: entry.redo,
    history: { past: [...history.past, entry], future: history.future.slice(0, -1) },
  };
}
