import { defaultLayer, emptyScene, type Scene } from '../../core/index.ts';

/**
 * What `New` opens: the default scene size, frame rate and background, no custom
 * particles, one empty layer "Layer 1", and the seed given (a new one for each new
 * scene, so two new scenes do not share their randomness).
 */
export function blankScene(seed: number): Scene {
  return { ...emptyScene(), seed, layers: [defaultLayer('l1', 'Layer 1')] };
}

/** A seed for a new scene: an integer in 1..2³¹−1, inside the loader's 32-bit range. */
export function newSeed(): number {
  return 1 + Math.floor(Math.random() * 0x7ffffffe);
}
