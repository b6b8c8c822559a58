/**
 * A frame: the read-only view of a world that renderers and exporters read.
 * Arrays are views on the world's own buffers, valid until the next `step`;
 * copy what you keep.
 */

import type { ParticleKind } from '../format/particleKinds.ts';

export type { ParticleKind } from '../format/particleKinds.ts';

export interface StrokeView {
  id: string;
  layer: string;
  dynamic: boolean;
  closed: boolean;
  /** Number of samples. */
  count: number;
  /** Sample positions, [x0, y0, x1, y1, …], length 2·count. */
  xy: Float64Array;
  /** Line width per sample (the stroke's width scaled by pen pressure). */
  width: Float64Array;
  /** 1 where the sample is anchored. */
  anchored: Uint8Array;
  /**
   * 1 where the sample is under the rigidity constraint. A mesh's has a flag per
   * vertex (its outline's first, as in `vertices`): its painted rigid regions.
   */
  rigid: Uint8Array;
  color: string;
  opacity: number;
  fill: string | null;
  /**
   * A filled or textured stroke's mesh vertices [x, y, …]: the outline's samples first
   * (the first 2·count numbers are xy), then its interior vertices; the triangles and
   * the texture coordinates index it. Null for a stroke without a mesh.
   */
  vertices: Float64Array | null;
  /** Texture image (a data URL) and coordinates in 0..1 per mesh vertex (2 per vertex). */
  texture: { image: string; uv: Float64Array } | null;
  /**
   * Colour state per sample, once a tinting particle's layer has touched the stroke
   * (null before): 5 numbers per sample, q·r, q·g, q·b, mix m, opacity factor o, with
   * channels 0..1. Shown colour = own·(1 − m) + q (own: the line's or the fill's
   * colour); shown opacity = opacity·o.
   */
  tint: Float64Array | null;
  /** Triangles of the filled or textured region, indices into `vertices`; null otherwise. */
  triangles: Uint32Array | null;
}

export interface ParticleView {
  brush: string;
  kind: ParticleKind;
  /** The particle type: a built-in kind's id or a custom particle id. */
  particle: string;
  color: string;
  x: number;
  y: number;
  /** Unit direction of travel. */
  dx: number;
  dy: number;
  /** Radius in px, after randomness and fade. */
  size: number;
  /** Strength, after randomness and fade. */
  strength: number;
  clockwise: boolean;
}

export interface BrushView {
  id: string;
  particle: string;
  kind: ParticleKind;
  color: string;
  /** The path as it stands this frame (the layer's motion offset applied), [x0, y0, …]. */
  path: Float64Array;
  size: number;
}

export interface ForceView {
  id: string;
  kind: 'gravity' | 'wind' | 'attractor' | 'repeller';
  strength: number;
  /** Gravity's unit direction. */
  dx: number;
  dy: number;
  /** The path (wind) or the point (attractor, repeller) as it stands this frame, [x0, y0, …]. */
  path: Float64Array;
  size: number;
}

export interface LayerView {
  id: string;
  name: string;
  visible: boolean;
  running: boolean;
  strokes: StrokeView[];
  brushes: BrushView[];
  forces: ForceView[];
  particles: ParticleView[];
}

export interface Frame {
  /** Frames stepped since the world was compiled or reset (0 = the document's shapes). */
  frame: number;
  width: number;
  height: number;
  background: string;
  layers: LayerView[];
  /**
   * Velocity v(s) the layer's live particles give a sample at (x, y), in px per
   * unit time (multiply by t_g for the displacement of one step); written to out.
   */
  velocityAt(layerIndex: number, x: number, y: number, out: { x: number; y: number }): void;
}
