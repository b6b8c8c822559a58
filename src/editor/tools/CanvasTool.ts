import type { EditorStore } from '../state/editorStore.ts';
import type { Simulation } from '../live/Simulation.ts';

/** One pointer position as a tool sees it. */
export interface ToolPointer {
  /** Scene coordinates. */
  x: number;
  y: number;
  /** Pen pressure 0..1; undefined for a mouse or a finger, which report no real pressure. */
  pressure: number | undefined;
  /** Whether the pointer is over the canvas element (false while captured outside it). */
  inCanvas: boolean;
  /** Alt (Option on a Mac) is held: a tool's "do the other thing" (a new brush on a handle). */
  alt?: boolean;
}

/** What tools may use: the document (through the store), the live frame, the zoom. */
export interface ToolContext {
  store: EditorStore;
  sim: Simulation;
  /** CSS px per scene px: turns on-screen sizes (hit radii, spacing) into scene px. */
  zoom(): number;
  /** A decoded image by data URL, or undefined while it is still decoding. */
  image(url: string): HTMLImageElement | undefined;
}

/**
 * A canvas tool: a small state machine, idle until `down` takes a gesture, active
 * until `up` or `cancel`. Pointer input is only collected while active; the
 * document changes once, at `up` (one undo step per gesture).
 */
export interface CanvasTool {
  /** Pointer pressed (primary button, pen or finger); false if the tool ignores it. */
  down(p: ToolPointer): boolean;
  /** Pointer moved while the gesture is active (called once per coalesced event). */
  move(p: ToolPointer): void;
  up(p: ToolPointer): void;
  /** Abandon the gesture (Esc, a lost pointer, a second finger): no edit. */
  cancel(): void;
  /** The CSS cursor over p (null: not over the canvas). */
  cursor(p: ToolPointer | null): string;
  /** Once per animation frame, before drawing: commit live work collected since the last. */
  tick?(): void;
  /** The pointer hovers at p without a gesture (null: it left), for a brush outline. */
  hover?(p: ToolPointer | null): void;
  /**
   * Draw the gesture in progress on top of the frame. The context is set to scene
   * coordinates; `scale` is device px per scene px (for hairlines of fixed width).
   */
  drawOverlay(ctx: CanvasRenderingContext2D, scale: number): void;
}
