import type { Layer, Scene, Stroke } from './scene.ts';
import type { Frame, LayerView, StrokeView } from './frame.ts';
import { compileStroke, type StrokeState } from './strokeState.ts';
import {
  compileBrush,
  compileParticle,
  emitParticles,
  moveParticles,
  type BrushState,
  type CompiledParticle,
} from './energyBrush.ts';
import { createFlowParticles, type FlowParticles } from './flowParticles.ts';
import { buildParticleGrid, createParticleGrid, type ParticleGrid } from './particleGrid.ts';
import { addVelocities, addVelocity, packParticleItems, TIME_STEP } from './influence.ts';
import { influenceKernel } from './influenceKernel.ts';
import { applyStretch } from './stretch.ts';
import { solveRigidSegment } from './rigidity.ts';
import { resampleStroke } from './resample.ts';
import { triangulateOutline } from './triangulate.ts';
import { createStrokeMesh, stiffenMesh, stretchMesh } from './strokeMesh.ts';
import { applyBend } from './bend.ts';
import { limitTurns } from './limitTurns.ts';
import { meshesFills } from './materials.ts';
import { motionOffset } from './motion.ts';
import { addForceVelocity, compileForces, type CompiledForce } from './staticForces.ts';
import type { Vec } from './fields.ts';
import { length } from './length.ts';
import { applyTint, enableTint, TINT_STRIDE } from './tint.ts';
import { carryMomentum, measureVelocity, stopInertia } from './inertia.ts';
import { rigidityStrength } from './rigidityScale.ts';
import { fitRigidBody } from './rigidBody.ts';

/** The stages of one step, in order (DESIGN §3). */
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

/** Runtime state of one layer: its strokes, brushes and live flow particles. */
export interface LayerState {
  doc: Layer;
  strokes: StrokeState[];
  brushes: BrushState[];
  particles: FlowParticles;
  grid: ParticleGrid;
  forces: CompiledForce[];
  /** The motion-script offset of the current frame. */
  offset: Vec;
}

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
 * Advance one frame (DESIGN §3), layer by layer; layers that are not running stay
 * as they are. `probe`, if given, is called after each stage (benchmarks time them).
 */
export function step(world: World, probe?: (stage: Stage) => void): void {
  const t = world.frame;
  for (const layer of world.layers) {
    if (layer.doc.running) stepLayer(layer, t, probe);
  }
  world.frame = t + 1;
}

function stepLayer(layer: LayerState, t: number, probe?: (stage: Stage) => void): void {
  const { doc, strokes, brushes, particles, grid, forces, offset } = layer;

  // 1. Motion script: this frame's offset; emitted particles keep their own.
  motionOffset(doc.motion, t + 1, offset);
  probe?.('motion');

  // 2–3. Emit, then move every particle along its brush path.
  emitParticles(brushes, particles, t, offset.x, offset.y);
  probe?.('emit');
  moveParticles(brushes, particles, true, doc.flutter ?? 0);
  probe?.('move');

  // 3b. Inertia (an extension): free samples keep a share of last frame's motion.
  const swing = doc.swing ?? 0;
  if (swing > 0) for (const st of strokes) if (st.dynamic) carryMomentum(st, swing);
  // Swing turned off: what the strokes carried is dropped, so turned on again they start at rest.
  if (!(swing > 0)) for (const st of strokes) if (st.s.vel) stopInertia(st);
  probe?.('inertia');

  // 4. Influence: p′ = p + t_g·v(s) for every free dynamic sample, v from the
  // flow particles and the static forces.
  buildParticleGrid(grid, particles);
  packParticleItems(grid, particles);
  if (particles.count > 0 || forces.length > 0) {
    const v: Vec = { x: 0, y: 0 };
    const tg = TIME_STEP;
    // The WebAssembly kernel sums the whole layer at once (vel: its strokes end to
    // end, from `base`); the JS loop, a stroke at a time. The same bits either way.
    const kernel = influenceKernel();
    const layerVel = kernel?.layerVelocities(brushes, particles, grid, strokes);
    let at = 0;
    for (const st of strokes) {
      if (!st.dynamic) continue;
      const { xy, anchored } = st.s;
      const n = st.vertexCount;
      let vel: Float64Array;
      let base = 0;
      if (layerVel) {
        vel = layerVel;
        base = at;
        at += n * 2;
      } else addVelocities(brushes, particles, grid, xy, anchored, n, (vel = velocityScratch(n)));
      if (forces.length === 0) {
        for (let i = 0; i < n * 2; i += 2) {
          if (anchored[i >> 1]) continue;
          xy[i] += tg * vel[base + i];
          xy[i + 1] += tg * vel[base + i + 1];
        }
        continue;
      }
      for (let i = 0; i < n; i++) {
        if (anchored[i]) continue;
        v.x = vel[base + i * 2];
        v.y = vel[base + i * 2 + 1];
        addForceVelocity(forces, xy[i * 2], xy[i * 2 + 1], offset.x, offset.y, v);
        xy[i * 2] += tg * v.x;
        xy[i * 2 + 1] += tg * v.y;
      }
    }
  }
  probe?.('influence');

  // 4b. Tint (an extension): colour and opacity from tinting particles, recovering
  // elsewhere. Strokes get their colour state when their layer first has such a brush.
  const tinting = brushes.some((b) => b.tint !== null);
  for (const st of strokes) {
    if (!st.dynamic) continue;
    if (!st.s.tint) {
      if (!tinting) continue;
      enableTint(st);
    }
    applyTint(st, particles, grid);
  }
  probe?.('tint');

  // 4c. Elastic pull (an extension): free samples back toward their drawn place.
  const elasticity = doc.elasticity ?? 0;
  if (elasticity > 0) for (const st of strokes) if (st.dynamic) pullElastic(st, elasticity, offset);
  probe?.('elastic');

  // 5. Anchor: p′ = p (plus the layer's motion); static strokes move only with the layer.
  for (const st of strokes) placeAnchored(st, offset);
  probe?.('anchor');

  // 5b. Rigid bodies (an extension): the drawn shape, moved and turned to fit where
  // the flow, the pull and the anchors put its vertices. The later shape stages skip them.
  for (const st of strokes) if (st.rigidBody) fitRigidBody(st, offset);
  probe?.('body');

  // 6. Stretch: along a line's pairs, or over a mesh's edges (then the outline's bend).
  if (doc.stretch > 0) {
    for (const st of strokes) {
      if (!st.dynamic || st.rigidBody) continue;
      if (st.mesh) {
        stretchMesh(st.mesh, st.s.xy, st.s.anchored, doc.stretch, doc.fold ?? 0);
        applyBend(st);
      } else applyStretch(st, doc.stretch);
    }
  }
  probe?.('stretch');

  // 7. Rigidity: per rigid segment of a line; over a mesh's triangles.
  // The file's rigidity is on an even scale; the constraint takes its strength.
  const rigidity = rigidityStrength(doc.rigidity);
  if (rigidity > 0) {
    for (const st of strokes) {
      if (!st.dynamic || st.rigidBody) continue;
      if (st.segments.length > 0) applyRigidity(st, rigidity);
      if (st.mesh) stiffenMesh(st.mesh, st.s.xy, rigidity, doc.stretch);
    }
  }
  probe?.('rigidity');

  // 7b. Velocity: what each sample did this frame, constraints included (inertia.ts).
  if (swing > 0) for (const st of strokes) if (st.dynamic) measureVelocity(st);
  probe?.('velocity');

  // 8. Resample free segments of lines back to the drawn spacing; meshes keep their
  // vertices (their topology and texture coordinates are fixed).
  // Then no turn sharper than 60° that the drawing does not have (limitTurns). Rigid
  // bodies keep their drawn samples.
  for (const st of strokes) {
    if (!st.dynamic || st.meshed || st.rigidBody) continue;
    resampleStroke(st);
    limitTurns(st, rigidity);
  }
  probe?.('resample');

  // 9. Triangulate: meshes keep the triangles they were made with; a fluid fill is
  // drawn from its outline, so its triangles are made when a frame asks (trianglesOf).
  for (const st of strokes) if (st.fluidFill && st.dynamic) st.trianglesStale = true;
  probe?.('triangulate');
}

let velocity = new Float64Array(1024);

/** Zeroed room for `count` samples' velocities [vx, vy, …], reused by every stroke. */
function velocityScratch(count: number): Float64Array {
  if (velocity.length < count * 2) velocity = new Float64Array(count * 4);
  velocity.fill(0, 0, count * 2);
  return velocity;
}

/**
 * The elastic pull: p′ = p + e·(d(u) + o − p) for each free sample, d the drawn
 * shape, u the sample's arc-length fraction along the stroke as it is now, and o
 * the layer's motion offset.
 *
 * Why a pull: the flow and the constraints only ever move samples, so a line pushed
 * out of a brush's path stays out of it and the scene settles into a still picture.
 * With the pull each stroke is a damped system driven by the periodic emission,
 * which settles into a periodic motion instead (a contraction under a periodic force
 * has a periodic orbit): the paper's "stable and perfectly repetitive" pattern.
 * Why by arc length: resampling adds and removes samples every frame, so a sample has
 * no lasting drawn place of its own; its fraction along the stroke does not depend on
 * how the stroke is sampled, and evenly spaced samples get evenly spaced targets,
 * which agree with the stretch constraint instead of fighting it.
 */
function pullElastic(st: StrokeState, e: number, offset: Vec): void {
  if (st.meshed) return pullMeshElastic(st, e, offset);
  const { xy, anchored } = st.s;
  const { drawn, drawnArc } = st;
  const n = st.count;
  const m = drawn.length / 2;
  if (n < 2 || m < 2) return;
  const loop = st.closed;
  // Arc length of the stroke now, at each sample (and around the loop).
  const arc = arcScratch(n + 1);
  for (let i = 1; i <= n; i++) {
    const j = i === n ? 0 : i;
    if (i === n && !loop) break;
    arc[i] = arc[i - 1] + length(xy[j * 2] - xy[i * 2 - 2], xy[j * 2 + 1] - xy[i * 2 - 1]);
  }
  const total = arc[loop ? n : n - 1];
  const drawnTotal = drawnArc[drawnArc.length - 1];
  if (!(total > 1e-9)) return;
  const scale = drawnTotal / total;
  let k = 0; // drawn segment [k, k + 1] holding the target, moving forward only
  for (let i = 0; i < n; i++) {
    const s = arc[i] * scale;
    while (k < drawnArc.length - 2 && drawnArc[k + 1] < s) k++;
    const k1 = k + 1 === m ? 0 : k + 1;
    const span = drawnArc[k + 1] - drawnArc[k];
    const t = span > 0 ? Math.min(1, Math.max(0, (s - drawnArc[k]) / span)) : 0;
    if (anchored[i]) continue;
    const tx = drawn[k * 2] + (drawn[k1 * 2] - drawn[k * 2]) * t + offset.x;
    const ty = drawn[k * 2 + 1] + (drawn[k1 * 2 + 1] - drawn[k * 2 + 1]) * t + offset.y;
    xy[i * 2] += e * (tx - xy[i * 2]);
    xy[i * 2 + 1] += e * (ty - xy[i * 2 + 1]);
  }
}

/** A mesh's vertices are points of the material: each is pulled toward its own rest place. */
function pullMeshElastic(st: StrokeState, e: number, offset: Vec): void {
  const { xy, home, anchored } = st.s;
  for (let i = 0; i < st.vertexCount; i++) {
    if (anchored[i]) continue;
    xy[i * 2] += e * (home[i * 2] + offset.x - xy[i * 2]);
    xy[i * 2 + 1] += e * (home[i * 2 + 1] + offset.y - xy[i * 2 + 1]);
  }
}

let arcBuffer = new Float64Array(1024);

function arcScratch(count: number): Float64Array {
  if (arcBuffer.length < count) arcBuffer = new Float64Array(count * 2);
  arcBuffer[0] = 0;
  return arcBuffer;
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
