import type { Frame } from '../../core/index.ts';
import { decodeBitmap } from '../../player/textures.ts';
import { paintScene, type ScenePaint } from '../canvas/paintScene.ts';

/**
 * The scene canvas as a worker paints it: the OffscreenCanvas it was handed, its
 * backing store size, and the decoded textures. The scene worker uses one itself
 * where it cannot start a paint worker; otherwise the paint worker (paintWorker.ts)
 * holds it, and the scene worker sends it frame copies.
 */
export class ScenePainter {
  private canvas: OffscreenCanvas | null = null;
  private ctx: OffscreenCanvasRenderingContext2D | null = null;
  private readonly bitmaps = new Map<string, ImageBitmap | 'pending' | 'failed'>();
  private readonly images = {
    get: (url: string): ImageBitmap | undefined => {
      const entry = this.bitmaps.get(url);
      if (entry === undefined) this.decode(url);
      return typeof entry === 'object' ? entry : undefined;
    },
  };

  /** `onDecoded`: a texture is ready; what was painted without it is out of date. */
  constructor(private readonly onDecoded: () => void) {}

  attach(canvas: OffscreenCanvas): void {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
  }

  detach(): void {
    this.canvas = null;
    this.ctx = null;
  }

  /**
   * Paints the frame at the backing store size `width`×`height` (device px), resized
   * first if it changed (which clears it: the paint follows in the same task, so no
   * blank canvas is ever shown). Returns the time taken, ms; 0 when there is no canvas.
   */
  paint(frame: Frame, paint: ScenePaint, width: number, height: number): number {
    const { canvas, ctx } = this;
    if (!canvas || !ctx) return 0;
    const t0 = performance.now();
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    paintScene(ctx, frame, paint, this.images);
    // Never 0 once painted: 0 says "nothing painted" to the listeners.
    return Math.max(performance.now() - t0, 1e-3);
  }

  /** Closes the textures no stroke of the document uses any more. */
  forgetUnused(used: readonly string[]): void {
    const keep = new Set(used);
    for (const [url, entry] of this.bitmaps) {
      if (keep.has(url)) continue;
      if (typeof entry === 'object') entry.close();
      this.bitmaps.delete(url);
    }
  }

  private decode(url: string): void {
    this.bitmaps.set(url, 'pending');
    decodeBitmap(url).then(
      (bitmap) => {
        this.bitmaps.set(url, bitmap);
        this.onDecoded();
      },
      () => {
        // Drawn without its texture, as on the main thread; not tried again.
        this.bitmaps.set(url, 'failed');
      },
    );
  }
}
