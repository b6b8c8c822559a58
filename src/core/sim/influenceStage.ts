import type { LayerState } from './layerState.ts';
import type { Vec } from '../math/fields.ts';
import { buildParticleGrid } from '../particles/particleGrid.ts';
import { addVelocities, packParticleItems, TIME_STEP } from '../particles/influence.ts';
import { influenceKernel } from '../particles/influenceKernel.ts';
import { addForceVelocity } from './staticForces.ts';

/**
 * The influence stage: p′ = p + t_g·v(s) for every free sample of the layer's dynamic
 * strokes, v from the flow particles near it (through the particle grid, rebuilt here)
 * and the layer's static forces.
 */
export function influenceStage(layer: LayerState): void {
  const { strokes, brushes, particles, grid, forces, offset } = layer;
  buildParticleGrid(grid, particles);
  packParticleItems(grid, particles);
  if (!(particles.count > 0 || forces.length > 0)) return;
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

let velocity = new Float64Array(1024);

/** Zeroed room for `count` samples' velocities [vx, vy, …], reused by every stroke. */
function velocityScratch(count: number): Float64Array {
  if (velocity.length < count * 2) velocity = new Float64Array(count * 4);
  velocity.fill(0, 0, count * 2);
  return velocity;
}
