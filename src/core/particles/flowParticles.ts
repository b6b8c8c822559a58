/**
 * The live flow particles of one layer, as parallel typed arrays (structure of
 * arrays): each particle q carries its brush, its distance along the brush's path,
 * its own speed, strength and size as factors of its brush's (the randomness drawn
 * at emission; 1 without randomness), the layer's
 * motion offset when it was emitted (so it keeps its own trajectory, paper Fig. 18),
 * and its age (for time-varying particles). Position, direction and the faded size
 * and strength are recomputed by the move stage every frame.
 */
export interface FlowParticles {
  count: number;
  capacity: number;
  brush: Int32Array;
  /** Distance travelled along the path, px. */
  s: Float64Array;
  speed: Float64Array;
  strength: Float64Array;
  size: Float64Array;
  offX: Float64Array;
  offY: Float64Array;
  /** Frames since emission. */
  age: Float64Array;
  /** −1..1, which side its flutter tilts it to (see moveParticles), set at emission. */
  side: Float64Array;
  /** Path segment the particle is on (a search hint; paths are walked forward). */
  seg: Int32Array;
  /** Scratch for the move stage: 1 for particles that live on. */
  alive: Uint8Array;
  // Derived each frame by the move stage:
  x: Float64Array;
  y: Float64Array;
  dx: Float64Array;
  dy: Float64Array;
  curSize: Float64Array;
  curStrength: Float64Array;
  /** 1 / curSize, and e·r = curStrength·curSize: what the influence loop multiplies by. */
  invSize: Float64Array;
  gain: Float64Array;
  /**
   * Its tint this frame (see tint.ts): the target colour premultiplied by its mix,
   * the mix, the opacity factor; the pull (0: no tint) and the recovery it leaves.
   */
  tintR: Float64Array;
  tintG: Float64Array;
  tintB: Float64Array;
  tintMix: Float64Array;
  tintOpacity: Float64Array;
  tintAmount: Float64Array;
  tintRecovery: Float64Array;
  /** The field to evaluate (a code of particleKinds.ts) and, for custom particles, the key-frame. */
  field: Uint8Array;
  keyframe: Int32Array;
}

const FIELDS = [
  's',
  'speed',
  'strength',
  'size',
  'offX',
  'offY',
  'age',
  'side',
  'x',
  'y',
  'dx',
  'dy',
  'curSize',
  'curStrength',
  'invSize',
  'gain',
  'tintR',
  'tintG',
  'tintB',
  'tintMix',
  'tintOpacity',
  'tintAmount',
  'tintRecovery',
] as const;

export function createFlowParticles(capacity = 64): FlowParticles {
  const f = () => new Float64Array(capacity);
  // Every field in one literal: an object grown field by field with keyed stores
  // goes to dictionary mode in V8, and the influence loop's reads of it are then slow.
  return {
    count: 0,
    capacity,
    brush: new Int32Array(capacity),
    s: f(),
    speed: f(),
    strength: f(),
    size: f(),
    offX: f(),
    offY: f(),
    age: f(),
    side: f(),
    seg: new Int32Array(capacity),
    alive: new Uint8Array(capacity),
    x: f(),
    y: f(),
    dx: f(),
    dy: f(),
    curSize: f(),
    curStrength: f(),
    invSize: f(),
    gain: f(),
    tintR: f(),
    tintG: f(),
    tintB: f(),
    tintMix: f(),
    tintOpacity: f(),
    tintAmount: f(),
    tintRecovery: f(),
    field: new Uint8Array(capacity),
    keyframe: new Int32Array(capacity),
  };
}

/** Make room for one more particle (doubling: amortized, and rare once a scene runs). */
export function reserveParticle(p: FlowParticles): number {
  if (p.count === p.capacity) {
    const cap = p.capacity * 2;
    const grow = <T extends Float64Array | Int32Array | Uint8Array>(a: T): T => {
      const b = new (a.constructor as new (n: number) => T)(cap);
      b.set(a);
      return b;
    };
    p.brush = grow(p.brush);
    p.seg = grow(p.seg);
    p.alive = grow(p.alive);
    p.field = grow(p.field);
    p.keyframe = grow(p.keyframe);
    for (const f of FIELDS) p[f] = grow(p[f]);
    p.capacity = cap;
  }
  return p.count++;
}

/** Keep the particles for which `alive[i]` is 1, in order. */
export function compactParticles(p: FlowParticles): void {
  const alive = p.alive;
  let w = 0;
  for (let i = 0; i < p.count; i++) {
    if (!alive[i]) continue;
    if (w !== i) {
      p.brush[w] = p.brush[i];
      p.seg[w] = p.seg[i];
      p.field[w] = p.field[i];
      p.keyframe[w] = p.keyframe[i];
      for (const f of FIELDS) p[f][w] = p[f][i];
    }
    w++;
  }
  p.count = w;
}
