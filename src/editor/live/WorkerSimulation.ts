import type { Scene } from '../../core/index.ts';
import type { DocChange, EditorStore } from '../state/editorStore.ts';
import type { ScenePaint } from './paintScene.ts';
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

/** A worker as WorkerSimulation uses it: a stand-in takes its place in tests. */
export interface WorkerLike {
  postMessage(message: unknown, transfer?: Transferable[]): void;
  onmessage: ((e: MessageEvent) => void) | null;
  onerror: ((e: ErrorEvent) => void) | null;
  terminate(): void;
}

/** What WorkerSimulation needs of the page: its workers and a clock. */
export interface WorkerHost {
  /** A new scene worker and painter. */
  createWorkers(): { scene: WorkerLike; painter: WorkerLike };
  /** A clock in ms. */
  now(): number;
  /** Calls `callback` every `ms` until the returned function is called. */
  every(ms: number, callback: () => void): () => void;
}

const browserHost: WorkerHost = {
  createWorkers: () => ({
    scene: new Worker(new URL('./sceneWorker.ts', import.meta.url), {
      type: 'module',
      name: 'Energy Brushes scene',
    }),
    painter: new Worker(new URL('./scenePainter.ts', import.meta.url), {
      type: 'module',
      name: 'Energy Brushes painter',
    }),
  }),
  now: () => performance.now(),
  every(ms, callback) {
    const timer = setInterval(callback, ms);
    return () => clearInterval(timer);
  },
};

/** How often each worker is asked whether it is there, ms. */
export const PING_EVERY_MS = 1000;
/**
 * A worker that has not answered for this long is taken for dead and started again.
 * While it has a seek or a whole document to work through, far longer: a seek runs
 * the simulation from a kept snapshot, and a heavy scene's compile takes seconds.
 */
export const SILENT_LIMIT_MS = 5000;
export const SILENT_LIMIT_BUSY_MS = 60_000;
/** More restarts than this within RESTART_WINDOW_MS: the animation stays stopped. */
export const MAX_RESTARTS = 3;
export const RESTART_WINDOW_MS = 30_000;

/**
 * The live animation in two Web Workers: the main thread keeps the document, the
 * tools and the overlays; the scene worker (sceneWorker.ts) steps the world, and the
 * painter (scenePainter.ts) paints its frames on the scene canvas it is handed
 * (`attach`). The document and play state are sent on every change of the store;
 * frames are reported by the painter, once painted.
 *
 * The document lives here, so a worker that fails loses nothing: one that throws,
 * reports an error or stops answering is replaced, with the current document, at the
 * frame it was showing (`restart`), and the user is told.
 */
export class WorkerSimulation implements Simulation {
  frameNumber = 0;
  /** Called for each frame the worker reports (the benchmark listens here). */
  onStats: ((stats: WorkerFrameStats) => void) | null = null;
  /**
   * The scene canvas went with a failed painter (a canvas is handed to a worker
   * once): the canvas's owner gives a new one to `attach`.
   */
  onCanvasLost: (() => void) | null = null;
  /** Restarts so far (for tests). */
  restarts = 0;
  private worker!: WorkerLike;
  private painter!: WorkerLike;
  private readonly listeners = new Set<() => void>();
  private readonly snapshots = new Map<number, (frame: FrameSnapshot) => void>();
  private nextSnapshot = 1;
  private latest: FrameSnapshot;
  private needs: FrameNeeds = 'none';
  private playing = false;
  private revision = 0;
  /** The document the worker has (as of `revision`), and the revision it was sent whole at. */
  private sent: Scene | null = null;
  private freshRevision = 0;
  private painted: { revision: number; callback: () => void }[] = [];
  private paintsSent = 0;
  private readonly paintsInFlight = new Map<number, ScenePaint>();
  private lastPaint: { width: number; height: number; paint: ScenePaint } | null = null;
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
  /** Pings: the last sent, and per worker the time of the oldest one not answered. */
  private ping = 0;
  private readonly unanswered = { scene: null as number | null, painter: null as number | null };
  private readonly answered = { scene: 0, painter: 0 };
  private readonly restartTimes: number[] = [];
  private stopped = false;
  private readonly stopPings: () => void;

  constructor(
    private readonly store: EditorStore,
    private readonly host: WorkerHost = browserHost,
  ) {
    const s = store.getState();
    this.latest = emptyFrame(s.doc.width, s.doc.height);
    this.playing = s.playing;
    this.startWorkers();
    this.unsubscribe = store.subscribe((now, prev) => {
      if (now.docSerial !== prev.docSerial) this.sendDoc(now.doc, true);
      else if (now.doc !== prev.doc) this.sendEdit(now.doc, now.docChange);
      if (now.playing !== prev.playing) {
        this.playing = now.playing;
        this.send({ type: 'playing', playing: now.playing });
      }
    });
    this.stopPings = host.every(PING_EVERY_MS, () => this.checkWorkers());
  }

  /** A new pair of workers, told the document and everything else they need. */
  private startWorkers(): void {
    const { scene, painter } = this.host.createWorkers();
    this.worker = scene;
    this.painter = painter;
    this.unanswered.scene = null;
    this.unanswered.painter = null;
    const channel = new MessageChannel();
    this.send({ type: 'port', port: channel.port1 }, [channel.port1]);
    this.toPainter({ type: 'port', port: channel.port2 }, [channel.port2]);
    for (const [w, from] of [
      [scene, 'scene'],
      [painter, 'painter'],
    ] as const) {
      w.onmessage = (e: MessageEvent<FromWorker>) => {
        if (w === this.worker || w === this.painter) this.receive(e.data, from);
      };
      w.onerror = (e: ErrorEvent) => {
        if (w !== this.worker && w !== this.painter) return;
        e.preventDefault?.();
        this.restart(e.message || 'a worker failed');
      };
    }
    this.sendDoc(this.store.getState().doc, true);
    this.send({ type: 'playing', playing: this.playing });
    if (this.needs !== 'none') this.send({ type: 'needs', needs: this.needs });
  }

  /**
   * The workers failed: new ones, at the frame shown, with the document as it is.
   * Asks under way are asked again; a failure that keeps coming stops the animation.
   */
  private restart(reason: string): void {
    if (this.stopped) return;
    const now = this.host.now();
    while (this.restartTimes.length > 0 && now - this.restartTimes[0]! > RESTART_WINDOW_MS) {
      this.restartTimes.shift();
    }
    this.worker.terminate();
    this.painter.terminate();
    if (this.restartTimes.length >= MAX_RESTARTS) {
      this.stopped = true;
      this.stopPings();
      this.store
        .getState()
        .notify(
          'error',
          `The animation keeps stopping (${reason}), so it is off for now. Your work is safe: save it, then reload the page.`,
        );
      return;
    }
    this.restartTimes.push(now);
    this.restarts++;
    const frame = this.frameAsked ?? this.frameNumber;
    this.startWorkers();
    if (frame > 0) this.seek(frame);
    if (this.lastPaint) {
      const { width, height, paint } = this.lastPaint;
      this.setPaint(width, height, paint);
    }
    for (const id of this.snapshots.keys()) this.send({ type: 'snapshot', id });
    this.onCanvasLost?.();
    this.store
      .getState()
      .notify(
        'info',
        `The animation stopped (${reason}) and was started again at frame ${frame}. Your work is as it was.`,
      );
  }

  /** Pings both workers; one silent for too long is taken for dead. */
  private checkWorkers(): void {
    if (this.stopped) return;
    const now = this.host.now();
    const busy = this.asksShown < this.asks || this.shownRevision < this.freshRevision;
    const limit = busy ? SILENT_LIMIT_BUSY_MS : SILENT_LIMIT_MS;
    for (const from of ['scene', 'painter'] as const) {
      const since = this.unanswered[from];
      if (since !== null && now - since > limit) {
        this.restart(`the ${from === 'scene' ? 'scene worker' : 'painter'} stopped answering`);
        return;
      }
    }
    const id = ++this.ping;
    for (const from of ['scene', 'painter'] as const) this.unanswered[from] ??= now;
    this.send({ type: 'ping', id });
    this.toPainter({ type: 'ping', id });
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
    this.lastPaint = { width, height, paint };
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
    this.stopped = true;
    this.stopPings();
    this.unsubscribe();
    this.worker.terminate();
    this.painter.terminate();
  }

  /** The whole document (a structured-clone copy); `fresh`: started at frame 0. */
  private sendDoc(doc: Scene, fresh: boolean): void {
    this.sent = doc;
    this.send({ type: 'doc', doc, revision: ++this.revision, fresh });
    if (fresh) this.freshRevision = this.revision;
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

  private send(m: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(m, transfer);
  }

  private toPainter(m: ToPainter, transfer: Transferable[] = []): void {
    this.painter.postMessage(m, transfer);
  }

  private receive(m: FromWorker, from: 'scene' | 'painter'): void {
    if (m.type === 'pong') {
      if (m.id >= this.answered[from]) {
        this.answered[from] = m.id;
        this.unanswered[from] = null;
      }
    } else if (m.type === 'frame') {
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
      // A worker that hit an error may hold a broken world or canvas: start afresh.
      this.restart(m.message);
    }
  }
}
