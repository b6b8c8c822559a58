import type { Stroke } from '../format/scene.ts';
import { inRanges, sampleStroke } from './sampleStroke.ts';
import { createRigidSegment, type RigidSegment } from './rigidity.ts';
import { length } from '../math/length.ts';
import { restBend } from './restBend.ts';
import { meshInterior } from './meshInterior.ts';
import type { StrokeMesh } from './strokeMesh.ts';

/**
 * How far a stroke may grow. Chaotic flows stretch free lines exponentially and
 * resampling adds a sample every 6 px, so without a cap memory and time would grow
 * without bound. A stroke may grow to 8× its drawn sample count (at least 256,
 * at most 8,192 samples); at the cap, free segments are resampled more coarsely
 * (the spacing grows so the samples still fit), keeping the stroke's shape.
 */
export const STROKE_GROWTH = 8;
export const MIN_STROKE_CAPACITY = 256;
export const MAX_STROKE_CAPACITY = 8192;
/** Most vertices of a filled stroke's mesh: the interior lattice coarsens to fit. */
export const MAX_MESH_VERTICES = 4096;

/** One buffer of per-sample attributes; a stroke holds two and swaps them on resampling. */
export interface Samples {
  /** Positions [x, y, …]. */
  xy: Float64Array;
  /** Positions in the document, before the layer's motion offset: where anchored samples stay. */
  home: Float64Array;
  /** rest[i]: the stretch target length between samples i − 1 and i (rest[0]: the closing pair of a loop). */
  rest: Float64Array;
  /** bend[i]: sample i's distance from its triple's centroid in the drawn shape (see bend.ts). */
  bend: Float64Array;
  width: Float64Array;
  anchored: Uint8Array;
  rigid: Uint8Array;
  /** Index of the rigid segment a sample belongs to, or −1. */
  group: Int32Array;
  /** Texture coordinates [u, v, …] or null. */
  uv: Float64Array | null;
  /**
   * Colour state, TINT_STRIDE numbers per sample (see sampleTint.ts), and the rate at which
   * each sample recovers its own colour; null until a tinting particle's layer needs them.
   */
  tint: Float64Array | null;
  recovery: Float64Array | null;
  /**
   * Velocity [vx, vy, …] in px per frame, carried from one frame to the next by the
   * layer's swing (see inertia.ts); null until a layer with swing steps the stroke.
   */
  vel: Float64Array | null;
}

/** The runtime state of one stroke: typed arrays allocated once, updated in place. */
export interface StrokeState {
  id: string;
  doc: Stroke;
  dynamic: boolean;
  closed: boolean;
  /**
   * A dynamic stroke with `rigidBody`: moved and turned as a whole, its drawn shape
   * kept exactly (rigidBody.ts); never stretched, stiffened, resampled or turn-limited.
   */
  rigidBody: boolean;
  /**
   * Textured, or filled on a layer whose fills keep their form (materials.ts): a mesh
   * of fixed topology, never resampled (strokeMesh.ts).
   */
  meshed: boolean;
  /**
   * Filled on a layer of a fluid material: an outline that flows and is resampled like a
   * line; its triangles (the outline's, no interior) are made when a frame asks for them.
   */
  fluidFill: boolean;
  /** A fluid fill's samples moved since its triangles were made. */
  trianglesStale: boolean;
  capacity: number;
  count: number;
  /** The sampling distance the stroke was drawn at; resampling restores it. */
  spacing: number;
  s: Samples;
  /** The other buffer, written by resampling and then swapped with `s`. */
  spare: Samples;
  segments: RigidSegment[];
  triangles: Uint32Array;
  triangleCount: number;
  /** Anchored samples; none means the anchor stage can skip the stroke. */
  anchoredCount: number;
  /**
   * Samples and, for a meshed stroke, its interior vertices after them: the outline
   * is xy[0 .. 2·count), the mesh xy[0 .. 2·vertexCount). Equal to count for a line.
   */
  vertexCount: number;
  /** A meshed stroke's edges and rigidity solver (set up by compileStrokeAt). */
  mesh: StrokeMesh | null;
  /**
   * The drawn shape, for the elastic pull: the compiled samples' positions (before
   * the layer's offset), and the arc length at each (one more for a loop's closing
   * pair, so drawnArc[count] is the whole length).
   */
  drawn: Float64Array;
  drawnArc: Float64Array;
}

/**
 * A buffer's arrays as views on one ArrayBuffer: one allocation instead of nine. A
 * typed array's backing store is allocated outside V8's heap, each with a fixed cost
 * and external-memory accounting that brings garbage collections forward; one store
 * per array was a large share of a scene's compile time (bench/NOTES.md).
 */
export function allocSamples(capacity: number, textured: boolean): Samples {
  const c = capacity;
  const doubles = c * (textured ? 9 : 7);
  const buffer = new ArrayBuffer(doubles * 8 + c * 4 + c * 2);
  let at = 0;
  const f64 = (n: number) => {
    const a = new Float64Array(buffer, at, n);
    at += n * 8;
    return a;
  };
  const xy = f64(c * 2);
  const home = f64(c * 2);
  const rest = f64(c);
  const bend = f64(c);
  const width = f64(c);
  const uv = textured ? f64(c * 2) : null;
  const group = new Int32Array(buffer, at, c);
  at += c * 4;
  const anchored = new Uint8Array(buffer, at, c);
  const rigid = new Uint8Array(buffer, at + c, c);
  return {
    xy,
    home,
    rest,
    bend,
    width,
    anchored,
    rigid,
    group,
    uv,
    tint: null,
    recovery: null,
    vel: null,
  };
}

/**
 * Where a closed stroke's compiled samples start: the first sample that begins a run
 * of like samples (free, rigid or anchored, `cls`), so no constrained run wraps past
 * index 0 (resampling keeps index 0 where it is). Sample k of the compiled loop is
 * drawn sample (k + start) mod n; an open stroke, or a loop of one kind, starts at 0.
 */
function loopStart(cls: ArrayLike<number>, closed: boolean): number {
  const n = cls.length;
  if (!closed) return 0;
  for (let i = 0; i < n; i++) if (cls[i] !== cls[(i + n - 1) % n]) return i;
  return 0;
}

/**
 * The start (see loopStart) of a stroke's compiled samples among the samples of its
 * drawn points (`u`: their arc-length fractions, as sampleStroke gives them).
 */
export function compiledStart(
  u: ArrayLike<number>,
  doc: Pick<Stroke, 'closed' | 'anchors' | 'rigid'>,
): number {
  const cls = new Uint8Array(u.length);
  for (let i = 0; i < u.length; i++)
    cls[i] = inRanges(u[i], doc.anchors) ? 2 : inRanges(u[i], doc.rigid) ? 1 : 0;
  return loopStart(cls, doc.closed);
}

/**
 * Sample a drawn stroke at 6 px, turn its pressure into widths and its constraint
 * ranges into per-sample flags, give texture coordinates from the texture's
 * placement, and set up one as-rigid-as-possible solver per rigid segment. With
 * `meshFills` false (a fluid layer), a filled stroke stays an outline.
 */
export function compileStroke(doc: Stroke, meshFills = true): StrokeState {
  const smp = sampleStroke(doc.points, doc.closed);
  const n0 = smp.u.length;
  const textured = doc.texture !== null;
  const meshed = isMeshed(doc, meshFills, n0);
  const anchored0 = new Uint8Array(n0);
  const rigid0 = new Uint8Array(n0);
  for (let i = 0; i < n0; i++) {
    anchored0[i] = inRanges(smp.u[i], doc.anchors) ? 1 : 0;
    rigid0[i] = inRanges(smp.u[i], doc.rigid) ? 1 : 0;
  }
  // The same rule the editor's constraint brush uses to line its samples up with these.
  const start = compiledStart(smp.u, doc);
  const outline = new Float64Array(n0 * 2);
  for (let k = 0; k < n0; k++) {
    const i = (k + start) % n0;
    outline[k * 2] = smp.xy[i * 2];
    outline[k * 2 + 1] = smp.xy[i * 2 + 1];
  }
  // A meshed stroke keeps its vertices (no resampling): room for the outline and the
  // interior. A line may grow by resampling (STROKE_GROWTH).
  const interior = meshed
    ? meshInterior(outline, n0, smp.spacing, Math.max(0, MAX_MESH_VERTICES - n0))
    : new Float64Array(0);
  const vertexCount = n0 + interior.length / 2;
  const capacity = meshed
    ? vertexCount
    : Math.max(
        n0,
        Math.min(MAX_STROKE_CAPACITY, Math.max(MIN_STROKE_CAPACITY, n0 * STROKE_GROWTH)),
      );
  const s = allocSamples(capacity, textured);
  s.anchored.set(anchored0);
  s.rigid.set(rigid0);
  const flagsA = s.anchored.slice(0, n0);
  const flagsR = s.rigid.slice(0, n0);
  const tex = doc.texture;
  for (let k = 0; k < vertexCount; k++) {
    const i = (k + start) % n0;
    const x = k < n0 ? outline[k * 2] : interior[(k - n0) * 2];
    const y = k < n0 ? outline[k * 2 + 1] : interior[(k - n0) * 2 + 1];
    s.xy[k * 2] = s.home[k * 2] = x;
    s.xy[k * 2 + 1] = s.home[k * 2 + 1] = y;
    s.anchored[k] = k < n0 ? flagsA[i] : 0;
    s.rigid[k] = k < n0 ? flagsR[i] : 0;
    s.width[k] = k < n0 ? doc.width * Math.max(0.1, smp.pressure[i]) : doc.width;
    s.rest[k] = smp.spacing;
    s.group[k] = -1;
    if (s.uv && tex) {
      s.uv[k * 2] = (x - tex.x) / tex.width;
      s.uv[k * 2 + 1] = (y - tex.y) / tex.height;
    }
  }
  if (!smp.closed) s.rest[0] = 0;
  restBend(s.xy, n0, smp.closed, s.bend);
  const state: StrokeState = {
    id: doc.id,
    doc,
    dynamic: doc.dynamic,
    closed: smp.closed,
    rigidBody: doc.dynamic && doc.rigidBody === true,
    meshed,
    fluidFill: isFluidFill(doc, meshFills, n0),
    trianglesStale: true,
    capacity,
    count: n0,
    vertexCount,
    mesh: null,
    spacing: smp.spacing,
    s,
    spare: allocSamples(capacity, textured),
    segments: [],
    triangles: new Uint32Array(Math.max(0, meshed ? 2 * capacity : capacity - 2) * 3),
    triangleCount: 0,
    anchoredCount: s.anchored.reduce((a, b) => a + b, 0),
    drawn: s.xy.slice(0, n0 * 2),
    drawnArc: arcLengths(s.xy, n0, smp.closed),
  };
  // A mesh's painted rigidity acts on its regions (strokeMesh.ts), not along its outline.
  if (doc.dynamic && !meshed) findRigidSegments(state);
  return state;
}

/**
 * Whether a stroke of `count` drawn samples is a mesh: textured, or filled on a layer
 * whose fills keep their form (materials.ts); fewer than three samples enclose nothing.
 */
export function isMeshed(doc: Stroke, meshFills: boolean, count: number): boolean {
  return (doc.texture !== null || (doc.fill !== null && meshFills)) && count >= 3;
}

/** Whether a stroke of `count` drawn samples is a filled outline that flows (not a mesh). */
export function isFluidFill(doc: Stroke, meshFills: boolean, count: number): boolean {
  return !isMeshed(doc, meshFills, count) && doc.fill !== null && count >= 3;
}

/** Cumulative arc length at each of n points (and, for a loop, back at the first). */
function arcLengths(xy: Float64Array, n: number, closed: boolean): Float64Array {
  const arc = new Float64Array(n + (closed ? 1 : 0));
  for (let i = 1; i < arc.length; i++) {
    const j = i % n;
    arc[i] = arc[i - 1] + length(xy[j * 2] - xy[i * 2 - 2], xy[j * 2 + 1] - xy[i * 2 - 1]);
  }
  return arc;
}

/** Mark each maximal run of rigid samples as a segment with its own solver. */
function findRigidSegments(st: StrokeState): void {
  const { s, count } = st;
  let i = 0;
  while (i < count) {
    if (!s.rigid[i]) {
      i++;
      continue;
    }
    let j = i;
    while (j + 1 < count && s.rigid[j + 1]) j++;
    const id = st.segments.length;
    for (let k = i; k <= j; k++) s.group[k] = id;
    st.segments.push(createRigidSegment(s.xy, s.anchored, i, j));
    i = j + 1;
  }
}
