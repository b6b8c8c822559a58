/**
 * Autosave: every document change is written to IndexedDB, debounced (but at least
 * every MAX_UNSAVED_MS while edits go on, so a tab that is killed loses at most that),
 * and at once when the page is hidden or closed. Each tab writes its own session
 * (autosaveSessions.ts), so two tabs keep their work apart.
 *
 * The first-write rule: nothing is written until the restore has finished and the
 * document has changed since the store was made. A reload therefore never replaces
 * the saved work with the example the editor starts with: if the restore found work,
 * the editor shows it and there is nothing new to write; if it found none, the
 * untouched example is not worth writing either.
 *
 * Two tabs on one session (a browser without Web Locks): the stored copy carries a
 * revision (one more per write) and the writing tab's id. A tab writes revision n+1 only if the store still holds the revision n it
 * last read or wrote, checked in the same transaction; every write is announced on
 * BroadcastChannel('energy-brushes'). A tab that hears of, or finds, a newer revision
 * from another tab stops autosaving and says so: its work is still on screen to save
 * as a file, and a reload continues with the other tab's version.
 */
import type { Scene } from '../../core/index.ts';
import type { EditorStore, MessageAction } from '../state/editorStore.ts';
import {
  AutosaveConflict,
  TAB_ID,
  deleteSessionRecord,
  listSessionRecords,
  readDocumentRecord,
  isAutosaveRecord,
  writeDocumentRecord,
} from './autosaveDb.ts';
import { FIRST_SESSION, heldSessions, MAX_SESSIONS } from './autosaveSessions.ts';
import { describeStorageError } from './describeStorageError.ts';
import { clearPending, writePending } from './pendingCopy.ts';
import { restoreOutcome } from './restoreAutosave.ts';
import { saveSceneFile } from './saveSceneFile.ts';
import { startNewScene } from './startNewScene.ts';

export const AUTOSAVE_DELAY_MS = 500;
/** Edits that go on (a drag) are written at least this often. */
export const MAX_UNSAVED_MS = 1000;
/** After a failed write, autosave tries again this often while there is work to write. */
export const RETRY_MS = 5000;
export const CHANNEL_NAME = 'energy-brushes';

export const OTHER_TAB_MESSAGE =
  "This work was changed in another tab. Autosave is paused here: Save a copy, or reload to continue with the other tab's version.";
export const RESTORED_MESSAGE = 'Restored your last session';
export const COPY_MESSAGE =
  'Your last scene is open in another tab, so this tab works on a copy of it: each tab autosaves its own work.';
const UNREAD_COPY_MESSAGE =
  'Autosaved work that this tab has not opened is in the browser. Autosave is paused here so it is not replaced: Save a copy, or reload to open the autosaved work.';

/** The other tab's version is one reload away. */
const RELOAD: MessageAction = {
  label: 'Reload',
  run() {
    if (typeof location !== 'undefined') location.reload();
  },
};

/** Announced on the channel after each write. */
export interface SavedAnnouncement {
  type: 'saved';
  tabId: string;
  revision: number;
  /** The session written (absent from older editors: the first session). */
  sid?: string;
}

/**
 * The revision this tab last read or wrote (null: it could not read the stored copy;
 * undefined: the restore has not finished). Kept per page, not per call, so a
 * remounted editor does not mistake its own earlier write for another tab's.
 */
let knownRevision: number | null | undefined;

export function startAutosave(store: EditorStore, delayMs: number = AUTOSAVE_DELAY_MS): () => void {
  const startDoc = store.getState().doc;
  let ready = false;
  let paused = false;
  let stopped = false;
  /** The document changed since the last successful write (or since the start). */
  let dirty = false;
  let timer: ReturnType<typeof setTimeout> | null = null;
  /** When the oldest edit not yet written was made (null: none). */
  let unsavedSince: number | null = null;
  let retry: ReturnType<typeof setTimeout> | null = null;
  let writing = false;
  /** The session this tab writes; set by the restore. */
  let sid = FIRST_SESSION;
  /** A copy of the latest edits may be in localStorage, to clear once they are written. */
  let hasPending = false;
  /** The message saying autosave fails, while it does (so it is shown once, and taken back). */
  let failureMessage: number | null = null;

  const notify = (
    kind: 'error' | 'info',
    text: string,
    details?: string[],
    action?: MessageAction,
  ): number | null => {
    store.getState().notify(kind, text, details, action);
    return store.getState().messages.at(-1)?.id ?? null;
  };

  const channel =
    typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL_NAME) : null;

  void restoreOutcome().then((outcome) => {
    if (stopped) return;
    sid = outcome.sid;
    const first = knownRevision === undefined;
    if (first) knownRevision = outcome.revision;
    if (first && outcome.problem) {
      const id = notify('error', outcome.problem.text, outcome.problem.details);
      if (outcome.problem.storageUnavailable) failureMessage = id;
    }
    if (first && outcome.copied && outcome.scene === startDoc) notify('info', COPY_MESSAGE);
    // Work that comes back by itself says so, with the way out to a blank page.
    else if (first && outcome.scene !== null && outcome.scene === startDoc) {
      const id: number | null = notify('info', RESTORED_MESSAGE, undefined, {
        label: 'Start a new scene',
        run() {
          startNewScene(store);
          if (id !== null) store.getState().dismiss(id);
        },
      });
    }
    // The editor should start from the restored scene; if it started from something
    // else while saved work exists, that work was never shown here: do not replace it.
    if (
      outcome.scene !== null &&
      outcome.scene !== startDoc &&
      store.getState().doc !== outcome.scene
    ) {
      if (first && sceneText(startDoc) !== sceneText(outcome.scene)) knownRevision = null;
    }
    ready = true;
    if (first && outcome.unsaved) {
      // The restored scene has edits the stored copy lacks: they are written first thing.
      hasPending = true;
      dirty = true;
    }
    if (dirty) schedule();
  });

  const unsubscribe = store.subscribe((s, prev) => {
    // The play state is saved with the work, but is no work itself: pausing the
    // untouched example writes nothing (the first-write rule above).
    const played = s.playing !== prev.playing && (s.doc !== startDoc || (knownRevision ?? 0) > 0);
    if (s.doc === prev.doc && !played) return;
    dirty = true;
    schedule();
  });

  function schedule(): void {
    if (stopped || paused) return;
    const now = Date.now();
    unsavedSince ??= now;
    if (timer !== null) clearTimeout(timer);
    // Debounced, but never past MAX_UNSAVED_MS after the first edit not written.
    const wait = Math.min(delayMs, Math.max(0, unsavedSince + MAX_UNSAVED_MS - now));
    timer = setTimeout(flush, wait);
  }

  function flush(): void {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (!ready || paused || !dirty) return;
    // One write at a time: the revision check needs the previous write's revision.
    if (writing) return;
    writing = true;
    dirty = false;
    unsavedSince = null;
    let text: string;
    try {
      text = sceneText(store.getState().doc);
    } catch (err) {
      writing = false;
      failed(err);
      return;
    }
    writeDocumentRecord(text, knownRevision ?? null, store.getState().playing, sid).then(
      (revision) => {
        writing = false;
        const firstWrite = knownRevision === 0 || knownRevision === null;
        knownRevision = revision;
        announce({ type: 'saved', tabId: TAB_ID, revision, sid });
        recovered();
        if (firstWrite) void pruneSessions(sid);
        if (!dirty && hasPending) {
          clearPending(sid);
          hasPending = false;
        }
        // Hidden pages may be closed at any moment: no debounce then.
        if (dirty) {
          if (document.visibilityState === 'hidden') flush();
          else schedule();
        }
      },
      (err: unknown) => {
        writing = false;
        if (err instanceof AutosaveConflict) {
          dirty = true;
          pause(knownRevision === null ? UNREAD_COPY_MESSAGE : OTHER_TAB_MESSAGE);
        } else {
          // Tried again with the next change, and every RETRY_MS until one lands.
          dirty = true;
          failed(err);
          if (retry === null && !stopped) {
            retry = setTimeout(() => {
              retry = null;
              if (dirty) flush();
            }, RETRY_MS);
          }
        }
      },
    );
  }

  function announce(m: SavedAnnouncement): void {
    try {
      channel?.postMessage(m);
    } catch {
      // Closed by the cleanup while the last write was on its way: the other tab's
      // write-time revision check still catches the conflict.
    }
  }

  function failed(err: unknown): void {
    if (failureMessage !== null) return;
    // It stays until a write lands: the work is only in this tab until then.
    failureMessage = notify(
      'error',
      `Autosave failed: ${describeStorageError(err)} Your work is still here; autosave tries again by itself.`,
      undefined,
      { label: 'Save', run: () => void saveSceneFile(store) },
    );
  }

  function recovered(): void {
    if (failureMessage === null) return;
    store.getState().dismiss(failureMessage);
    failureMessage = null;
    notify('info', 'Autosave works again.');
  }

  function pause(text: string): void {
    if (paused) return;
    paused = true;
    if (timer !== null) clearTimeout(timer);
    timer = null;
    // Both messages offer a reload: it continues with the stored copy.
    notify('error', text, undefined, RELOAD);
  }

  function onAnnouncement(e: MessageEvent): void {
    const m = e.data as Partial<SavedAnnouncement> | null;
    if (!m || m.type !== 'saved' || m.tabId === TAB_ID || typeof m.revision !== 'number') return;
    // Another session is another tab's own work.
    if ((m.sid ?? FIRST_SESSION) !== sid) return;
    // Revisions only grow, so a newer one means another tab saved after this one last read or wrote.
    if (knownRevision == null || m.revision > knownRevision) pause(OTHER_TAB_MESSAGE);
  }

  /** A tab in the background may have missed announcements (or have no channel): look. */
  function checkStoredCopy(): void {
    if (!ready || paused || writing || knownRevision == null) return;
    const expected = knownRevision;
    readDocumentRecord(sid).then(
      (v) => {
        if (
          isAutosaveRecord(v) &&
          v.tabId !== TAB_ID &&
          v.revision !== expected &&
          knownRevision === expected
        ) {
          pause(OTHER_TAB_MESSAGE);
        }
      },
      () => {
        // A failing store shows itself on the next write.
      },
    );
  }

  /**
   * The page is hidden and may be closed: start the write, and keep a synchronous
   * copy in case the page is gone before the write lands (see pendingCopy.ts).
   */
  function saveOnExit(): void {
    if (!ready || paused || stopped || knownRevision == null || !(dirty || writing)) return;
    try {
      const text = sceneText(store.getState().doc);
      const copy = {
        text,
        tabId: TAB_ID,
        base: knownRevision,
        afterOwnWrite: writing,
        playing: store.getState().playing,
      };
      if (writePending(copy, sid)) {
        hasPending = true;
      }
    } catch {
      // The debounced copy in IndexedDB is then the last one.
    }
    flush();
  }

  const onVisibility = (): void => {
    if (document.visibilityState === 'hidden') saveOnExit();
    else checkStoredCopy();
  };
  const onPageHide = (): void => saveOnExit();

  channel?.addEventListener('message', onAnnouncement);
  document.addEventListener('visibilitychange', onVisibility);
  window.addEventListener('pagehide', onPageHide);

  return () => {
    flush();
    stopped = true;
    if (timer !== null) clearTimeout(timer);
    if (retry !== null) clearTimeout(retry);
    unsubscribe();
    channel?.removeEventListener('message', onAnnouncement);
    channel?.close();
    document.removeEventListener('visibilitychange', onVisibility);
    window.removeEventListener('pagehide', onPageHide);
  };
}

/**
 * The document as scene-file text, unindented: the same data `saveScene` writes and
 * the loader reads, at a fraction of its cost (bench/NOTES.md), since this runs on
 * the main thread while the animation plays.
 */
function sceneText(doc: Scene): string {
  return JSON.stringify(doc);
}

/** Deletes the oldest sessions beyond MAX_SESSIONS that no tab holds (never `own`). */
async function pruneSessions(own: string): Promise<void> {
  try {
    const sessions = await listSessionRecords();
    if (sessions.length <= MAX_SESSIONS) return;
    const held = await heldSessions();
    const old = sessions.slice(MAX_SESSIONS).filter((s) => s.sid !== own && !held.has(s.sid));
    for (const s of old) await deleteSessionRecord(s.sid);
  } catch {
    // Kept for now; the next session's first write tries again.
  }
}
