/**
 * Where the autosaved document lives: one record in an IndexedDB store of our own
 * (not idb-keyval's shared default), holding the document as scene-file text plus
 * the revision and tab that wrote it, so two tabs can tell who saved last.
 */
import { createStore, get, set, update, type UseStore } from 'idb-keyval';

// A database of its own: idb-keyval creates the object store only when it creates the
// database, so sharing a database name with another store would break one of them.
export const DB_NAME = 'energy-brushes-autosave';
export const STORE_NAME = 'autosave';
/** The autosaved document. */
export const DOCUMENT_KEY = 'document';
/** A record the editor could not read back, moved here so the next write does not destroy it. */
export const UNREADABLE_KEY = 'unreadable';

export interface AutosaveRecord {
  /** The document as scene-file text (unindented JSON): restored through the same loader as a file. */
  text: string;
  /** One more with every write, whichever tab wrote it. */
  revision: number;
  /** The tab that wrote it. */
  tabId: string;
  /** `Date.now()` of the write, for people reading the store in devtools. */
  savedAt: number;
  /**
   * Whether the animation was playing (false: paused), so a reload continues as the
   * user left it. Absent in records of older editors: then it plays, as it used to.
   */
  playing?: boolean;
}

/** This tab, for telling its own saves from other tabs' (a reload is a new tab). */
export const TAB_ID: string =
  typeof crypto !== 'undefined' && 'randomUUID' in crypto
    ? crypto.randomUUID()
    : `${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;

let db: UseStore | null = null;

/** Opened lazily: idb-keyval opens the database on first use, and may throw if there is none. */
function store(): UseStore {
  return (db ??= createStore(DB_NAME, STORE_NAME));
}

export function isAutosaveRecord(v: unknown): v is AutosaveRecord {
  if (typeof v !== 'object' || v === null) return false;
  const r = v as Record<string, unknown>;
  return (
    typeof r.text === 'string' &&
    typeof r.revision === 'number' &&
    Number.isSafeInteger(r.revision) &&
    r.revision >= 0 &&
    typeof r.tabId === 'string'
  );
}

/** The stored value under the document key, whatever it is (undefined when there is none). */
export async function readDocumentRecord(): Promise<unknown> {
  return get(DOCUMENT_KEY, store());
}

export async function keepUnreadable(value: unknown): Promise<void> {
  await set(UNREADABLE_KEY, value, store());
}

/** Thrown (inside the write's transaction) when the stored copy is not the one this tab expected. */
export class AutosaveConflict extends Error {
  constructor(readonly found: AutosaveRecord | null) {
    super('the autosaved document was changed by someone else');
    this.name = 'AutosaveConflict';
  }
}

/**
 * Write `text` as the next revision after `expected`, in one read-write transaction:
 * if the stored revision is not `expected` (another tab wrote in between), nothing is
 * written and the promise rejects with AutosaveConflict. `expected === null` means
 * "this tab never read the stored copy": then any existing record is a conflict.
 * Resolves to the revision written. `playing` is the play state saved with it.
 */
export async function writeDocumentRecord(
  text: string,
  expected: number | null,
  playing = true,
): Promise<number> {
  let written = -1;
  await update<unknown>(
    DOCUMENT_KEY,
    (old) => {
      const found = isAutosaveRecord(old) ? old : null;
      // A value that is not a record at all was moved aside by the restore; it counts as 0.
      const current = found ? found.revision : 0;
      if (expected === null ? found !== null : current !== expected)
        throw new AutosaveConflict(found);
      written = current + 1;
      const next: AutosaveRecord = {
        text,
        revision: written,
        tabId: TAB_ID,
        savedAt: Date.now(),
        playing,
      };
      return next;
    },
    store(),
  );
  return written;
}
