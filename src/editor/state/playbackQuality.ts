/**
 * The Playback quality setting the timeline offers and the store keeps; what each
 * choice paints is draft playback's (live/draftPlayback.ts).
 */

/** `auto`: draft while playing once full-quality paints miss the budget; `draft`, `full`: always. */
export type PlaybackQuality = 'auto' | 'draft' | 'full';

export const PLAYBACK_QUALITIES: { value: PlaybackQuality; label: string }[] = [
  { value: 'auto', label: 'Auto' },
  { value: 'draft', label: 'Draft' },
  { value: 'full', label: 'Full' },
];
