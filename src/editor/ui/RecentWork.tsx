import { useEffect, useId, useState } from 'react';
import { RecentIcon } from '../controls/Icons.tsx';
import { useModalDialog } from '../controls/useModalDialog.ts';
import {
  deleteSession,
  openSessionInNewTab,
  recentSessions,
  type RecentSession,
} from '../persistence/recentWork.ts';

/**
 * `Recent` in the top bar: the work autosaved in this browser, one line per session
 * (each tab autosaves its own). Any of them opens in a new tab, so the work here
 * stays as it is; one no tab has open can be deleted.
 */
export function RecentWorkButton() {
  const [open, setOpen] = useState(false);
  return (
    <>
      <button
        type="button"
        aria-haspopup="dialog"
        title="Recent work: the scenes autosaved in this browser, each tab's its own"
        onClick={() => setOpen(true)}
      >
        <RecentIcon />
        Recent
      </button>
      {open && <RecentWorkDialog onClose={() => setOpen(false)} />}
    </>
  );
}

function RecentWorkDialog({ onClose }: { onClose(): void }) {
  const modal = useModalDialog(onClose);
  const id = useId();
  const [sessions, setSessions] = useState<RecentSession[] | null>(null);
  const [now, setNow] = useState(0);
  const [problem, setProblem] = useState<string | null>(null);
  const [version, setVersion] = useState(0);
  useEffect(() => {
    let live = true;
    recentSessions().then(
      (list) => {
        if (!live) return;
        setSessions(list);
        setNow(Date.now());
      },
      (e: unknown) => live && setProblem(e instanceof Error ? e.message : String(e)),
    );
    return () => {
      live = false;
    };
  }, [version]);

  const remove = async (sid: string) => {
    if (!(await deleteSession(sid))) setProblem('That scene is open in a tab now; close it first.');
    setVersion((v) => v + 1);
  };

  return (
    <dialog
      {...modal}
      className="shortcuts-dialog recent-dialog"
      aria-labelledby={`${id}-title`}
      onClick={(e) => {
        if (e.target === e.currentTarget) onClose();
      }}
    >
      <div className="shortcuts-body">
        <header className="export-head">
          <h2 id={`${id}-title`}>Recent work</h2>
          <span className="export-sub">Autosaved in this browser; each tab keeps its own</span>
        </header>
        {problem && (
          <p className="recent-problem" role="alert">
            {problem}
          </p>
        )}
        {sessions === null && !problem && <p className="recent-empty">Reading…</p>}
        {sessions?.length === 0 && <p className="recent-empty">Nothing is autosaved yet.</p>}
        {sessions && sessions.length > 0 && (
          <ul className="recent-list" aria-label="Autosaved scenes">
            {sessions.map((s) => (
              <li key={s.sid}>
                <div className="recent-what">
                  <strong>
                    {s.width}×{s.height} · {s.layers} {s.layers === 1 ? 'layer' : 'layers'},{' '}
                    {s.strokes} {s.strokes === 1 ? 'stroke' : 'strokes'}
                  </strong>
                  <span className="export-sub">saved {ago(now - s.savedAt)}</span>
                </div>
                {s.here ? (
                  <span className="recent-state">This tab</span>
                ) : (
                  <span className="recent-actions">
                    {s.elsewhere && <span className="recent-state">Open in another tab</span>}
                    <button type="button" onClick={() => openSessionInNewTab(s.sid)}>
                      {s.elsewhere ? 'Open a copy' : 'Open in a new tab'}
                    </button>
                    {!s.elsewhere && (
                      <button type="button" onClick={() => void remove(s.sid)}>
                        Delete
                      </button>
                    )}
                  </span>
                )}
              </li>
            ))}
          </ul>
        )}
        <footer className="shortcuts-foot">
          <button type="button" onClick={onClose}>
            Close
          </button>
        </footer>
      </div>
    </dialog>
  );
}

/** "just now", "4 min ago", "2 h ago", "3 days ago". */
function ago(ms: number): string {
  const s = Math.max(0, ms) / 1000;
  if (s < 45) return 'just now';
  if (s < 3600) return `${Math.round(s / 60)} min ago`;
  if (s < 86400) return `${Math.round(s / 3600)} h ago`;
  const days = Math.round(s / 86400);
  return `${days} ${days === 1 ? 'day' : 'days'} ago`;
}
