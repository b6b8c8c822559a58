/** Where a scene of `width × height` goes in an area: letterboxed, aspect kept. */
export interface CanvasFit {
  /** CSS size of the canvas element. */
  cssWidth: number;
  cssHeight: number;
  /** Backing store size, in device pixels. */
  pixelWidth: number;
  pixelHeight: number;
  /** Device pixels per scene px, the renderer's `scale`. */
  scale: number;
}

export function fitCanvas(
  sceneWidth: number,
  sceneHeight: number,
  areaWidth: number,
  areaHeight: number,
  devicePixelRatio: number,
): CanvasFit {
  const dpr = Number.isFinite(devicePixelRatio) && devicePixelRatio > 0 ? devicePixelRatio : 1;
  const fit = Math.max(0, Math.min(areaWidth / sceneWidth, areaHeight / sceneHeight));
  const cssWidth = Math.max(1, Math.floor(sceneWidth * fit));
  const cssHeight = Math.max(1, Math.floor(sceneHeight * fit));
  const pixelWidth = Math.max(1, Math.round(cssWidth * dpr));
  const pixelHeight = Math.max(1, Math.round(cssHeight * dpr));
  // One scale for both axes (the aspect is kept); width decides, height is within a pixel.
  return { cssWidth, cssHeight, pixelWidth, pixelHeight, scale: pixelWidth / sceneWidth };
}
