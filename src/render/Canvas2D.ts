/**
 * The part of the Canvas 2D API the renderer uses, typed structurally so that the
 * browser's `CanvasRenderingContext2D` and a Node implementation (@napi-rs/canvas)
 * both fit without the renderer importing either.
 *
 * `Image` is whatever the context's `drawImage` accepts; the caller decodes
 * textures (decoding is platform-specific and asynchronous) and hands them in.
 */
export interface Canvas2D<Image = unknown> {
  // Styles are `unknown` because implementations type them as unions of their own
  // gradient/pattern classes; the renderer assigns CSS colour strings, gradients it
  // made with createLinearGradient and patterns it made with createPattern.
  fillStyle: unknown;
  strokeStyle: unknown;
  lineWidth: number;
  lineCap: string;
  lineJoin: string;
  globalAlpha: number;
  save(): void;
  restore(): void;
  setTransform(a: number, b: number, c: number, d: number, e: number, f: number): void;
  beginPath(): void;
  closePath(): void;
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  arc(x: number, y: number, r: number, start: number, end: number, anticlockwise?: boolean): void;
  fill(fillRule?: 'nonzero' | 'evenodd'): void;
  stroke(): void;
  clip(fillRule?: 'nonzero' | 'evenodd'): void;
  fillRect(x: number, y: number, w: number, h: number): void;
  clearRect(x: number, y: number, w: number, h: number): void;
  drawImage(image: Image, dx: number, dy: number): void;
  createLinearGradient(x0: number, y0: number, x1: number, y1: number): CanvasGradientLike;
  /** The image as a fill, in the current user space (a textured mesh's triangles). */
  createPattern(image: Image, repetition: 'no-repeat'): unknown;
}

export interface CanvasGradientLike {
  addColorStop(offset: number, color: string): void;
}

/** A decoded texture as `draw` needs it: something with a pixel size. */
export interface DrawableImage {
  width: number;
  height: number;
}

/** Data URL → decoded image; a `Map` fits. Missing entries are skipped (still decoding). */
export interface ImageLookup<Image> {
  get(url: string): Image | undefined;
}

/** The path calls alone: what the ink outline tracers need (a canvas, or an SVG path recorder). */
export type PathSink = Pick<Canvas2D, 'moveTo' | 'lineTo' | 'arc' | 'closePath'>;
