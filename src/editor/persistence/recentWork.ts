/**
 * Recent work: the sessions autosaved in this browser, for the top bar's list. Each
 * opens in a tab of its own (a session is one tab's), so this tab's work is left as
 * it is; one no tab holds may be deleted.
 */
import { deleteSessionRecord, listSessionRecords } from './autosaveDb.ts';
import { heldSessions, SESSION_PARAM } from './autosaveSessions.ts';
import { restoreOutcome } from './restoreAutosave.ts';

export interface RecentSession {
  sid: string;
  /** Date.now() of its last write. */
  savedAt: number;
  width: number;
  height: number;
  layers: number;
  strokes: number;
  /** This tab's own session. */
  here: boolean;
  /** Open in another tab now. */
  elsewhere: boolean;
}

/** The autosaved sessions, the most recently saved first. */
export async function recentSessions(): Promise<RecentSession[]> {
  const [{ sid: own }, records, held] = await Promise.all([
    restoreOutcome(),
    listSessionRecords(),
    heldSessions(),
  ]);
  return records.map(({ sid, record }) => {
    const summary = summarize(record.text);
    return {
      sid,
      savedAt: record.savedAt,
      ...summary,
      here: sid === own,
      elsewhere: sid !== own && held.has(sid),
    };
  });
}

function summarize(text: string): Pick<RecentSession, 'width' | 'height' | 'layers' | 'strokes'> {
  try {
    const doc = JSON.parse(text) as {
      width?: number;
      height?: number;
      layers?: { strokes?: unknown[] }[];
    };
    const layers = Array.isArray(doc.layers) ? doc.layers : [];
    return {
      width: Number(doc.width) || 0,
      height: Number(doc.height) || 0,
      layers: layers.length,
      strokes: layers.reduce((n, l) => n + (Array.isArray(l.strokes) ? l.strokes.length : 0), 0),
    };
  } catch {
    return { width: 0, height: 0, layers: 0, strokes: 0 };
  }
}

/** Opens session `sid` in a new tab, which takes it (or a copy, if a tab holds it). */
export function openSessionInNewTab(sid: string): void {
  const url = new URL(location.href);
  url.searchParams.set(SESSION_PARAM, sid);
  window.open(url, '_blank');
}

/** Deletes a session no tab holds; false (and nothing deleted) if one does. */
export async function deleteSession(sid: string): Promise<boolean> {
  const [{ sid: own }, held] = await Promise.all([restoreOutcome(), heldSessions()]);
  if (sid === own || held.has(sid)) return false;
  await deleteSessionRecord(sid);
  return true;
}
