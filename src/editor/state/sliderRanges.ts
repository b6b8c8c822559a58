/**
 * The editor's slider ranges for the numbers of the document: the span a hand
 * works in, inside what the loader accepts (SCENE_LIMITS; `test/sliderRanges.test.ts`
 * loads a scene at every end of every range), so a slider can never make a file
 * that does not open again.
 */
import { SCENE_LIMITS } from '../../core/index.ts';

export interface SliderRange {
  min: number;
  max: number;
  step: number;
}

const L = SCENE_LIMITS;

/** A brush's numbers (Energy tool). */
export const BRUSH_RANGES = {
  interval: { min: L.minBrushInterval, max: Math.min(120, L.maxBrushInterval), step: 1 },
  speed: { min: 0.2, max: Math.min(20, L.maxBrushSpeed), step: 0.1 },
  size: { min: 5, max: Math.min(300, L.maxBrushSize), step: 1 },
  strength: { min: 0, max: Math.min(3, L.maxBrushStrength), step: 0.05 },
} satisfies Record<string, SliderRange>;

/** A layer's numbers (the Layer section). Fractions are the loader's [0, 1]. */
export const LAYER_RANGES = {
  stretch: { min: 0, max: Math.min(60, L.maxStretch), step: 1 },
  rigidity: { min: 0, max: 1, step: 0.01 },
  elasticity: { min: 0, max: 0.2, step: 0.005 },
  flutter: { min: 0, max: 1, step: 0.05 },
  // Below 1: at 1 nothing damps the motion, and a swing never dies down.
  swing: { min: 0, max: 0.98, step: 0.01 },
  fold: { min: 0, max: 1, step: 0.05 },
} satisfies Record<string, SliderRange>;

/** A stroke's style (Draw tool). */
export const STROKE_RANGES = {
  width: { min: 0.5, max: Math.min(40, L.maxStrokeWidth), step: 0.5 },
  opacity: { min: 0, max: 1, step: 0.01 },
} satisfies Record<string, SliderRange>;
