import { paintScene, type ScenePaint } from './paintScene.ts';
import { drawableFrame, frameBuffers, type FrameSnapshot } from './copyFrame.ts';
import { DRAFT_SCALE, DraftChooser, frameBudgetMs } from './draftPlayback.ts';
import type { FrameToPaint, FromPainter, FromWorker, ToPainter } from './workerMessages.ts';

/** What the painter needs of its worker: given, so that tests can drive it. */
export interface FramePainterHost {
  /** To the main thread; `transfer` moves buffers rather than copying them. */
  post(message: FromWorker, transfer: Transferable[]): void;
  /** A clock in ms (performance.now()). */
  now(): number;
  /** A texture's image, decoded (createImageBitmap in a worker). */
  decode(url: string): Promise<ImageBitmap>;
}

/** The scene worker's end of the channel, as far as the painter uses it. */
export interface SceneWorkerPort {
  postMessage(message: FromPainter): void;
  onmessage: ((e: MessageEvent<FrameToPaint>) => void) | null;
}

/**
 * The painter's state and logic (scenePainter.ts binds it to the worker): it is sent
 * one frame at a time (a copy, with the paint settings when they change), paints it
 * on the scene canvas, tells the main thread what the canvas now shows, passing the
 * copy on for the tools, and asks for the next. A large scene's step and its paint
 * (most of it software rasterization) then each take a core.
 */
export class FramePainter {
  private port: SceneWorkerPort | null = null;
  private canvas: OffscreenCanvas | null = null;
  private ctx: OffscreenCanvasRenderingContext2D | null = null;
  private paint: ScenePaint | null = null;
  private paintId = 0;
  /** What the canvas shows: the document revision, the paint settings, a draft or not. */
  private paintedRevision = 0;
  private paintedId = 0;
  private paintedDraft = false;
  /** Draft playback's chooser; the backing store's size at full quality, device px. */
  private readonly drafts = new DraftChooser();
  private fullWidth = 0;
  private fullHeight = 0;
  /** When the last frame was painted while playing (0: none since the play started). */
  private lastPaintAt = 0;
  private readonly bitmaps = new Map<string, ImageBitmap | 'pending' | 'failed'>();
  private readonly images = {
    get: (url: string): ImageBitmap | undefined => {
      const entry = this.bitmaps.get(url);
      if (entry === undefined) this.decode(url);
      return typeof entry === 'object' ? entry : undefined;
    },
  };

  constructor(private readonly host: FramePainterHost) {}

  /** A message from the main thread. */
  receive(m: ToPainter): void {
    if (m.type === 'port') this.connect(m.port);
    else if (m.type === 'ping') this.host.post({ type: 'pong', id: m.id }, []);
    else if (m.type === 'canvas') {
      this.canvas = m.canvas;
      this.ctx = m.canvas.getContext('2d');
      this.again();
    } else {
      this.canvas = null;
      this.ctx = null;
    }
  }

  /** The scene worker's end of the channel. */
  connect(port: SceneWorkerPort): void {
    this.port = port;
    port.onmessage = (e: MessageEvent<FrameToPaint>) => this.received(e.data);
  }

  private received(m: FrameToPaint): void {
    try {
      this.paintFrame(m);
    } catch (error) {
      this.host.post(
        { type: 'error', message: error instanceof Error ? error.message : String(error) },
        [],
      );
    } finally {
      this.tell({ type: 'painted' });
    }
  }

  private paintFrame(m: FrameToPaint): void {
    if (m.settings) {
      this.paint = m.settings.paint;
      this.paintId = m.settings.id;
      if (this.fullWidth !== m.settings.width || this.fullHeight !== m.settings.height) {
        this.drafts.restart();
      }
      this.fullWidth = m.settings.width;
      this.fullHeight = m.settings.height;
    }
    if (!m.playing) {
      this.drafts.restart();
      this.lastPaintAt = 0;
    }
    let paintMs = 0;
    const { canvas, ctx, paint } = this;
    if (canvas && ctx && paint) {
      const t0 = this.host.now();
      // The time since the frame before includes its raster, done as the canvas committed.
      if (m.playing && this.lastPaintAt > 0) {
        this.drafts.painted(t0 - this.lastPaintAt, this.paintedDraft, true, frameBudgetMs(m.fps));
      }
      if (m.playing) this.lastPaintAt = t0;
      const frame = drawableFrame(m.copy, m.field);
      const draft = this.drafts.draft(paint.quality ?? 'auto', m.playing);
      // A draft is a backing store of DRAFT_SCALE the size, which the page's compositor
      // scales up to the canvas's box as it shows it: a quarter of the pixels to paint
      // and to hand over, and no scaling of our own.
      const scale = draft ? DRAFT_SCALE : 1;
      const width = Math.max(1, Math.ceil(this.fullWidth * scale));
      const height = Math.max(1, Math.ceil(this.fullHeight * scale));
      if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
      }
      paintScene(ctx, frame, { ...paint, dpr: paint.dpr * scale }, this.images, draft);
      this.paintedRevision = m.revision;
      this.paintedId = this.paintId;
      this.paintedDraft = draft;
      paintMs = this.host.now() - t0;
      this.forgetUnused(m.copy);
    }
    const copy = m.needs === 'none' ? null : m.needs === 'all' ? m.copy : brushesOnly(m.copy);
    this.host.post(
      {
        type: 'frame',
        frame: m.frame,
        steps: m.steps,
        simMs: m.simMs,
        paintMs,
        at: this.host.now(),
        revision: this.paintedRevision,
        paintId: this.paintedId,
        draft: this.paintedDraft,
        asks: m.asks,
        copy,
      },
      // The copy is this message's alone: moved, not cloned.
      copy ? (frameBuffers(copy) as Transferable[]) : [],
    );
  }

  private tell(m: FromPainter): void {
    this.port?.postMessage(m);
  }

  /** Something the frame does not carry changed what the canvas shows. */
  private again(): void {
    this.tell({ type: 'again' });
  }

  private decode(url: string): void {
    this.bitmaps.set(url, 'pending');
    this.host.decode(url).then(
      (bitmap) => {
        const before = this.bitmaps.get(url);
        if (typeof before === 'object') before.close();
        this.bitmaps.set(url, bitmap);
        this.again();
      },
      () => {
        // Drawn without its texture, as on the main thread; not tried again.
        this.bitmaps.set(url, 'failed');
      },
    );
  }

  /** Closes the decoded textures no stroke of the frame uses any more. */
  private forgetUnused(frame: FrameSnapshot): void {
    if (this.bitmaps.size === 0) return;
    const used = new Set<string>();
    for (const l of frame.layers) {
      for (const s of l.strokes) if (s.texture) used.add(s.texture.image);
    }
    for (const [url, entry] of this.bitmaps) {
      // A decode under way stays: the frame after may use it again.
      if (used.has(url) || entry === 'pending') continue;
      if (typeof entry === 'object') entry.close();
      this.bitmaps.delete(url);
    }
  }
}

/** The tools of the Energy tool read brush handles only. */
function brushesOnly(copy: FrameSnapshot): FrameSnapshot {
  return { ...copy, layers: copy.layers.map((l) => ({ ...l, strokes: [] })) };
}
