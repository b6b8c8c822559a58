import type { Layer, Scene, Stroke } from '../format/scene.ts';
import type { LayerState } from './layerState.ts';
import type { Frame, LayerView, StrokeView } from './frame.ts';
import { compileStroke, type StrokeState } from '../strokes/strokeState.ts';
import {
  compileBrush,
  compileParticle,
  emitParticles,
  moveParticles,
  type CompiledParticle,
} from '../particles/energyBrush.ts';
import { createFlowParticles } from '../particles/flowParticles.ts';
import { createParticleGrid } from '../particles/particleGrid.ts';
import { addVelocity } from '../particles/influence.ts';
import { influenceStage } from './influenceStage.ts';
import { elasticStage } from './elasticStage.ts';
import { applyStretch } from '../strokes/stretch.ts';
import { solveRigidSegment } from '../strokes/rigidity.ts';
import { resampleStroke } from '../strokes/resample.ts';
import { triangulateOutline } from '../strokes/triangulate.ts';
import { createStrokeMesh, stiffenMesh, stretchMesh } from '../strokes/strokeMesh.ts';
import { applyBend } from '../strokes/bend.ts';
import { limitTurns } from '../strokes/limitTurns.ts';
import { meshesFills } from '../format/materials.ts';
import { motionOffset } from './motion.ts';
import { addForceVelocity, compileForces } from './staticForces.ts';
import type { Vec } from '../math/fields.ts';
import { applyTint } from './tint.ts';
import { enableTint, TINT_STRIDE } from '../strokes/sampleTint.ts';
import { carryMomentum, measureVelocity, stopInertia } from './inertia.ts';
import { rigidityStrength } from '../format/rigidityScale.ts';
import { fitRigidBody } from '../strokes/rigidBody.ts';

/** The stages of one step, in order (docs/ARCHITECTURE.md §2). */
export const STAGES = [
  'motion',
  'emit',
  'move',
  'inertia',
  'influence',
  'tint',
  'elastic',
  'anchor',
  'body',
  'stretch',
  'rigidity',
  'velocity',
  'resample',
  'triangulate',
] as const;
export type Stage = (typeof STAGES)[number];

export type { LayerState };

/** Runtime state compiled from a scene: typed arrays of samples, live particles, RNG state. */
export interface World {
  scene: Scene;
  /** Frames stepped since compile or reset. */
  frame: number;
  layers: LayerState[];
  particles: Map<string, CompiledParticle>;
}

/** Build the world for a validated scene: the document's initial shapes, frame 0. */
export function compile(scene: Scene): World {
  const particles = new Map(scene.particles.map((p) => [p.id, compileParticle(p)]));
  const layers = scene.layers.map((doc) => compileLayer(doc, scene, particles, 0));
  return { scene, frame: 0, layers, particles };
}

/**
 * A layer as drawn, placed at its motion offset of `frame`; its brushes emit from
 * that frame on (a layer added mid-animation does not catch up from frame 0).
 */
export function compileLayer(
  doc: Layer,
  scene: Scene,
  particles: World['particles'],
  frame: number,
): LayerState {
  const offset = { x: 0, y: 0 };
  motionOffset(doc.motion, frame, offset);
  const brushes = doc.brushes.map((b) => compileBrush(scene, b, particles));
  for (const b of brushes) b.nextEmit = frame;
  return {
    doc,
    strokes: doc.strokes.map((s) => compileStrokeAt(s, offset, meshesFills(doc))),
    brushes,
    particles: createFlowParticles(),
    grid: createParticleGrid(),
    forces: compileForces(doc.forces),
    offset,
  };
}

/**
 * A stroke as drawn, its anchored (or, if static, all) samples at the layer's offset;
 * a filled or textured one meshed, once, from its drawn shape.
 */
export function compileStrokeAt(doc: Stroke, offset: Vec, meshFills = true): StrokeState {
  const st = compileStroke(doc, meshFills);
  if (st.meshed) {
    const interior = st.vertexCount - st.count;
    const { home, anchored, rigid } = st.s;
    st.triangleCount = triangulateOutline(home, st.count, st.triangles, interior);
    const { vertexCount, triangles, triangleCount, count } = st;
    st.mesh = createStrokeMesh(home, vertexCount, triangles, triangleCount, anchored, rigid, count);
    // The interior vertices of painted rigid regions are rigid too (for the display).
    const regions = st.mesh.regions;
    if (regions) for (let i = count; i < vertexCount; i++) rigid[i] = regions.inRegion[i];
  }
  placeAnchored(st, offset);
  return st;
}

/** The recovery tool: back to the document's initial shapes, as at frame 0. */
export function reset(world: World): void {
  Object.assign(world, compile(world.scene));
}

/**
 * Advance one frame, layer by layer; layers that are not running stay as they are.
 * `probe`, if given, is called after each stage (benchmarks time them).
 */
export function step(world: World, probe?: (stage: Stage) => void): void {
  const t = world.frame;
  for (const layer of world.layers) {
    if (layer.doc.running) stepLayer(layer, t, probe);
  }
  world.frame = t + 1;
}

/**
 * One layer's step: the stages of STAGES in order, each a function of the layer (the
 * paper's emit, move, influence, anchor, stretch, rigidity, resample, triangulate and
 * the extensions between them, which at their defaults change nothing).
 */
function stepLayer(layer: LayerState, t: number, probe?: (stage: Stage) => void): void {
  const { doc, brushes, particles, offset } = layer;

  // This frame's motion-script offset; emitted particles keep their own.
  motionOffset(doc.motion, t + 1, offset);
  probe?.('motion');
  emitParticles(brushes, particles, t, offset.x, offset.y);
  probe?.('emit');
  moveParticles(brushes, particles, true, doc.flutter ?? 0);
  probe?.('move');
  inertiaStage(layer);
  probe?.('inertia');
  influenceStage(layer);
  probe?.('influence');
  tintStage(layer);
  probe?.('tint');
  elasticStage(layer);
  probe?.('elastic');
  anchorStage(layer);
  probe?.('anchor');
  bodyStage(layer);
  probe?.('body');
  stretchStage(layer);
  probe?.('stretch');
  rigidityStage(layer);
  probe?.('rigidity');
  velocityStage(layer);
  probe?.('velocity');
  resampleStage(layer);
  probe?.('resample');
  triangulateStage(layer);
  probe?.('triangulate');
}

/**
 * The inertia stage (an extension): with `swing` > 0 free samples keep that share of
 * last frame's motion. Swing turned off: what the strokes carried is dropped, so
 * turned on again they start at rest.
 */
function inertiaStage(layer: LayerState): void {
  const swing = layer.doc.swing ?? 0;
  const strokes = layer.strokes;
  if (swing > 0) for (const st of strokes) if (st.dynamic) carryMomentum(st, swing);
  if (!(swing > 0)) for (const st of strokes) if (st.s.vel) stopInertia(st);
}

/**
 * The tint stage (an extension): colour and opacity from tinting particles, recovering
 * elsewhere. Strokes get their colour state when their layer first has such a brush.
 */
function tintStage(layer: LayerState): void {
  const { strokes, brushes, particles, grid } = layer;
  const tinting = brushes.some((b) => b.tint !== null);
  for (const st of strokes) {
    if (!st.dynamic) continue;
    if (!st.s.tint) {
      if (!tinting) continue;
      enableTint(st);
    }
    applyTint(st, particles, grid);
  }
}

/** The anchor stage: anchored samples at home + offset; static strokes move only with the layer. */
function anchorStage(layer: LayerState): void {
  for (const st of layer.strokes) placeAnchored(st, layer.offset);
}

/**
 * The rigid-body stage (an extension): the drawn shape, moved and turned to fit where
 * the flow, the pull and the anchors put its vertices. The later shape stages skip them.
 */
function bodyStage(layer: LayerState): void {
  for (const st of layer.strokes) if (st.rigidBody) fitRigidBody(st, layer.offset);
}

/** The stretch stage: along a line's pairs, or over a mesh's edges (then the outline's bend). */
function stretchStage(layer: LayerState): void {
  const doc = layer.doc;
  if (!(doc.stretch > 0)) return;
  for (const st of layer.strokes) {
    if (!st.dynamic || st.rigidBody) continue;
    if (st.mesh) {
      stretchMesh(st.mesh, st.s.xy, st.s.anchored, doc.stretch, doc.fold ?? 0);
      applyBend(st);
    } else applyStretch(st, doc.stretch);
  }
}

/**
 * The rigidity stage: per rigid segment of a line; over a mesh's triangles. The file's
 * rigidity is on an even scale; the constraint takes its strength.
 */
function rigidityStage(layer: LayerState): void {
  const doc = layer.doc;
  const rigidity = rigidityStrength(doc.rigidity);
  if (!(rigidity > 0)) return;
  for (const st of layer.strokes) {
    if (!st.dynamic || st.rigidBody) continue;
    if (st.segments.length > 0) applyRigidity(st, rigidity);
    if (st.mesh) stiffenMesh(st.mesh, st.s.xy, rigidity, doc.stretch);
  }
}

/** The velocity stage (with swing on): what each sample did this frame, constraints included. */
function velocityStage(layer: LayerState): void {
  const swing = layer.doc.swing ?? 0;
  if (swing > 0) for (const st of layer.strokes) if (st.dynamic) measureVelocity(st);
}

/**
 * The resample stage: free segments of lines back to the drawn spacing, then no turn
 * sharper than 60° that the drawing does not have (limitTurns, its rigid samples
 * weighted by the layer's rigidity strength). Meshes keep their vertices (their
 * topology and texture coordinates are fixed); rigid bodies keep their drawn samples.
 */
function resampleStage(layer: LayerState): void {
  const rigidity = rigidityStrength(layer.doc.rigidity);
  for (const st of layer.strokes) {
    if (!st.dynamic || st.meshed || st.rigidBody) continue;
    resampleStroke(st);
    limitTurns(st, rigidity);
  }
}

/**
 * The triangulate stage: meshes keep the triangles they were made with; a fluid fill is
 * drawn from its outline, so its triangles are made when a frame asks (trianglesOf).
 */
function triangulateStage(layer: LayerState): void {
  for (const st of layer.strokes) if (st.fluidFill && st.dynamic) st.trianglesStale = true;
}

/** Anchored samples (and every sample of a static stroke) sit at home + offset. */
function placeAnchored(st: StrokeState, offset: Vec): void {
  const all = !st.dynamic;
  if (!all && st.anchoredCount === 0) return;
  const { xy, home, anchored } = st.s;
  for (let i = 0; i < st.vertexCount; i++) {
    if (!all && !anchored[i]) continue;
    xy[i * 2] = home[i * 2] + offset.x;
    xy[i * 2 + 1] = home[i * 2 + 1] + offset.y;
  }
}

function applyRigidity(st: StrokeState, strength: number): void {
  const { group } = st.s;
  // Rigid runs keep their samples through resampling, in order; find where each starts now.
  let next = 0;
  for (let i = 0; i < st.count && next < st.segments.length; i++) {
    if (group[i] !== next) continue;
    solveRigidSegment(st.segments[next], st.s.xy, i, strength);
    next++;
  }
}

/** A read-only view of the world for renderers: views on the world's arrays. */
export function frameOf(world: World): Frame {
  const s = world.scene;
  const layers = world.layers.map((layer): LayerView => {
    const strokes = layer.strokes.map((st): StrokeView => {
      const n = st.count;
      const d = st.doc;
      return {
        id: st.id,
        layer: layer.doc.id,
        dynamic: st.dynamic,
        closed: st.closed,
        count: n,
        xy: st.s.xy.subarray(0, n * 2),
        width: st.s.width.subarray(0, n),
        anchored: st.s.anchored.subarray(0, n),
        rigid: st.s.rigid.subarray(0, st.meshed ? st.vertexCount : n),
        color: d.color,
        opacity: d.opacity,
        fill: d.fill,
        vertices: st.meshed ? st.s.xy.subarray(0, st.vertexCount * 2) : null,
        texture:
          d.texture && st.s.uv
            ? { image: d.texture.image, uv: st.s.uv.subarray(0, st.vertexCount * 2) }
            : null,
        tint: st.s.tint ? st.s.tint.subarray(0, n * TINT_STRIDE) : null,
        get triangles() {
          return trianglesOf(st);
        },
      };
    });
    const p = layer.particles;
    const particles = [];
    for (let i = 0; i < p.count; i++) {
      const br = layer.brushes[p.brush[i]];
      particles.push({
        brush: br.id,
        kind: br.kind,
        particle: br.doc.particle,
        color: br.color,
        x: p.x[i],
        y: p.y[i],
        dx: p.dx[i],
        dy: p.dy[i],
        size: p.curSize[i],
        strength: p.curStrength[i],
        clockwise: br.doc.clockwise,
      });
    }
    const brushes = layer.brushes.map((br) => {
      const path = new Float64Array(br.path.length);
      for (let i = 0; i < path.length; i += 2) {
        path[i] = br.path[i] + layer.offset.x;
        path[i + 1] = br.path[i + 1] + layer.offset.y;
      }
      return {
        id: br.id,
        particle: br.doc.particle,
        kind: br.kind,
        color: br.color,
        path,
        size: br.doc.size,
      };
    });
    const forces = layer.forces.map((f) => {
      const path = new Float64Array(f.path.length);
      for (let k = 0; k < path.length; k += 2) {
        path[k] = f.path[k] + layer.offset.x;
        path[k + 1] = f.path[k + 1] + layer.offset.y;
      }
      return {
        id: f.id,
        kind: f.kind,
        strength: f.strength,
        dx: f.dx,
        dy: f.dy,
        path,
        size: f.size,
      };
    });
    return {
      id: layer.doc.id,
      name: layer.doc.name,
      visible: layer.doc.visible,
      running: layer.doc.running,
      strokes,
      brushes,
      particles,
      forces,
    };
  });
  return {
    frame: world.frame,
    width: s.width,
    height: s.height,
    background: s.background,
    layers,
    velocityAt(layerIndex, x, y, out) {
      out.x = 0;
      out.y = 0;
      const layer = world.layers[layerIndex];
      if (!layer) return;
      addVelocity(layer.brushes, layer.particles, layer.grid, x, y, out);
      addForceVelocity(layer.forces, x, y, layer.offset.x, layer.offset.y, out);
    },
  };
}

/** A stroke's triangles: a mesh's own, a fluid fill's made now if its outline moved; else null. */
function trianglesOf(st: StrokeState): Uint32Array | null {
  if (st.fluidFill && st.trianglesStale) {
    st.triangleCount = triangulateOutline(st.s.xy, st.count, st.triangles);
    st.trianglesStale = false;
  }
  return st.meshed || st.fluidFill ? st.triangles.subarray(0, st.triangleCount * 3) : null;
}

/** Total samples in the world, for statistics and benchmarks. */
export function sampleCount(world: World): number {
  let n = 0;
  for (const l of world.layers) for (const st of l.strokes) n += st.count;
  return n;
}

/** Live flow particles in the world. */
export function particleCount(world: World): number {
  let n = 0;
  for (const l of world.layers) n += l.particles.count;
  return n;
}
