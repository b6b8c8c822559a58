/**
 * Where the autosaved documents live: one record per session (autosaveSessions.ts)
 * in an IndexedDB store of our own (not idb-keyval's shared default), each holding the
 * document as scene-file text plus the revision and tab that wrote it, so that two
 * tabs on one session can tell who saved last.
 */
import { createStore, del, entries, get, set, update, type UseStore } from 'idb-keyval';

// A database of its own: idb-keyval creates the object store only when it creates the
// database, so sharing a database name with another store would break one of them.
export const DB_NAME = 'energy-brushes-autosave';
export const STORE_NAME = 'autosave';
/** The first session's record (and older editors' only one). */
export const DOCUMENT_KEY = 'document';
/** Other sessions' records: this prefix and the session id. */
export const SESSION_PREFIX = 'session:';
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

/** The record key of session `sid`; the first session keeps the older editors' key. */
export function sessionKey(sid: string): string {
  return sid === DOCUMENT_KEY ? DOCUMENT_KEY : SESSION_PREFIX + sid;
}

/** The stored value of session `sid`, whatever it is (undefined when there is none). */
export async function readDocumentRecord(sid: string = DOCUMENT_KEY): Promise<unknown> {
  return get(sessionKey(sid), store());
}

/** A session's record, as the Recent work list and the choice of session see it. */
export interface SessionRecord {
  sid: string;
  record: AutosaveRecord;
}

/** Every session's readable record, the most recently saved first. */
export async function listSessionRecords(): Promise<SessionRecord[]> {
  const all = await entries(store());
  const out: SessionRecord[] = [];
  for (const [key, value] of all) {
    if (typeof key !== 'string' || !isAutosaveRecord(value)) continue;
    if (key === DOCUMENT_KEY) out.push({ sid: DOCUMENT_KEY, record: value });
    else if (key.startsWith(SESSION_PREFIX)) {
      out.push({ sid: key.slice(SESSION_PREFIX.length), record: value });
    }
  }
  return out.sort((a, b) => (b.record.savedAt ?? 0) - (a.record.savedAt ?? 0));
}

export async function deleteSessionRecord(sid: string): Promise<void> {
  await del(sessionKey(sid), store());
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
 * Resolves to the revision written. `playing` is the play state saved with it; `sid`
 * the session written.
 */
export async function writeDocumentRecord(
  text: string,
  expected: number | null,
  playing = true,
  sid: string = DOCUMENT_KEY,
): Promise<number> {
  let written = -1;
  await update<unknown>(
    sessionKey(sid),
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
