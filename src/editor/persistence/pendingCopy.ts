/**
 * The last edits when the page is closed. An IndexedDB write started in `pagehide`
 * does not finish (the document is gone before the read-then-write transaction gets
 * its second turn), so the edits since the last debounced write go to localStorage,
 * which writes synchronously. The next start applies them only if the autosaved copy
 * is still the revision they were made on; otherwise another tab has written since,
 * and they are dropped rather than put over its work.
 *
 * localStorage holds a few megabytes: a scene with large textures may not fit, and
 * then only the edits of the last half second are lost, as without this.
 */
import { DOCUMENT_KEY as FIRST_SESSION } from './autosaveDb.ts';

export const PENDING_KEY = 'energy-brushes:autosave-pending';

/** The key of session `sid`'s copy; the first session's is the older editors' one. */
function pendingKey(sid: string): string {
  return sid === FIRST_SESSION ? PENDING_KEY : `${PENDING_KEY}:${sid}`;
}

export interface PendingCopy {
  text: string;
  tabId: string;
  /** The autosaved revision the edits were made on. */
  base: number;
  /** A write of this tab was on its way: if it landed, the base is one more, by this tab. */
  afterOwnWrite: boolean;
  /** The play state as the page closed (absent in copies of older editors). */
  playing?: boolean;
}

function storage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    // Some browsers throw on the very access when site data is blocked.
    return null;
  }
}

export function writePending(copy: PendingCopy, sid = FIRST_SESSION): boolean {
  try {
    storage()?.setItem(pendingKey(sid), JSON.stringify(copy));
    return true;
  } catch {
    return false;
  }
}

export function readPending(sid = FIRST_SESSION): PendingCopy | null {
  try {
    const raw = storage()?.getItem(pendingKey(sid));
    if (!raw) return null;
    const v = JSON.parse(raw) as Partial<PendingCopy>;
    return typeof v.text === 'string' &&
      typeof v.tabId === 'string' &&
      typeof v.base === 'number' &&
      typeof v.afterOwnWrite === 'boolean'
      ? (v as PendingCopy)
      : null;
  } catch {
    return null;
  }
}

export function clearPending(sid = FIRST_SESSION): void {
  try {
    storage()?.removeItem(pendingKey(sid));
  } catch {
    // Nothing to clear where there is no storage.
  }
}

/** Whether the pending edits were made on the stored revision (and tab) found now. */
export function pendingApplies(
  copy: PendingCopy,
  stored: { revision: number; tabId: string } | null,
): boolean {
  const revision = stored?.revision ?? 0;
  if (revision === copy.base) return true;
  return copy.afterOwnWrite && revision === copy.base + 1 && stored?.tabId === copy.tabId;
}
