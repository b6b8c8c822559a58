/**
 * Seeded randomness. The core never calls Math.random: every random number comes
 * from a stream seeded by the scene's seed and the id of what draws from it, so
 * adding a brush leaves every other brush's stream untouched.
 */

/** A 32-bit FNV-1a hash of a string, mixed with a numeric seed. */
export function hashString(text: string, seed = 0): number {
  let h = (0x811c9dc5 ^ seed) >>> 0;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h >>> 0;
}

/** State of a mulberry32 generator: one uint32, so it is cheap to keep per brush. */
export interface Rng {
  state: number;
}

export function createRng(seed: number): Rng {
  return { state: seed >>> 0 };
}

/** Uniform in [0, 1). mulberry32: tiny, fast and good enough for visual jitter. */
export function nextRandom(rng: Rng): number {
  let t = (rng.state = (rng.state + 0x6d2b79f5) >>> 0);
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}

/** value · (1 + fraction · u) with u uniform in [−1, 1): the brushes' "randomness %". */
export function jitter(rng: Rng, value: number, fraction: number): number {
  const u = nextRandom(rng) * 2 - 1;
  return value * (1 + fraction * u);
}
