/**
 * The particle being designed (paper: "Designing New Flow Particles"), as plain
 * functions over immutable values: key-frames each hold the raw sketch and its
 * divergence-free projection, with the divergence of both for the panel to show.
 * Only the projected fields go into the document (`toParticle`); the raw sketch
 * lives as long as the design session.
 */
import {
  BUILTIN_PARTICLES,
  divergenceNorm,
  presetSketch,
  projectDivergenceFree,
  roundField,
  type CustomParticle,
  type ParticlePreset,
  type Tint,
} from '../../core/index.ts';

export const NEW_RESOLUTION = 24;
export const DEFAULT_LIFETIME = 6;

export interface DraftKeyframe {
  /** Stable key for React lists (key-frames move). */
  key: number;
  lifetime: number;
  raw: Float64Array;
  /** The raw sketch made divergence-free and rounded as the document keeps it. */
  projected: Float64Array;
  divergenceRaw: number;
  divergenceProjected: number;
  /** The strokes sketched into `raw` since it was last cleared, drawn faintly under the arrows. */
  strokes: readonly SketchStroke[];
}

/** A finished sketch (or erase) stroke, in the particle's local frame. */
export interface SketchStroke {
  points: readonly (readonly [number, number])[];
  erase: boolean;
  /** The brush's radius, local units. */
  radius: number;
}

export interface DesignDraft {
  /** The document particle this design edits live, or null before it is saved. */
  sourceId: string | null;
  name: string;
  color: string;
  resolution: number;
  keyframes: DraftKeyframe[];
  /** How its particles change the colour of what they pass; null: not at all. */
  tint: Tint | null;
  /** Index of the key-frame shown on the canvas. */
  active: number;
}

let nextKey = 1;

/** A key-frame from a raw sketch, projected now. */
export function keyframeFromRaw(raw: Float64Array, n: number, lifetime: number): DraftKeyframe {
  const projected = Float64Array.from(roundField(projectDivergenceFree(raw, n)));
  return {
    key: nextKey++,
    lifetime,
    raw,
    projected,
    divergenceRaw: divergenceNorm(raw, n),
    divergenceProjected: divergenceNorm(projected, n),
    strokes: [],
  };
}

export function emptyKeyframe(n: number, lifetime = DEFAULT_LIFETIME): DraftKeyframe {
  return keyframeFromRaw(new Float64Array(2 * n * n), n, lifetime);
}

export function newDraft(name = 'New particle', color = '#c026d3'): DesignDraft {
  return {
    sourceId: null,
    name,
    color,
    resolution: NEW_RESOLUTION,
    keyframes: [emptyKeyframe(NEW_RESOLUTION)],
    tint: null,
    active: 0,
  };
}

/** A document particle opened for editing: its stored fields are the sketch (already projected). */
export function draftFromParticle(p: CustomParticle): DesignDraft {
  return {
    sourceId: p.id,
    name: p.name,
    color: p.color,
    resolution: p.resolution,
    keyframes: p.keyframes.map((k) =>
      keyframeFromRaw(Float64Array.from(k.field), p.resolution, k.lifetime),
    ),
    tint: p.tint ?? null,
    active: 0,
  };
}

/** A preset as a new, unsaved design: its sketch raw, then projected. */
export function draftFromPreset(preset: ParticlePreset): DesignDraft {
  const sketch = presetSketch(preset);
  return {
    sourceId: null,
    name: sketch.name,
    color: sketch.color,
    resolution: sketch.resolution,
    keyframes: sketch.keyframes.map((k) =>
      keyframeFromRaw(Float64Array.from(k.field), sketch.resolution, k.lifetime),
    ),
    tint: sketch.tint ?? null,
    active: 0,
  };
}

/** The design as a document particle: projected fields, under `id`. */
export function toParticle(d: DesignDraft, id: string): CustomParticle {
  return {
    id,
    name: d.name.trim() || id,
    color: d.color,
    resolution: d.resolution,
    keyframes: d.keyframes.map((k) => ({ lifetime: k.lifetime, field: Array.from(k.projected) })),
    tint: d.tint,
  };
}

/** A particle id from its name (`Hot ember` → `hot-ember`), not among `taken` nor a built-in. */
export function particleIdFor(name: string, taken: ReadonlySet<string>): string {
  const slug =
    name
      .toLowerCase()
      .normalize('NFKD')
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '')
      .slice(0, 40) || 'particle';
  const reserved = new Set<string>([...taken, ...BUILTIN_PARTICLES]);
  if (!reserved.has(slug)) return slug;
  let k = 2;
  while (reserved.has(`${slug}-${k}`)) k++;
  return `${slug}-${k}`;
}

// ——— Key-frame list operations: each returns a new draft ———

function withKeyframes(d: DesignDraft, keyframes: DraftKeyframe[], active: number): DesignDraft {
  return { ...d, keyframes, active: Math.max(0, Math.min(keyframes.length - 1, active)) };
}

export function addKeyframe(d: DesignDraft): DesignDraft {
  const ks = [...d.keyframes];
  ks.splice(d.active + 1, 0, emptyKeyframe(d.resolution, d.keyframes[d.active].lifetime));
  return withKeyframes(d, ks, d.active + 1);
}

export function duplicateKeyframe(d: DesignDraft): DesignDraft {
  const k = d.keyframes[d.active];
  const copy = { ...k, key: nextKey++, raw: k.raw.slice(), projected: k.projected.slice() };
  const ks = [...d.keyframes];
  ks.splice(d.active + 1, 0, copy);
  return withKeyframes(d, ks, d.active + 1);
}

/** Moves the active key-frame one place earlier (-1) or later (+1); it stays active. */
export function moveKeyframe(d: DesignDraft, by: -1 | 1): DesignDraft {
  const to = d.active + by;
  if (to < 0 || to >= d.keyframes.length) return d;
  const ks = [...d.keyframes];
  [ks[d.active], ks[to]] = [ks[to], ks[d.active]];
  return withKeyframes(d, ks, to);
}

/** Removes the active key-frame; the last one cannot be removed (a particle needs one). */
export function removeKeyframe(d: DesignDraft): DesignDraft {
  if (d.keyframes.length <= 1) return d;
  const ks = d.keyframes.filter((_, i) => i !== d.active);
  return withKeyframes(d, ks, d.active);
}

export function setLifetime(d: DesignDraft, index: number, lifetime: number): DesignDraft {
  const ks = d.keyframes.map((k, i) => (i === index ? { ...k, lifetime } : k));
  return { ...d, keyframes: ks };
}

/**
 * Replaces the active key-frame's raw sketch and projects it: a finished sketch
 * stroke (`stroke`, kept to be drawn), or Clear (no stroke: the strokes go too).
 */
export function commitRaw(d: DesignDraft, raw: Float64Array, stroke?: SketchStroke): DesignDraft {
  const old = d.keyframes[d.active];
  const k = {
    ...keyframeFromRaw(raw, d.resolution, old.lifetime),
    key: old.key,
    strokes: stroke ? [...old.strokes, stroke] : [],
  };
  return { ...d, keyframes: d.keyframes.map((x, i) => (i === d.active ? k : x)) };
}
