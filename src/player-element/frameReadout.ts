import type { PlaybackRange } from '../playback/playbackRange.ts';

/**
 * What the scrubber spans for a range: its start to its last frame, or, without an
 * end, to `horizon` frames or the current frame, whichever is further.
 */
export function scrubberSpan(
  range: PlaybackRange,
  frame: number,
  horizon: number,
): { min: number; max: number } {
  const min = range.start;
  const max = range.last ?? Math.max(min + horizon, frame);
  return { min, max: Math.max(min + 1, max) };
}

/** The readout beside the scrubber: `120 / 599`, or the frame alone without an end. */
export function frameReadout(range: PlaybackRange, frame: number): string {
  return range.last === null ? String(frame) : `${frame} / ${range.last}`;
}
