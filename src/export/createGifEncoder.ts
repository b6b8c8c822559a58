import type { GifPalette } from 'gifenc';
import { ditherToPalette } from './ditherToPalette.ts';
import { gifenc } from './gifenc.ts';
import type { RGBAPixels } from './RGBAPixels.ts';

export interface GifOptions {
  /**
   * 'global': one palette for the whole animation (smaller file, no palette
   * flicker); 'per-frame': each frame quantized alone (best colours per frame).
   */
  palette?: 'global' | 'per-frame';
  /** Colours per palette, 2..256. */
  maxColors?: number;
  /** -1 plays once, 0 loops forever, n > 0 loops n extra times. */
  repeat?: number;
  /** Ordered dithering (see ditherToPalette); off by default, as the command line does. */
  dither?: boolean;
  /** Pixels with alpha under 128 become transparent (GIF has 1-bit alpha). */
  transparent?: boolean;
}

export interface GifEncoder {
  addFrame(rgba: RGBAPixels): void;
  /** Ends the stream and returns the file; the encoder cannot be used after. */
  finish(): Uint8Array;
}

/** GIF delays are hundredths of a second, and browsers slow anything under 2 to 10. */
const MIN_DELAY_CS = 2;

/**
 * A streaming GIF encoder (gifenc): frames go in one at a time, so a long
 * animation never sits in memory as RGBA.
 *
 * With the global palette and no `globalPalette` given, the palette is quantized
 * from the first frame. That suits Energy Brushes' animations: the strokes, fills
 * and textures of frame 0 are the ones that move later, so their colours are all
 * present from the start. Pass `globalPalette` (see `encodeGif`) to do better.
 */
export function createGifEncoder(
  width: number,
  height: number,
  fps: number,
  options: GifOptions & { globalPalette?: GifPalette } = {},
): GifEncoder {
  const {
    palette: mode = 'global',
    repeat = 0,
    globalPalette,
    dither = false,
    transparent = false,
  } = options;
  // With transparency the palette keeps alpha (0 or 255), and one entry is the clear colour.
  const format = transparent ? 'rgba4444' : 'rgb565';
  const maxColors = Math.max(2, Math.min(256, Math.round(options.maxColors ?? 256)));
  if (!(Number.isInteger(width) && width > 0 && Number.isInteger(height) && height > 0)) {
    throw new RangeError(`GIF size must be positive integers, got ${width}×${height}`);
  }
  if (!(fps > 0 && Number.isFinite(fps)))
    throw new RangeError(`GIF fps must be positive, got ${fps}`);
  const gif = gifenc.GIFEncoder();
  let palette: GifPalette | null = mode === 'global' ? (globalPalette ?? null) : null;
  let index = 0;
  let finished = false;

  return {
    addFrame(rgba) {
      if (finished) throw new Error('GIF encoder already finished');
      if (rgba.length !== width * height * 4) {
        throw new RangeError(
          `frame ${index} has ${rgba.length} bytes, expected ${width * height * 4}`,
        );
      }
      const framePalette =
        mode === 'per-frame' || !palette
          ? gifenc.quantize(rgba, maxColors, transparent ? { format, oneBitAlpha: true } : {})
          : palette;
      const clear = transparent ? framePalette.findIndex((c) => c[3] === 0) : -1;
      if (mode === 'global') palette = framePalette;
      // Delays accumulate in exact time and round there, so 30 fps alternates
      // 3, 3, 4 hundredths instead of drifting at 3.
      const delay = Math.max(
        MIN_DELAY_CS,
        Math.round(((index + 1) * 100) / fps) - Math.round((index * 100) / fps),
      );
      const indexed = dither
        ? ditherToPalette(rgba, width, framePalette, clear)
        : gifenc.applyPalette(rgba, framePalette, format);
      gif.writeFrame(indexed, width, height, {
        // The first frame's palette becomes the global table; later frames carry
        // their own only in per-frame mode.
        palette: index === 0 || mode === 'per-frame' ? framePalette : undefined,
        delay: delay * 10,
        repeat,
        // Disposal 2 clears each frame before the next, or clear pixels would show the last one.
        ...(clear >= 0 ? { transparent: true, transparentIndex: clear, dispose: 2 } : {}),
      });
      index++;
    },
    finish() {
      if (!finished) gif.finish();
      finished = true;
      return gif.bytes();
    },
  };
}
