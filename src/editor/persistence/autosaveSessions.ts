/**
 * Sessions: each tab autosaves into a record of its own, so two tabs never write over
 * each other's work. A tab keeps its session id in sessionStorage (a reload goes on
 * with it) and holds it with a Web Lock while it lives, so that another tab can tell
 * a session that is open somewhere from one whose tab was closed (or crashed: the
 * browser releases its locks).
 *
 * A new tab takes the most recent session no tab holds (the work of the tab closed
 * last); if every session is open in a tab, it starts a new session from a copy of
 * the most recent one, and says so. The first session's record keeps the key older
 * editors wrote, `document`, so their autosave is the first session.
 */
import { DOCUMENT_KEY, listSessionRecords } from './autosaveDb.ts';

/** The first session: older editors' single autosave record. */
export const FIRST_SESSION = DOCUMENT_KEY;
/** Where a tab keeps its session id (sessionStorage: per tab, kept across reloads). */
export const TAB_SESSION_KEY = 'energy-brushes:session';
/** Web Lock names: this prefix and the session id. */
export const LOCK_PREFIX = 'energy-brushes:session:';
/** Sessions kept; older ones no tab holds are deleted after a write. */
export const MAX_SESSIONS = 20;

/** Releases of the locks this tab holds, by session id. */
const held = new Map<string, () => void>();

interface LockManagerLike {
  request(
    name: string,
    options: { ifAvailable: boolean },
    callback: (lock: unknown) => Promise<void> | void,
  ): Promise<unknown>;
  query(): Promise<{ held?: { name?: string }[] }>;
}

function lockManager(): LockManagerLike | null {
  const locks = (globalThis.navigator as { locks?: LockManagerLike } | undefined)?.locks;
  return locks && typeof locks.request === 'function' ? locks : null;
}

/**
 * Holds session `sid` for this tab's life. False when another tab holds it. Without
 * Web Locks every claim succeeds: the records' revisions still catch two tabs on one
 * session (startAutosave pauses the later one).
 */
export async function claimSession(sid: string): Promise<boolean> {
  if (held.has(sid)) return true;
  const locks = lockManager();
  if (!locks) return true;
  return new Promise<boolean>((resolve) => {
    locks
      .request(LOCK_PREFIX + sid, { ifAvailable: true }, (lock) => {
        if (!lock) {
          resolve(false);
          return;
        }
        resolve(true);
        // Held until released (another session opened here) or the tab is gone.
        return new Promise<void>((release) => held.set(sid, release));
      })
      .catch(() => resolve(true));
  });
}

/** Lets go of a session this tab holds. */
export function releaseSession(sid: string): void {
  held.get(sid)?.();
  held.delete(sid);
}

/** The sessions some tab holds now (this one's included). */
export async function heldSessions(): Promise<Set<string>> {
  const locks = lockManager();
  if (!locks) return new Set(held.keys());
  try {
    const state = await locks.query();
    const names = (state.held ?? []).map((l) => l.name ?? '');
    return new Set(
      names.filter((n) => n.startsWith(LOCK_PREFIX)).map((n) => n.slice(LOCK_PREFIX.length)),
    );
  } catch {
    return new Set(held.keys());
  }
}

function sessionStore(): Storage | null {
  try {
    return typeof sessionStorage === 'undefined' ? null : sessionStorage;
  } catch {
    return null;
  }
}

/** The session this tab had before a reload, if any. */
export function tabSession(): string | null {
  try {
    return sessionStore()?.getItem(TAB_SESSION_KEY) ?? null;
  } catch {
    return null;
  }
}

function rememberTabSession(sid: string): void {
  try {
    sessionStore()?.setItem(TAB_SESSION_KEY, sid);
  } catch {
    // Without sessionStorage a reload is a new tab: it takes the newest free session.
  }
}

function newSessionId(): string {
  return typeof crypto !== 'undefined' && 'randomUUID' in crypto
    ? `s-${crypto.randomUUID()}`
    : `s-${Date.now().toString(36)}-${Math.random().toString(36).slice(2)}`;
}

export interface ChosenSession {
  /** The session this tab writes. */
  sid: string;
  /** A session open in another tab that this one starts from a copy of; else null. */
  copyOf: string | null;
}

/** Which session this tab writes, held for it; see the file's comment. */
export async function chooseSession(): Promise<ChosenSession> {
  const chosen = await choose();
  rememberTabSession(chosen.sid);
  return chosen;
}

/** The query parameter that asks a new tab for a session (Recent work's Open). */
export const SESSION_PARAM = 'session';

/** A session asked for in the address, taken out of it (a reload keeps it by sessionStorage). */
function askedSession(): string | null {
  if (typeof location === 'undefined' || typeof history === 'undefined') return null;
  const url = new URL(location.href);
  const asked = url.searchParams.get(SESSION_PARAM);
  if (asked === null) return null;
  url.searchParams.delete(SESSION_PARAM);
  history.replaceState(history.state, '', url);
  return asked;
}

async function choose(): Promise<ChosenSession> {
  const asked = askedSession();
  if (asked) {
    if (await claimSession(asked)) return { sid: asked, copyOf: null };
    return { sid: await fresh(), copyOf: asked };
  }
  const own = tabSession();
  if (own) {
    if (await claimSession(own)) return { sid: own, copyOf: null };
    // A duplicated tab: its session is open in the tab it was copied from.
    return { sid: await fresh(), copyOf: own };
  }
  const sessions = await listSessionRecords();
  const busy = await heldSessions();
  for (const s of sessions) {
    if (!busy.has(s.sid) && (await claimSession(s.sid))) return { sid: s.sid, copyOf: null };
  }
  if (sessions.length === 0 && (await claimSession(FIRST_SESSION))) {
    return { sid: FIRST_SESSION, copyOf: null };
  }
  return { sid: await fresh(), copyOf: sessions[0]?.sid ?? null };
}

async function fresh(): Promise<string> {
  const sid = newSessionId();
  await claimSession(sid);
  return sid;
}
