/**
 * The export range: which frames an export shows, set on the timeline or in the
 * export dialog (both read and write it here, so each shows what the other set).
 * Frames before `start` are a warm-up: simulated, not shown. For this page's life.
 */
import { createStore } from 'zustand/vanilla';
import { MAX_FRAME } from '../../playback/playbackRange.ts';
import { MAX_SECONDS } from './exportSettings.ts';

export interface ExportRange {
  /** The first frame exported. */
  start: number;
  /** How many frames, or null: the dialog's default duration. */
  frames: number | null;
}

export const exportRange = createStore<ExportRange>()(() => ({ start: 0, frames: null }));

/** Longest range at `fps`: an export's longest (MAX_SECONDS). */
export function maxRangeFrames(fps: number): number {
  return Math.max(1, Math.round(MAX_SECONDS * (fps > 0 ? fps : 60)));
}

/**
 * A range an export can do: whole frames, the start in 0 … MAX_FRAME, at least one
 * frame and at most MAX_SECONDS of them. Non-numbers fall back to the start of time
 * and one frame.
 */
export function clampRange(
  start: number,
  frames: number,
  fps: number,
): { start: number; frames: number } {
  const s = Number.isFinite(start) ? Math.min(MAX_FRAME, Math.max(0, Math.round(start))) : 0;
  const n = Number.isFinite(frames) ? Math.round(frames) : 1;
  return { start: s, frames: Math.min(maxRangeFrames(fps), Math.max(1, n)) };
}

/**
 * The range between two frames, both shown (first and last, in either order), as
 * dragging a handle gives; clamped as clampRange, keeping `keep` where it is when the
 * span is too long.
 */
export function rangeBetween(
  keep: number,
  moved: number,
  fps: number,
): { start: number; frames: number } {
  const max = maxRangeFrames(fps);
  const a = Math.max(0, Math.round(keep));
  let b = Math.max(0, Math.round(moved));
  if (b > a + max - 1) b = a + max - 1;
  if (b < a - max + 1) b = a - max + 1;
  return clampRange(Math.min(a, b), Math.abs(b - a) + 1, fps);
}

/** The range's frames, with the default duration (seconds) when none is set. */
export function resolveRange(
  range: ExportRange,
  fps: number,
  defaultSeconds: number,
): { start: number; frames: number } {
  return clampRange(range.start, range.frames ?? Math.round(defaultSeconds * fps), fps);
}

/** Sets the range (clamped). */
export function setExportRange(start: number, frames: number, fps: number): void {
  exportRange.setState(clampRange(start, frames, fps));
}

/** The range starting at `frame` (I on the timeline): its last frame kept if not before it, else its length. */
export function startRangeAt(
  frame: number,
  range: { start: number; frames: number },
): { start: number; frames: number } {
  const last = range.start + range.frames - 1;
  return { start: frame, frames: frame <= last ? last - frame + 1 : range.frames };
}

/** The range ending at `frame` (O on the timeline): its start kept if not after it, else its length. */
export function endRangeAt(
  frame: number,
  range: { start: number; frames: number },
): { start: number; frames: number } {
  if (frame >= range.start) return { start: range.start, frames: frame - range.start + 1 };
  return {
    start: Math.max(0, frame - range.frames + 1),
    frames: Math.min(range.frames, frame + 1),
  };
}
