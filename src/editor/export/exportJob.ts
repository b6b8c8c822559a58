/**
 * The running export, if any: started in a worker, followed through its progress,
 * downloaded when done, or cancelled (the worker is terminated, so no frame more is
 * rendered). One at a time. The store feeds the progress panel.
 */
import { createStore } from 'zustand/vanilla';
import type { Scene } from '../../core/index.ts';
import { downloadBlob } from './downloadBlob.ts';
import type { ExportReply, ExportRequest } from './exportWorker.ts';
import type { ExportSettings } from './exportSettings.ts';

export interface ExportJob {
  id: number;
  status: 'running' | 'done' | 'error' | 'cancelled';
  /** "GIF · 400 × 300" */
  title: string;
  done: number;
  total: number;
  startedAt: number;
  /** Once finished: what was written, or what went wrong. */
  message: string | null;
  /** The loop's make-up and its seam, when the export is a seamless loop. */
  details: string | null;
}

export const exportJobs = createStore<{ job: ExportJob | null }>()(() => ({ job: null }));

let worker: Worker | null = null;
let nextId = 1;

function update(id: number, patch: Partial<ExportJob>): void {
  const job = exportJobs.getState().job;
  if (job && job.id === id) exportJobs.setState({ job: { ...job, ...patch } });
}

/** Starts exporting `scene` (a snapshot: later edits do not change this export). */
export function startExport(
  scene: Scene,
  settings: ExportSettings,
  fileBase: string,
  title: string,
): void {
  if (exportJobs.getState().job?.status === 'running') return;
  const id = nextId++;
  const startedAt = performance.now();
  exportJobs.setState({
    job: {
      id,
      status: 'running',
      title,
      done: 0,
      total: 0,
      startedAt,
      message: null,
      details: null,
    },
  });
  const w = new Worker(new URL('./exportWorker.ts', import.meta.url), { type: 'module' });
  worker = w;
  const end = () => {
    w.terminate();
    if (worker === w) worker = null;
  };
  w.onmessage = (e: MessageEvent<ExportReply>) => {
    const r = e.data;
    if (r.type === 'progress') {
      update(id, { done: r.done, total: r.total });
      return;
    }
    end();
    if (r.type === 'error') {
      update(id, { status: 'error', message: `Export failed: ${r.message}` });
      return;
    }
    const name = `${fileBase}.${r.extension}`;
    downloadBlob(new Blob([r.bytes], { type: r.mime }), name);
    const seconds = (performance.now() - startedAt) / 1000;
    update(id, {
      status: 'done',
      done: r.frames,
      total: r.frames,
      message:
        `Exported ${name}: ${formatBytes(r.bytes.byteLength)}, ${r.frames} frames, ` +
        `${r.width} × ${r.height}${r.codec ? `, ${r.codec.toUpperCase()}` : ''} in ${seconds.toFixed(1)} s`,
      details: [r.loop, ...r.warnings].filter(Boolean).join('; ') || null,
    });
  };
  w.onerror = (e) => {
    end();
    update(id, {
      status: 'error',
      message: `Export failed: ${e.message || 'the export worker stopped'}`,
    });
  };
  const request: ExportRequest = { scene, settings };
  w.postMessage(request);
}

/** Stops the running export at once: its worker is terminated mid-frame. */
export function cancelExport(): void {
  const job = exportJobs.getState().job;
  if (!job || job.status !== 'running') return;
  worker?.terminate();
  worker = null;
  update(job.id, { status: 'cancelled', message: 'Export cancelled; nothing was saved.' });
}

export function dismissExport(): void {
  if (exportJobs.getState().job?.status !== 'running') exportJobs.setState({ job: null });
}

export function formatBytes(n: number): string {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(0)} kB`;
  return `${(n / 1024 / 1024).toFixed(1)} MB`;
}
