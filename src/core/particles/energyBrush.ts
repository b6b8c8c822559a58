import type { CustomParticle, EnergyBrush, Fade, Scene } from '../format/scene.ts';
import { createRng, hashString, jitter, type Rng } from '../math/rng.ts';
import { compactParticles, reserveParticle, type FlowParticles } from './flowParticles.ts';
import { length } from '../math/length.ts';
import { compileTint, tintAt, type CompiledTint } from './particleTint.ts';
import { TINT_STRIDE } from '../strokes/sampleTint.ts';
import {
  CUSTOM_FIELD_CODE,
  kindField,
  particleKind,
  type ParticleKind,
} from '../format/particleKinds.ts';

/**
 * What a brush whose particle the scene lacks emits (the loader refuses such a brush;
 * a document it has not checked may hold one): grey particles with a swirl's field.
 */
const UNKNOWN_COLOR = '#888888';
const UNKNOWN_FIELD_KIND = particleKind('swirl')!;

/**
 * A brush emits at most this many live particles; beyond it emission pauses until
 * some die. It bounds memory and time for a very slow brush on a very long path.
 */
export const MAX_PARTICLES_PER_BRUSH = 1024;
/** The shortest gap between emissions after randomness, in frames. */
const MIN_INTERVAL = 0.5;
/** Speed never fades below this fraction, or a particle with fade-in would never start. */
const MIN_SPEED_FADE = 0.05;

/** A custom particle, compiled: its key-frames' grids and cumulative lifetimes. */
export interface CompiledParticle {
  id: string;
  color: string;
  n: number;
  grids: Float64Array[];
  /** ends[k]: the age at which key-frame k ends. */
  ends: Float64Array;
  period: number;
  tint: CompiledTint | null;
}

export interface BrushState {
  id: string;
  doc: EnergyBrush;
  kind: ParticleKind;
  color: string;
  custom: CompiledParticle | null;
  /** The path as drawn, [x, y, …], and cumulative arc length per point. */
  path: Float64Array;
  cum: Float64Array;
  length: number;
  rng: Rng;
  /** Frame of the next emission. */
  nextEmit: number;
  /** Emissions so far, made or skipped at the particle cap: each one's flutter phase. */
  emitted: number;
  /** Which field its particles carry (a code of particleKinds.ts). */
  field: number;
  live: number;
  /** How its particles change colour: its own tint, else its custom particle's, else none. */
  tint: CompiledTint | null;
  /** The phases (radians) and angular rates (per frame) of its gust's two swells. */
  gustPhase: Float64Array;
  gustRate: Float64Array;
}

export function compileParticle(p: CustomParticle): CompiledParticle {
  const ends = new Float64Array(p.keyframes.length);
  let t = 0;
  p.keyframes.forEach((k, i) => {
    t += k.lifetime;
    ends[i] = t;
  });
  return {
    id: p.id,
    color: p.color,
    n: p.resolution,
    grids: p.keyframes.map((k) => Float64Array.from(k.field)),
    ends,
    period: t,
    tint: compileTint(p.tint),
  };
}

/**
 * The key-frame a time-varying particle shows at an age: key-frames play in order,
 * each for its lifetime, and the sequence repeats for particles that outlive it.
 */
export function keyframeAt(p: CompiledParticle, age: number): number {
  const t = p.period > 0 ? age % p.period : 0;
  for (let k = 0; k < p.ends.length; k++) if (t < p.ends[k]) return k;
  return p.ends.length - 1;
}

/** A brush's colour change: its own, else its custom particle's, else none. */
export function brushTint(doc: EnergyBrush, custom: CompiledParticle | null): CompiledTint | null {
  return doc.tint ? compileTint(doc.tint) : (custom?.tint ?? null);
}

export function compileBrush(
  scene: Scene,
  doc: EnergyBrush,
  customs: Map<string, CompiledParticle>,
): BrushState {
  const m = doc.path.length;
  const path = new Float64Array(m * 2);
  const cum = new Float64Array(m);
  for (let i = 0; i < m; i++) {
    path[i * 2] = doc.path[i][0];
    path[i * 2 + 1] = doc.path[i][1];
    if (i > 0)
      cum[i] =
        cum[i - 1] + length(path[i * 2] - path[i * 2 - 2], path[i * 2 + 1] - path[i * 2 - 1]);
  }
  const custom = customs.get(doc.particle) ?? null;
  const kind: ParticleKind = custom ? 'custom' : (doc.particle as ParticleKind);
  const builtin = custom ? undefined : particleKind(doc.particle);
  return {
    id: doc.id,
    doc,
    kind,
    color: custom ? custom.color : (builtin?.color ?? UNKNOWN_COLOR),
    custom,
    path,
    cum,
    length: m > 0 ? cum[m - 1] : 0,
    // Each brush its own stream, from the scene's seed and the brush's id.
    rng: createRng(hashString(doc.id, scene.seed)),
    nextEmit: 0,
    emitted: 0,
    live: 0,
    tint: brushTint(doc, custom),
    ...gustSwells(doc.id, scene),
    field: custom
      ? CUSTOM_FIELD_CODE
      : kindField(builtin ?? UNKNOWN_FIELD_KIND, doc.clockwise).code,
  };
}

/**
 * Emit stage: a brush emits a particle every `interval` frames (randomized per
 * particle), at the start of its path, with the layer's current motion offset.
 * A particle due between two frames starts as far along as it would have got.
 * Four numbers are drawn per emission whatever the randomness, so a brush's
 * stream does not depend on its settings.
 */
export function emitParticles(
  brushes: BrushState[],
  particles: FlowParticles,
  frame: number,
  offX: number,
  offY: number,
): void {
  for (let b = 0; b < brushes.length; b++) {
    const br = brushes[b];
    const d = br.doc;
    const rnd = d.randomness;
    while (br.nextEmit <= frame) {
      const interval = Math.max(MIN_INTERVAL, jitter(br.rng, d.interval, rnd.interval));
      // Speed, strength and size are kept as factors of the brush's own values, so a
      // change to the brush applies at once to the particles already on their way.
      const speed = Math.max(0, jitter(br.rng, 1, rnd.speed));
      let strength = jitter(br.rng, 1, rnd.strength);
      const gust = d.gust ?? 0;
      if (gust > 0) strength *= gustFactor(br, gust, br.nextEmit);
      const size = Math.max(1e-6, jitter(br.rng, 1, rnd.size));
      const late = frame - br.nextEmit;
      br.nextEmit += interval;
      const side = Math.sin(br.emitted++ * flutterPhaseStep(d));
      if (br.length <= 0 || br.live >= MAX_PARTICLES_PER_BRUSH) continue;
      const i = reserveParticle(particles);
      particles.brush[i] = b;
      particles.s[i] = late * speed * d.speed;
      particles.speed[i] = speed;
      particles.strength[i] = strength;
      particles.size[i] = size;
      particles.offX[i] = offX;
      particles.offY[i] = offY;
      particles.age[i] = late;
      particles.side[i] = side;
      particles.seg[i] = 0;
      br.live++;
    }
  }
}

/**
 * The periods of a gust's two swells, in seconds. In the ratio 2 : 3, so together
 * they repeat every GUST_CYCLE_SECONDS and a seamless loop can span them whole
 * (planLoop); the phases differ from brush to brush, so brushes gust out of step.
 */
const GUST_PERIODS = [3, 4.5];
/** The swells' common period, s. */
export const GUST_CYCLE_SECONDS = 9;

/**
 * A brush's gust swells: their phases from its id and the scene's seed (not from its
 * random stream, which stays as it was), their rates from the scene's frame rate.
 */
function gustSwells(id: string, scene: Scene): { gustPhase: Float64Array; gustRate: Float64Array } {
  const h = mix32(hashString(id, scene.seed ^ 0x9e3779b9));
  const gustPhase = Float64Array.of(
    ((h & 0xffff) / 0x10000) * 2 * Math.PI,
    ((h >>> 16) / 0x10000) * 2 * Math.PI,
  );
  const fps = scene.fps > 0 ? scene.fps : 60;
  const gustRate = Float64Array.from(GUST_PERIODS, (p) => (2 * Math.PI) / (p * fps));
  return { gustPhase, gustRate };
}

/**
 * murmur3's finalizer: every bit of the result depends on every bit of h. FNV-1a
 * alone changes little for a change in the last character, so the editor's brushes
 * b1, b2, … got phases a few hundredths of a turn apart and gusted in unison.
 */
function mix32(h: number): number {
  h ^= h >>> 16;
  h = Math.imul(h, 0x85ebca6b);
  h ^= h >>> 13;
  h = Math.imul(h, 0xc2b2ae35);
  h ^= h >>> 16;
  return h >>> 0;
}

/**
 * The gust at a frame: strength × (1 + gust·n(t)), n a smooth swell in [−1, 1] (two
 * sines, of 3 s and 4.5 s, weighted 0.6 and 0.4). Applied to each particle
 * as it is emitted, so a gust travels along the brush with its particles: a wind's
 * swell reaches the strands near its start first, and a flag's pole before its fly.
 */
export function gustFactor(br: BrushState, gust: number, frame: number): number {
  const n =
    0.6 * Math.sin(br.gustPhase[0] + br.gustRate[0] * frame) +
    0.4 * Math.sin(br.gustPhase[1] + br.gustRate[1] * frame);
  return 1 + gust * n;
}

/**
 * The flutter wave's length along a brush's path, in particle sizes. Particles
 * overlap (a default brush's are 36 px apart and 60 in size), so a side that flipped
 * from one particle to the next would cancel out; swinging over four sizes, the
 * tilts add up into a wave that travels with the particles (240 px and 80 frames
 * for a default brush: about a flag's length and a flap a second and a half).
 */
const FLUTTER_WAVELENGTH = 4;

/** Phase advance of the flutter wave from one emission to the next, radians. */
function flutterPhaseStep(d: EnergyBrush): number {
  return (2 * Math.PI * d.interval * d.speed) / (FLUTTER_WAVELENGTH * d.size);
}

/** Fade factor 0..1 at progress t along the path: ramps over `in` and `out` fractions. */
export function fadeFactor(fade: Fade | undefined, t: number): number {
  if (!fade) return 1;
  let f = 1;
  if (fade.in > 0) f = Math.min(f, t / fade.in);
  if (fade.out > 0) f = Math.min(f, (1 - t) / fade.out);
  return Math.max(0, Math.min(1, f));
}

const tintNow = new Float64Array(TINT_STRIDE);

/**
 * Move stage: each particle travels `speed` px per frame (speed faded over its
 * progress) along its brush's path by arc length, dies at the end, and gets this
 * frame's position, direction of travel, and faded size and strength.
 * Call after emitParticles for the same frame; writes positions for particles of
 * age 0 without moving them further.
 *
 * `flutter` (the layer's) tilts each particle's direction off its travel, to its
 * side: a wind along a flag then pushes it up and down in turn as the particles pass,
 * a wave that travels with them. That is how a real flag flaps: the vortices shed
 * alternately from its pole push it to one side and then the other; a push along
 * the cloth alone only stretches it, which its stretch constraint undoes.
 */
export function moveParticles(
  brushes: BrushState[],
  particles: FlowParticles,
  advance: boolean,
  flutter = 0,
): void {
  const alive = particles.alive;
  let dead = 0;
  for (let i = 0; i < particles.count; i++) {
    const br = brushes[particles.brush[i]];
    const fade = br.doc.fade;
    if (advance) {
      const t0 = particles.s[i] / br.length;
      particles.s[i] +=
        br.doc.speed * particles.speed[i] * Math.max(MIN_SPEED_FADE, fadeFactor(fade.speed, t0));
      particles.age[i] += 1;
    }
    const s = particles.s[i];
    if (s >= br.length) {
      alive[i] = 0;
      br.live--;
      dead++;
      continue;
    }
    alive[i] = 1;
    // Walk forward to the segment holding s.
    const cum = br.cum;
    let k = particles.seg[i];
    while (k < cum.length - 2 && cum[k + 1] <= s) k++;
    particles.seg[i] = k;
    const len = cum[k + 1] - cum[k];
    const u = len > 0 ? (s - cum[k]) / len : 0;
    const p = br.path;
    const ex = p[k * 2 + 2] - p[k * 2];
    const ey = p[k * 2 + 3] - p[k * 2 + 1];
    particles.x[i] = p[k * 2] + ex * u + particles.offX[i];
    particles.y[i] = p[k * 2 + 1] + ey * u + particles.offY[i];
    let dx = len > 0 ? ex / len : 0;
    let dy = len > 0 ? ey / len : 1;
    if (flutter > 0) {
      // d + side·flutter·d⊥, normalized: the push keeps its strength.
      const k = particles.side[i] * flutter;
      const norm = 1 / Math.sqrt(1 + k * k);
      const tx = (dx - k * dy) * norm;
      dy = (dy + k * dx) * norm;
      dx = tx;
    }
    particles.dx[i] = dx;
    particles.dy[i] = dy;
    const t = s / br.length;
    const r = Math.max(1e-3, br.doc.size * particles.size[i] * fadeFactor(fade.size, t));
    const e = br.doc.strength * particles.strength[i] * fadeFactor(fade.strength, t);
    particles.curSize[i] = r;
    particles.curStrength[i] = e;
    // What the influence loop needs per particle, worked out once per frame here.
    particles.invSize[i] = 1 / r;
    particles.gain[i] = e * r;
    particles.field[i] = br.field;
    if (br.custom) particles.keyframe[i] = keyframeAt(br.custom, particles.age[i]);
    if (br.tint) {
      tintAt(br.tint, t, tintNow, 0);
      particles.tintR[i] = tintNow[0];
      particles.tintG[i] = tintNow[1];
      particles.tintB[i] = tintNow[2];
      particles.tintMix[i] = tintNow[3];
      particles.tintOpacity[i] = tintNow[4];
      particles.tintAmount[i] = br.tint.amount;
      particles.tintRecovery[i] = br.tint.recovery;
    } else {
      particles.tintAmount[i] = 0;
    }
  }
  if (dead > 0) compactParticles(particles);
}
