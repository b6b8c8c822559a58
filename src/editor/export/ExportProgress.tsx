import { useEffect, useState } from 'react';
import { useStore } from 'zustand';
import { cancelExport, dismissExport, exportJobs } from './exportJob.ts';

/**
 * The running export's panel, in the corner of the stage: a progress bar and Cancel
 * while it runs (the editor stays usable meanwhile), then what was written.
 */
export function ExportProgress() {
  const job = useStore(exportJobs, (s) => s.job);
  const [now, setNow] = useState(() => performance.now());
  // The elapsed time moves even while a long frame keeps progress still.
  useEffect(() => {
    if (job?.status !== 'running') return;
    const timer = setInterval(() => setNow(performance.now()), 500);
    return () => clearInterval(timer);
  }, [job?.status]);
  if (!job) return null;

  const running = job.status === 'running';
  const fraction = job.total > 0 ? job.done / job.total : 0;
  const elapsed = Math.max(0, now - job.startedAt) / 1000;
  return (
    <section className={`export-progress ${job.status}`} role="region" aria-label="Export status">
      <div className="export-progress-head">
        <strong>
          {running
            ? 'Exporting'
            : job.status === 'done'
              ? 'Exported'
              : job.status === 'cancelled'
                ? 'Cancelled'
                : 'Export failed'}
        </strong>
        <span className="export-progress-title">{job.title}</span>
      </div>
      {running ? (
        <>
          <progress aria-label="Export progress" max={Math.max(1, job.total)} value={job.done} />
          <div className="export-progress-foot">
            <span className="export-progress-count">
              {job.total > 0
                ? `Frame ${job.done} of ${job.total} · ${Math.round(fraction * 100)}%`
                : 'Warming up the simulation…'}{' '}
              · {elapsed.toFixed(0)} s
            </span>
            <button type="button" onClick={cancelExport}>
              Cancel export
            </button>
          </div>
        </>
      ) : (
        <div className="export-progress-foot">
          <p className="export-progress-message" role={job.status === 'error' ? 'alert' : 'status'}>
            {job.message}
            {job.details && <span className="export-progress-details">{job.details}</span>}
          </p>
          <button type="button" onClick={dismissExport}>
            Dismiss
          </button>
        </div>
      )}
    </section>
  );
}
