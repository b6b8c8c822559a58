/**
 * The layer-step worker's protocol: slots of a shared Int32Array. The main thread
 * writes a step number to ASKED and wakes the worker; the worker steps (or, when
 * REPORT holds that number, posts its positions) and writes the number to DONE.
 */
export const ASKED = 0;
export const DONE = 1;
export const REPORT = 2;
export const SLOTS = 3;
/** Written to ASKED: the worker ends. */
export const QUIT = -1;

/** One layer's stroke positions (xy of every vertex), for comparisons. */
export interface LayerPositions {
  id: string;
  strokes: Float64Array[];
}
