// gifenc 1.0.3 ships no types. Only what src/export uses is declared. The package
// resolves differently in Node and in bundlers: import it through src/export/gifenc.ts.
declare module 'gifenc' {
  export type GifPalette = number[][];
  export type GifFormat = 'rgb565' | 'rgb444' | 'rgba4444';

  export interface GifFrameOptions {
    palette?: GifPalette;
    /** Frame delay in milliseconds (stored as hundredths of a second). */
    delay?: number;
    /** -1 once, 0 forever, n > 0 that many extra times. */
    repeat?: number;
    transparent?: boolean;
    transparentIndex?: number;
    dispose?: number;
    first?: boolean;
  }

  export interface GifStream {
    writeFrame(index: Uint8Array, width: number, height: number, options?: GifFrameOptions): void;
    finish(): void;
    bytes(): Uint8Array;
    bytesView(): Uint8Array;
    reset(): void;
  }

  export interface Gifenc {
    GIFEncoder(options?: { auto?: boolean; initialCapacity?: number }): GifStream;
    quantize(
      rgba: Uint8Array | Uint8ClampedArray,
      maxColors: number,
      options?: { format?: GifFormat; oneBitAlpha?: boolean | number; clearAlpha?: boolean },
    ): GifPalette;
    applyPalette(
      rgba: Uint8Array | Uint8ClampedArray,
      palette: GifPalette,
      format?: GifFormat,
    ): Uint8Array;
  }

  export const GIFEncoder: Gifenc['GIFEncoder'];
  export const quantize: Gifenc['quantize'];
  export const applyPalette: Gifenc['applyPalette'];
  const gifenc: Gifenc | Gifenc['GIFEncoder'];
  export default gifenc;
}
