import type { Layer, Scene, Stroke } from '../format/scene.ts';
import { isFluidFill, isMeshed, type StrokeState } from '../strokes/strokeState.ts';
import {
  brushTint,
  compileBrush,
  compileParticle,
  type BrushState,
} from '../particles/energyBrush.ts';
import { compactParticles } from '../particles/flowParticles.ts';
import { packParticleItems } from '../particles/influence.ts';
import { buildParticleGrid } from '../particles/particleGrid.ts';
import { compileForces } from './staticForces.ts';
import { meshesFills } from '../format/materials.ts';
import { fitRigidBody } from '../strokes/rigidBody.ts';
import type { Vec } from '../math/fields.ts';
import { compileLayer, compileStrokeAt, type LayerState, type World } from './world.ts';

/**
 * Bring a running world in line with an edited document without restarting the
 * animation (the paper: changes apply instantly, with real-time feedback).
 * Objects are matched by id; an unchanged object (the same reference, as an
 * immutable edit leaves it) keeps its state. A stroke whose geometry or
 * constraints changed starts again from its drawn shape; one whose style changed
 * keeps its current shape. Brushes keep their live particles and random streams
 * whatever changed (a new path takes effect for the particles already on it);
 * particles of a removed brush disappear. Returns the same world, patched.
 */
export function patchWorld(world: World, scene: Scene): World {
  const particles = new Map(scene.particles.map((p) => [p.id, compileParticle(p)]));
  const oldLayers = new Map(world.layers.map((l) => [l.doc.id, l]));
  world.layers = scene.layers.map((doc) => {
    const old = oldLayers.get(doc.id);
    return old
      ? patchLayer(old, doc, scene, particles, world.frame)
      : compileLayer(doc, scene, particles, world.frame);
  });
  world.scene = scene;
  world.particles = particles;
  return world;
}

const GEOMETRY: (keyof Stroke)[] = [
  'points',
  'closed',
  'anchors',
  'rigid',
  'dynamic',
  'texture',
  'width',
];

function patchLayer(
  layer: LayerState,
  doc: Layer,
  scene: Scene,
  particles: World['particles'],
  frame: number,
): LayerState {
  if (layer.doc === doc) {
    // Custom particle definitions may still have changed: take their compiled form anew.
    for (const b of layer.brushes) {
      if (!b.custom) continue;
      b.custom = particles.get(b.custom.id) ?? b.custom;
      b.tint = brushTint(b.doc, b.custom);
    }
    return layer;
  }
  const oldStrokes = new Map(layer.strokes.map((s) => [s.id, s]));
  const meshFills = meshesFills(doc);
  layer.strokes = doc.strokes.map((sdoc) => {
    const old = oldStrokes.get(sdoc.id);
    // A fill that turns from a mesh into a fluid outline (or back) starts from its drawn shape.
    const sameKind =
      old !== undefined && old.meshed === isMeshed(sdoc, meshFills, old.drawn.length / 2);
    if (old && sameKind && old.doc === sdoc) return old;
    if (
      old &&
      sameKind &&
      GEOMETRY.every((k) => sameValue(old.doc[k], sdoc[k])) &&
      keepsBody(old, sdoc)
    )
      return restyle(old, sdoc, meshFills, layer.offset);
    return compileStrokeAt(sdoc, layer.offset, meshFills);
  });

  // Brushes: keep state by id; remap live particles to the new brush indices.
  const oldIndex = new Map(layer.brushes.map((b, i) => [b.id, i]));
  const remap = new Int32Array(layer.brushes.length).fill(-1);
  const brushes: BrushState[] = doc.brushes.map((bdoc, i) => {
    const j = oldIndex.get(bdoc.id);
    const fresh = compileBrush(scene, bdoc, particles);
    // A new brush starts emitting now rather than catching up from frame 0.
    fresh.nextEmit = frame;
    if (j === undefined) return fresh;
    remap[j] = i;
    const old = layer.brushes[j];
    // Keep the emission clock, the random stream and the live count; take the rest anew.
    return { ...fresh, rng: old.rng, nextEmit: old.nextEmit, emitted: old.emitted, live: old.live };
  });
  const p = layer.particles;
  for (let k = 0; k < p.count; k++) {
    const to = remap[p.brush[k]];
    p.alive[k] = to >= 0 ? 1 : 0;
    if (to >= 0) {
      p.brush[k] = to;
      p.seg[k] = 0; // the path may have changed: search its segment from the start
    }
  }
  compactParticles(p);
  // The grid listed the particles as they were: the field view may ask for the
  // velocity before the next step rebuilds it (a removed brush's particles, or
  // indices the compaction moved, would be read).
  buildParticleGrid(layer.grid, p);
  packParticleItems(layer.grid, p);
  layer.brushes = brushes;
  // Static forces hold no state: compiled anew (cheap) when the layer changed.
  if (doc.forces !== layer.doc.forces) layer.forces = compileForces(doc.forces);
  layer.doc = doc;
  return layer;
}

/** Equal as data: the same reference (an untouched immutable edit) or the same JSON. */
function sameValue(a: unknown, b: unknown): boolean {
  return a === b || JSON.stringify(a) === JSON.stringify(b);
}

/**
 * Whether a stroke can take its new rigid-body setting on its current samples: turned
 * off, any stroke (the flow takes over its shape); turned on, a mesh, whose vertices
 * are still its drawn ones (it snaps to the rigid fit of its shape now). A line turned
 * on starts again from its drawn shape: resampling has replaced its drawn samples.
 */
function keepsBody(st: StrokeState, doc: Stroke): boolean {
  const body = doc.dynamic && doc.rigidBody === true;
  return body === st.rigidBody || !body || st.meshed;
}

/** A stroke whose style changed: same samples, the new document for colour, fill and the like. */
function restyle(st: StrokeState, doc: Stroke, meshFills: boolean, offset: Vec): StrokeState {
  st.doc = doc;
  const body = doc.dynamic && doc.rigidBody === true;
  if (body && !st.rigidBody) fitRigidBody(st, offset);
  st.rigidBody = body;
  // A line that gains a fill on a fluid layer (or loses it) keeps its shape: only how it is drawn changes.
  st.fluidFill = isFluidFill(doc, meshFills, st.drawn.length / 2);
  st.trianglesStale = true;
  return st;
}
