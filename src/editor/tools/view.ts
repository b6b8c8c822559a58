/**
 * The canvas view: where the scene sits on the screen. A point of the scene at
 * (x, y) appears at (x·zoom + view.x, y·zoom + view.y) CSS px from the canvas's
 * top-left corner. Pure functions, so pan and zoom are tested without a browser.
 */

export interface View {
  /** CSS px per scene px. */
  zoom: number;
  /** Where the scene's origin lands, in CSS px from the canvas's top-left corner. */
  x: number;
  y: number;
}

export interface Vec {
  x: number;
  y: number;
}

/** Zoom limits: far enough out to see a large scene whole, in to single samples. */
export const MIN_ZOOM = 0.05;
export const MAX_ZOOM = 32;

export function sceneToScreen(view: View, p: Vec): Vec {
  return { x: p.x * view.zoom + view.x, y: p.y * view.zoom + view.y };
}

export function screenToScene(view: View, p: Vec): Vec {
  return { x: (p.x - view.x) / view.zoom, y: (p.y - view.y) / view.zoom };
}

/**
 * The view that shows the whole scene centred in a canvas of `width × height` CSS
 * px, with at least `margin` px of pasteboard around it. A canvas too small for
 * the margin still shows the scene, just without it.
 */
export function fitView(
  sceneWidth: number,
  sceneHeight: number,
  width: number,
  height: number,
  margin = 32,
): View {
  const m = Math.min(margin, width / 4, height / 4);
  const fit = Math.min((width - 2 * m) / sceneWidth, (height - 2 * m) / sceneHeight);
  const zoom = clampZoom(Number.isFinite(fit) && fit > 0 ? fit : 1);
  return { zoom, x: (width - sceneWidth * zoom) / 2, y: (height - sceneHeight * zoom) / 2 };
}

export function clampZoom(zoom: number): number {
  return Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, zoom));
}

/** Zoom by `factor` around a screen point: the scene point under it stays under it. */
export function zoomAt(view: View, screen: Vec, factor: number): View {
  const zoom = clampZoom(view.zoom * factor);
  const k = zoom / view.zoom;
  return { zoom, x: screen.x - (screen.x - view.x) * k, y: screen.y - (screen.y - view.y) * k };
}

export function panView(view: View, dx: number, dy: number): View {
  return { zoom: view.zoom, x: view.x + dx, y: view.y + dy };
}

/**
 * The zoom factor of one wheel event. A mouse wheel notch (~100 px of deltaY) zooms
 * by about 16 %; a trackpad pinch arrives as a wheel event with ctrlKey and small
 * deltas, so it gets a steeper curve to feel as direct as the fingers.
 */
export function wheelZoomFactor(deltaY: number, deltaMode: number, ctrlKey: boolean): number {
  // deltaMode 1 counts lines, 2 pages; bring both to pixels.
  const px = deltaMode === 1 ? deltaY * 16 : deltaMode === 2 ? deltaY * 400 : deltaY;
  const k = ctrlKey ? 0.01 : 0.0015;
  // Cap one event at ×1.65 so a fast flick or a large page delta cannot jump wildly.
  return Math.exp(Math.max(-0.5, Math.min(0.5, -px * k)));
}
