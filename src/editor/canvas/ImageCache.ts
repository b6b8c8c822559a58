import { decodeTexture } from '../../playback/textures.ts';

/**
 * Decoded texture images by data URL, decoded on first use. `get` returns
 * undefined until an image is ready (the renderer skips textures it cannot get
 * yet), then calls `onReady` so the canvas draws again. An image that fails to
 * decode is remembered as failed and not tried again: its stroke is drawn without
 * texture rather than the page retrying every frame.
 */
export class ImageCache {
  private readonly images = new Map<string, HTMLImageElement | 'pending' | 'failed'>();

  constructor(private readonly onReady: () => void) {}

  get(url: string): HTMLImageElement | undefined {
    const entry = this.images.get(url);
    if (entry === undefined) {
      this.images.set(url, 'pending');
      decodeTexture(url).then(
        (image) => {
          this.images.set(url, image);
          this.onReady();
        },
        (e: unknown) => {
          this.images.set(url, 'failed');
          console.warn('A texture could not be decoded; its stroke is drawn without it.', e);
        },
      );
      return undefined;
    }
    return typeof entry === 'string' ? undefined : entry;
  }

  /** Forget images no longer used (by the document or the texture being placed). */
  keepOnly(urls: ReadonlySet<string>): void {
    for (const url of this.images.keys()) if (!urls.has(url)) this.images.delete(url);
  }
}
