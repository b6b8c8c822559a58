/**
 * Reading the autosaved document back on start. The editor waits for this before it
 * shows a document, and autosave waits for it before it writes, so a reload can never
 * replace the saved work with the default example before the saved copy was read.
 */
import { formatSceneError, parseSceneText, type Scene } from '../../core/index.ts';
import { isAutosaveRecord, keepUnreadable, readDocumentRecord } from './autosaveDb.ts';
import { chooseSession, FIRST_SESSION } from './autosaveSessions.ts';
import { describeStorageError } from './describeStorageError.ts';
import { clearPending, pendingApplies, readPending } from './pendingCopy.ts';

/** Something to tell the user about the restore, once the store exists to show it. */
export interface RestoreProblem {
  text: string;
  details?: string[];
  /** The browser gave no working storage: autosave cannot work in this tab. */
  storageUnavailable?: boolean;
}

export interface RestoreOutcome {
  scene: Scene | null;
  /**
   * The revision of the stored copy this tab has read (0: there was none), or null
   * when it could not be read: then autosave must not overwrite whatever is there.
   */
  revision: number | null;
  problem: RestoreProblem | null;
  /** The scene holds edits made after the stored revision (saved as the page closed): write them. */
  unsaved?: boolean;
  /** Whether the restored scene was playing when it was saved (null: not known, or no scene). */
  playing?: boolean | null;
  /** The session this tab writes (autosaveSessions.ts). */
  sid: string;
  /** The scene is a copy of a session open in another tab: this tab's is a new one. */
  copied?: boolean;
}

/** Set when the last restore had something to say; `startAutosave` shows it. */
export let lastRestoreProblem: RestoreProblem | null = null;

/** Longer than any healthy IndexedDB read; a hung open must not keep the editor blank. */
const READ_TIMEOUT_MS = 5000;

let outcome: Promise<RestoreOutcome> | null = null;

/** The autosaved document, validated by the scene loader, or null if there is none usable. */
export async function restoreAutosave(): Promise<Scene | null> {
  return (await restoreOutcome()).scene;
}

/** The restore, read once per page: a second call (React's StrictMode) gets the same answer. */
export function restoreOutcome(): Promise<RestoreOutcome> {
  outcome ??= readOutcome().then((o) => {
    lastRestoreProblem = o.problem;
    return o;
  });
  return outcome;
}

async function readOutcome(): Promise<RestoreOutcome> {
  let value: unknown;
  let session: Awaited<ReturnType<typeof chooseSession>>;
  try {
    session = await withTimeout(chooseSession(), READ_TIMEOUT_MS);
    value = await withTimeout(readDocumentRecord(session.copyOf ?? session.sid), READ_TIMEOUT_MS);
  } catch (err) {
    // The first session, as older editors had: with storage back, a reload finds it.
    const sid = FIRST_SESSION;
    if (err instanceof ReadTimeout) {
      return {
        sid,
        scene: null,
        revision: null,
        problem: {
          text: 'The autosaved work could not be read in time, so autosave is off in this tab to keep it. Reload to try again.',
        },
      };
    }
    return {
      sid,
      scene: null,
      revision: null,
      problem: {
        text: `Autosave is not available: ${describeStorageError(err)}`,
        storageUnavailable: true,
      },
    };
  }
  const { sid, copyOf } = session;
  if (copyOf !== null) return copyOutcome(sid, value);
  const stored = isAutosaveRecord(value) ? value : null;

  // Edits saved as the page closed, newer than the stored copy they were made on.
  const pending = readPending(sid);
  if (pending) {
    const result = pendingApplies(pending, stored) ? parseSceneText(pending.text) : null;
    if (result?.ok) {
      return {
        sid,
        scene: result.scene,
        revision: stored?.revision ?? 0,
        problem: null,
        unsaved: true,
        playing: playState(pending.playing),
      };
    }
    // Made on a revision another tab has replaced since: not put over its work.
    clearPending(sid);
  }

  if (value === undefined) return { sid, scene: null, revision: 0, problem: null };

  if (!isAutosaveRecord(value)) {
    await keepAside(value);
    return {
      sid,
      scene: null,
      revision: 0,
      problem: {
        text: 'The autosaved work was not in a form this editor knows; it was kept aside.',
      },
    };
  }
  const result = parseSceneText(value.text);
  if (!result.ok) {
    // A newer editor's file, or a document the commands let grow past the loader's
    // limits: keep it, so the next autosave does not overwrite the only copy.
    await keepAside(value);
    return {
      sid,
      scene: null,
      revision: value.revision,
      problem: {
        text: 'The autosaved work could not be opened; it was kept aside in the browser and the example is open instead.',
        details: result.errors.map(formatSceneError),
      },
    };
  }
  return {
    sid,
    scene: result.scene,
    revision: value.revision,
    problem: null,
    playing: playState(value.playing),
  };
}

/**
 * This tab starts a new session from a copy of one open in another tab: the copy is
 * written as the new session's first revision, so a reload here finds it.
 */
function copyOutcome(sid: string, value: unknown): RestoreOutcome {
  const result = isAutosaveRecord(value) ? parseSceneText(value.text) : null;
  if (!result?.ok) return { sid, scene: null, revision: 0, problem: null };
  return {
    sid,
    scene: result.scene,
    revision: 0,
    problem: null,
    unsaved: true,
    copied: true,
    playing: isAutosaveRecord(value) ? playState(value.playing) : null,
  };
}

/** A stored play state, if it is one. */
function playState(v: unknown): boolean | null {
  return typeof v === 'boolean' ? v : null;
}

async function keepAside(value: unknown): Promise<void> {
  try {
    await keepUnreadable(value);
  } catch {
    // Storage that can be read but not written: the next autosave write reports it.
  }
}

class ReadTimeout extends Error {}

function withTimeout<T>(p: Promise<T>, ms: number): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    const timer = setTimeout(() => reject(new ReadTimeout('timed out')), ms);
    p.then(
      (v) => {
        clearTimeout(timer);
        resolve(v);
      },
      (e: unknown) => {
        clearTimeout(timer);
        reject(e);
      },
    );
  });
}
