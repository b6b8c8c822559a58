/** Pixels as canvases give them: RGBA, 4 bytes per pixel, row-major. */
export type RGBAPixels = Uint8Array | Uint8ClampedArray;
