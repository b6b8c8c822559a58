import type { StrokeState } from '../strokes/strokeState.ts';
import { length } from '../math/length.ts';

/**
 * Inertia (an extension of the paper, the layer's `swing`): each free sample keeps
 * a share of last frame's motion, so a pushed strand or cloth carries momentum,
 * overshoots and swings back instead of stopping where the last particle left it.
 *
 * The step stays position-based (Müller et al. 2007, "Position Based Dynamics"):
 *   p* = p + swing·v            carryMomentum, before the flow's push
 *   p′ = constraints(p* + t_g·Σ e·f)
 *   v′ = p′ − p                 measureVelocity, after the constraints
 * so v is what the sample did, constraints included: an anchored sample's v is 0, a
 * stretched pair's velocities agree along it, and swing < 1 is the damping (the share
 * of its speed a sample loses each frame is 1 − swing). With swing 0 nothing changes:
 * the paper's first-order step, bit for bit.
 *
 * Resampling carries v along with the samples (interpolated like widths), so a line
 * keeps its momentum as it grows and shrinks.
 */

/** Carried motion is capped at this many px per frame, so no sample runs away. */
export const MAX_CARRIED_SPEED = 8;

/** Give a stroke's two sample buffers their velocities, at rest. */
export function enableInertia(st: StrokeState): void {
  for (const s of [st.s, st.spare]) s.vel = new Float64Array(st.capacity * 2);
}

/**
 * The inertia stage: p* = p + swing·v for every free vertex; the frame's start
 * positions are kept in `vel` (measureVelocity turns them into velocities).
 */
export function carryMomentum(st: StrokeState, swing: number): void {
  const { xy, anchored } = st.s;
  if (!st.s.vel) enableInertia(st);
  const vel = st.s.vel as Float64Array;
  for (let i = 0; i < st.vertexCount; i++) {
    const x = xy[i * 2];
    const y = xy[i * 2 + 1];
    let vx = vel[i * 2];
    let vy = vel[i * 2 + 1];
    vel[i * 2] = x;
    vel[i * 2 + 1] = y;
    if (anchored[i]) continue;
    const speed = length(vx, vy);
    if (!(speed <= MAX_CARRIED_SPEED)) {
      // Too fast: capped. Not finite (NaN fails both tests): dropped, as 0·NaN is NaN.
      const finite = speed > MAX_CARRIED_SPEED && speed < Infinity;
      const k = finite ? MAX_CARRIED_SPEED / speed : 0;
      vx = finite ? vx * k : 0;
      vy = finite ? vy * k : 0;
    }
    xy[i * 2] = x + swing * vx;
    xy[i * 2 + 1] = y + swing * vy;
  }
}

/** After the constraints: v′ = p′ − p, p the start positions carryMomentum kept. */
export function measureVelocity(st: StrokeState): void {
  const { xy, vel } = st.s;
  if (!vel) return;
  for (let i = 0; i < st.vertexCount * 2; i++) vel[i] = xy[i] - vel[i];
}

/**
 * A stroke at rest: no carried motion. Its velocities are dropped; carryMomentum
 * starts them again, at rest, when its layer swings.
 */
export function stopInertia(st: StrokeState): void {
  st.s.vel = null;
  st.spare.vel = null;
}
