/**
 * Which frames a player shows: from `start` (a warm-up: frames before it are
 * simulated, not shown) through `last`, or on without end when `last` is null;
 * `loop` starts again at `start` after `last`.
 */
export interface PlaybackRange {
  start: number;
  /** Last frame shown, or null: no end. */
  last: number | null;
  loop: boolean;
}

/** A looping player without `frames` or `duration` starts again after this long. */
export const DEFAULT_LOOP_SECONDS = 10;
/** Seeks and starts are clamped here: a step costs up to a millisecond, on the page's thread. */
export const MAX_FRAME = 100_000;

export const ENDLESS: PlaybackRange = { start: 0, last: null, loop: false };

/** The attributes that decide the range, as written on the element (null when absent). */
export interface RangeAttributes {
  start: string | null;
  frames: string | null;
  duration: string | null;
  loop: boolean;
}

/**
 * The range of a scene at `fps`: `frames` (a count) wins over `duration` (seconds);
 * neither gives no end, except that a loop needs one (DEFAULT_LOOP_SECONDS). Values
 * that are not positive numbers are ignored, as a <video> ignores a bad attribute.
 */
export function playbackRange(attrs: RangeAttributes, fps: number): PlaybackRange {
  const start = Math.min(MAX_FRAME, Math.floor(nonNegative(attrs.start) ?? 0));
  const frames = positive(attrs.frames);
  const seconds = positive(attrs.duration);
  let count: number | null = null;
  if (frames !== null) count = Math.round(frames);
  else if (seconds !== null) count = Math.round(seconds * fps);
  else if (attrs.loop) count = Math.round(DEFAULT_LOOP_SECONDS * fps);
  if (count === null) return { start, last: null, loop: false };
  const last = Math.min(MAX_FRAME, start + Math.max(1, count) - 1);
  return { start, last, loop: attrs.loop };
}

/** Clamps a requested frame to what a seek may reach. */
export function clampFrame(frame: number): number {
  if (!Number.isFinite(frame)) return 0;
  return Math.min(MAX_FRAME, Math.max(0, Math.round(frame)));
}

function positive(text: string | null): number | null {
  const v = parseNumber(text);
  return v !== null && v > 0 ? v : null;
}

function nonNegative(text: string | null): number | null {
  const v = parseNumber(text);
  return v !== null && v >= 0 ? v : null;
}

function parseNumber(text: string | null): number | null {
  if (text === null || text.trim() === '') return null;
  const v = Number(text);
  return Number.isFinite(v) ? v : null;
}
