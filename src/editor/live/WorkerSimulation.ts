import type { Scene } from '../../core/index.ts';
import type { DocChange, EditorStore } from '../state/editorStore.ts';
import type { ScenePaint } from '../canvas/paintScene.ts';
import { emptyFrame, type FrameSnapshot } from './copyFrame.ts';
import type { FrameNeeds, Simulation } from './Simulation.ts';
import type { FromWorker, ToPainter, ToWorker } from './workerMessages.ts';
import { clampFrame } from '../../playback/playbackRange.ts';

/** What one worker frame cost, for the benchmark and the curious (`__ebSim.stats`). */
export interface WorkerFrameStats {
  frame: number;
  steps: number;
  simMs: number;
  paintMs: number;
  /** performance.now() in the painter when the frame was painted (its own time origin). */
  at: number;
  /** Whether the canvas shows a draft (draftPlayback.ts). */
  draft: boolean;
}

/**
 * The live animation in two Web Workers: the main thread keeps the document, the
 * tools and the overlays; the scene worker (sceneWorker.ts) steps the world, and the
 * painter (scenePainter.ts) paints its frames on the scene canvas it is handed
 * (`attach`). The document and play state are sent on every change of the store;
 * frames are reported by the painter, once painted.
 */
export class WorkerSimulation implements Simulation {
  frameNumber = 0;
  /** Called for each frame the worker reports (the benchmark listens here). */
  onStats: ((stats: WorkerFrameStats) => void) | null = null;
  private readonly worker: Worker;
  private readonly painter: Worker;
  private readonly listeners = new Set<() => void>();
  private readonly snapshots = new Map<number, (frame: FrameSnapshot) => void>();
  private nextSnapshot = 1;
  private latest: FrameSnapshot;
  private needs: FrameNeeds = 'none';
  private revision = 0;
  /** The document the worker has (as of `revision`). */
  private sent: Scene | null = null;
  private painted: { revision: number; callback: () => void }[] = [];
  private paintsSent = 0;
  private readonly paintsInFlight = new Map<number, ScenePaint>();
  private shownPaint: ScenePaint | null = null;
  private shownRevision = 0;
  private shownPaintId = 0;
  private shownDraft = false;
  private readonly unsubscribe: () => void;
  /**
   * Seeks, steps and resets asked for (numbered), how many of them the last frame
   * reported reflects, and the frame they lead to.
   */
  private asks = 0;
  private asksShown = 0;
  private asked = 0;

  constructor(private readonly store: EditorStore) {
    this.worker = new Worker(new URL('./sceneWorker.ts', import.meta.url), {
      type: 'module',
      name: 'Energy Brushes scene',
    });
    this.painter = new Worker(new URL('./scenePainter.ts', import.meta.url), {
      type: 'module',
      name: 'Energy Brushes painter',
    });
    const channel = new MessageChannel();
    this.worker.postMessage({ type: 'port', port: channel.port1 } satisfies ToWorker, [
      channel.port1,
    ]);
    this.toPainter({ type: 'port', port: channel.port2 }, [channel.port2]);
    for (const w of [this.worker, this.painter]) {
      w.onmessage = (e: MessageEvent<FromWorker>) => this.receive(e.data);
      w.onerror = (e) => {
        store.getState().notify('error', `The animation stopped: ${e.message || 'worker error'}`);
      };
    }
    const s = store.getState();
    this.latest = emptyFrame(s.doc.width, s.doc.height);
    this.sendDoc(s.doc, true);
    this.send({ type: 'playing', playing: s.playing });
    this.unsubscribe = store.subscribe((now, prev) => {
      if (now.docSerial !== prev.docSerial) this.sendDoc(now.doc, true);
      else if (now.doc !== prev.doc) this.sendEdit(now.doc, now.docChange);
      if (now.playing !== prev.playing) this.send({ type: 'playing', playing: now.playing });
    });
  }

  /** Whether this browser can paint a canvas from a worker. */
  static supported(): boolean {
    return (
      typeof Worker !== 'undefined' &&
      typeof OffscreenCanvas !== 'undefined' &&
      typeof HTMLCanvasElement.prototype.transferControlToOffscreen === 'function'
    );
  }

  /** Hand the scene canvas to the worker (once per canvas element). */
  attach(canvas: HTMLCanvasElement): void {
    const offscreen = canvas.transferControlToOffscreen();
    this.toPainter({ type: 'canvas', canvas: offscreen }, [offscreen]);
  }

  detach(): void {
    this.toPainter({ type: 'detach' });
  }

  /** The backing store's size in device px, the view and the overlays to paint. */
  setPaint(width: number, height: number, paint: ScenePaint): void {
    const id = ++this.paintsSent;
    this.paintsInFlight.set(id, paint);
    this.send({ type: 'paint', id, width, height, paint });
  }

  /**
   * What the scene canvas shows now: the paint settings (view, overlays) of the last
   * frame the worker painted, whether they are the last ones sent, and whether that
   * frame is of the current document. Browser tests wait on this for the picture
   * they compare, instead of for time.
   */
  get shown(): {
    paint: ScenePaint | null;
    latestPaint: boolean;
    currentDocument: boolean;
    draft: boolean;
  } {
    return {
      paint: this.shownPaint,
      latestPaint: this.shownPaintId === this.paintsSent,
      currentDocument: this.shownRevision === this.revision,
      draft: this.shownDraft,
    };
  }

  whenPainted(callback: () => void): void {
    this.painted.push({ revision: this.revision, callback });
  }

  frame(): FrameSnapshot {
    return this.latest;
  }

  needFrames(needs: FrameNeeds): void {
    if (needs === this.needs) return;
    this.needs = needs;
    this.send({ type: 'needs', needs });
  }

  reset(): void {
    this.asked = 0;
    this.send({ type: 'reset', serial: ++this.asks });
  }

  stepOnce(): void {
    this.asked = (this.frameAsked ?? this.frameNumber) + 1;
    this.send({ type: 'step', serial: ++this.asks });
  }

  seek(frame: number): void {
    this.asked = clampFrame(frame);
    this.send({ type: 'seek', frame, serial: ++this.asks });
  }

  get frameAsked(): number | null {
    return this.asksShown >= this.asks ? null : this.asked;
  }

  snapshot(): Promise<FrameSnapshot> {
    const id = this.nextSnapshot++;
    return new Promise((resolve) => {
      this.snapshots.set(id, resolve);
      this.send({ type: 'snapshot', id });
    });
  }

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  dispose(): void {
    this.unsubscribe();
    this.worker.terminate();
    this.painter.terminate();
  }

  /** The whole document (a structured-clone copy); `fresh`: started at frame 0. */
  private sendDoc(doc: Scene, fresh: boolean): void {
    this.sent = doc;
    this.send({ type: 'doc', doc, revision: ++this.revision, fresh });
  }

  /**
   * An edit: its patches when they start from the document the worker has (a few
   * values to copy, and `patchWorld` there skips what they leave alone), else whole.
   */
  private sendEdit(doc: Scene, change: DocChange | null): void {
    if (change && change.from === this.sent && change.to === doc) {
      this.sent = doc;
      const base = this.revision;
      this.send({ type: 'patch', patches: change.patches, base, revision: ++this.revision });
    } else this.sendDoc(doc, false);
  }

  private send(m: ToWorker): void {
    this.worker.postMessage(m);
  }

  private toPainter(m: ToPainter, transfer: Transferable[] = []): void {
    this.painter.postMessage(m, transfer);
  }

  private receive(m: FromWorker): void {
    if (m.type === 'frame') {
      this.frameNumber = m.frame;
      this.asksShown = m.asks;
      if (m.copy) this.latest = m.copy;
      const paint = this.paintsInFlight.get(m.paintId);
      if (paint) {
        this.shownPaint = paint;
        this.shownPaintId = m.paintId;
        for (const id of this.paintsInFlight.keys())
          if (id < m.paintId) this.paintsInFlight.delete(id);
      }
      this.shownRevision = m.revision;
      this.shownDraft = m.draft;
      if (this.painted.length > 0) {
        const due = this.painted.filter((w) => w.revision <= m.revision);
        this.painted = this.painted.filter((w) => w.revision > m.revision);
        for (const w of due) w.callback();
      }
      this.onStats?.(m);
      for (const l of this.listeners) l();
    } else if (m.type === 'snapshot') {
      this.snapshots.get(m.id)?.(m.frame);
      this.snapshots.delete(m.id);
    } else if (m.type === 'need-doc') {
      this.sendDoc(this.store.getState().doc, false);
    } else {
      this.store.getState().notify('error', `The animation hit an error: ${m.message}`);
    }
  }
}
