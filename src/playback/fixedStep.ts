/**
 * A fixed-step clock: real time accumulates, and the simulation advances one step
 * per `1 / fps` seconds of it, at most `maxSteps` per animation frame so that a
 * slow tab (or a slow scene) drops time instead of spiralling into ever more work.
 */
export interface FixedStepClock {
  /** Seconds of real time not yet simulated. */
  pending: number;
  /** Timestamp (ms) of the last tick; null after a pause, so paused time never counts. */
  last: number | null;
}

/** Most simulation steps per animation frame. */
export const MAX_STEPS_PER_FRAME = 4;

/**
 * A frame that arrives this much early still takes its step: displays at the
 * scene's rate jitter around 1/fps, and a strict comparison would alternate 0 and 2
 * steps. The debt is kept (pending goes slightly negative), so the rate stays exact.
 */
const EARLY_TOLERANCE = 0.2;

export function createClock(): FixedStepClock {
  return { pending: 0, last: null };
}

/** Forget the time since the last tick (on play, after a pause). */
export function restartClock(clock: FixedStepClock): void {
  clock.pending = 0;
  clock.last = null;
}

/** How many steps to take at time `now` (ms, e.g. requestAnimationFrame's timestamp). */
export function tick(
  clock: FixedStepClock,
  now: number,
  fps: number,
  maxSteps = MAX_STEPS_PER_FRAME,
): number {
  const stepSeconds = 1 / (Number.isFinite(fps) && fps > 0 ? fps : 60);
  const last = clock.last;
  clock.last = now;
  if (last === null) return 0;
  const elapsed = Math.max(0, (now - last) / 1000);
  // Time beyond what maxSteps can simulate is dropped, never owed.
  clock.pending = Math.min(clock.pending + elapsed, (maxSteps + 1) * stepSeconds);
  let steps = 0;
  while (steps < maxSteps && clock.pending >= (1 - EARLY_TOLERANCE) * stepSeconds) {
    clock.pending -= stepSeconds;
    steps++;
  }
  if (steps === maxSteps) clock.pending = Math.min(clock.pending, stepSeconds);
  return steps;
}
