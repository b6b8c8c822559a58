/**
 * The painter: the scene canvas, painted off the main thread and beside the scene
 * worker that steps the world (sceneWorker.ts). It is sent one frame at a time (a
 * copy, with the paint settings when they change), paints it, tells the main thread
 * what the canvas now shows, passing the copy on for the tools, and asks for the
 * next. A large scene's step and its paint (most of it software rasterization) then
 * each take a core: the medium bench scene stepped 3–4 times and then painted, one
 * after the other, every 60–90 ms.
 */
import { decodeBitmap } from '../../playback/textures.ts';
import { paintScene, type ScenePaint } from '../canvas/paintScene.ts';
import { drawableFrame, frameBuffers, type FrameSnapshot } from './copyFrame.ts';
import { DRAFT_SCALE, DraftChooser, frameBudgetMs } from './draftPlayback.ts';
import type { FrameToPaint, FromPainter, FromWorker, ToPainter } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToPainter>) => void) | null;
  postMessage(message: FromWorker, transfer?: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;

let port: MessagePort | null = null;
let canvas: OffscreenCanvas | null = null;
let ctx: OffscreenCanvasRenderingContext2D | null = null;
let paint: ScenePaint | null = null;
let paintId = 0;
/** What the canvas shows: the document revision, the paint settings, a draft or not. */
let paintedRevision = 0;
let paintedId = 0;
let paintedDraft = false;
/** Draft playback's chooser; the backing store's size at full quality, device px. */
const drafts = new DraftChooser();
let fullWidth = 0;
let fullHeight = 0;
/** When the last frame was painted while playing (0: none since the play started). */
let lastPaintAt = 0;

const bitmaps = new Map<string, ImageBitmap | 'pending' | 'failed'>();
const images = {
  get(url: string): ImageBitmap | undefined {
    const entry = bitmaps.get(url);
    if (entry === undefined) decode(url);
    return typeof entry === 'object' ? entry : undefined;
  },
};

scope.onmessage = (e: MessageEvent<ToPainter>) => {
  const m = e.data;
  if (m.type === 'port') {
    port = m.port;
    port.onmessage = (e: MessageEvent<FrameToPaint>) => received(e.data);
  } else if (m.type === 'canvas') {
    canvas = m.canvas;
    ctx = canvas.getContext('2d');
    again();
  } else {
    canvas = null;
    ctx = null;
  }
};

function received(m: FrameToPaint): void {
  try {
    paintFrame(m);
  } catch (error) {
    scope.postMessage({
      type: 'error',
      message: error instanceof Error ? error.message : String(error),
    });
  } finally {
    tell({ type: 'painted' });
  }
}

function paintFrame(m: FrameToPaint): void {
  if (m.settings) {
    paint = m.settings.paint;
    paintId = m.settings.id;
    if (fullWidth !== m.settings.width || fullHeight !== m.settings.height) drafts.restart();
    fullWidth = m.settings.width;
    fullHeight = m.settings.height;
  }
  if (!m.playing) {
    drafts.restart();
    lastPaintAt = 0;
  }
  let paintMs = 0;
  if (canvas && ctx && paint) {
    const t0 = performance.now();
    // The time since the frame before includes its raster, done as the canvas committed.
    if (m.playing && lastPaintAt > 0) {
      drafts.painted(t0 - lastPaintAt, paintedDraft, true, frameBudgetMs(m.fps));
    }
    if (m.playing) lastPaintAt = t0;
    const frame = drawableFrame(m.copy, m.field);
    const draft = drafts.draft(paint.quality ?? 'auto', m.playing);
    // A draft is a backing store of DRAFT_SCALE the size, which the page's compositor
    // scales up to the canvas's box as it shows it: a quarter of the pixels to paint
    // and to hand over, and no scaling of our own.
    const scale = draft ? DRAFT_SCALE : 1;
    const width = Math.max(1, Math.ceil(fullWidth * scale));
    const height = Math.max(1, Math.ceil(fullHeight * scale));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    paintScene(ctx, frame, { ...paint, dpr: paint.dpr * scale }, images, draft);
    paintedRevision = m.revision;
    paintedId = paintId;
    paintedDraft = draft;
    paintMs = performance.now() - t0;
    forgetUnused(m.copy);
  }
  const copy = m.needs === 'none' ? null : m.needs === 'all' ? m.copy : brushesOnly(m.copy);
  scope.postMessage(
    {
      type: 'frame',
      frame: m.frame,
      steps: m.steps,
      simMs: m.simMs,
      paintMs,
      at: performance.now(),
      revision: paintedRevision,
      paintId: paintedId,
      draft: paintedDraft,
      asks: m.asks,
      copy,
    },
    // The copy is this message's alone: moved, not cloned.
    copy ? (frameBuffers(copy) as Transferable[]) : [],
  );
}

/** The tools of the Energy tool read brush handles only. */
function brushesOnly(copy: FrameSnapshot): FrameSnapshot {
  return { ...copy, layers: copy.layers.map((l) => ({ ...l, strokes: [] })) };
}

function tell(m: FromPainter): void {
  port?.postMessage(m);
}

/** Something the frame does not carry changed what the canvas shows. */
function again(): void {
  tell({ type: 'again' });
}

function decode(url: string): void {
  bitmaps.set(url, 'pending');
  decodeBitmap(url).then(
    (bitmap) => {
      const before = bitmaps.get(url);
      if (typeof before === 'object') before.close();
      bitmaps.set(url, bitmap);
      again();
    },
    () => {
      // Drawn without its texture, as on the main thread; not tried again.
      bitmaps.set(url, 'failed');
    },
  );
}

/** Closes the decoded textures no stroke of the frame uses any more. */
function forgetUnused(frame: FrameSnapshot): void {
  if (bitmaps.size === 0) return;
  const used = new Set<string>();
  for (const l of frame.layers) for (const s of l.strokes) if (s.texture) used.add(s.texture.image);
  for (const [url, entry] of bitmaps) {
    // A decode under way stays: the frame after may use it again.
    if (used.has(url) || entry === 'pending') continue;
    if (typeof entry === 'object') entry.close();
    bitmaps.delete(url);
  }
}
