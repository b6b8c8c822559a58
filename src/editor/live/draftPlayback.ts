/**
 * Draft playback (issue 13): on a machine without a GPU the scene canvas is
 * rasterized in software, and a large scene's paint alone outlasts a display frame
 * (42 ms for the medium benchmark scene here). While playing, a draft paints the
 * scene at half the resolution (a quarter of the pixels) and blows it up; paused, the
 * canvas is at full quality again, and exports always are (they draw on their own).
 */

/** `auto`: draft while playing once full-quality paints miss the budget; `draft`, `full`: always. */
export type PlaybackQuality = 'auto' | 'draft' | 'full';

export const PLAYBACK_QUALITIES: { value: PlaybackQuality; label: string }[] = [
  { value: 'auto', label: 'Auto' },
  { value: 'draft', label: 'Draft' },
  { value: 'full', label: 'Full' },
];

/** A draft's resolution, as a fraction of the canvas's on each side. */
export const DRAFT_SCALE = 0.5;

/**
 * Paint time (ms) above which a frame misses the display period: a 60 Hz frame is
 * 16.7 ms, and the step and the compositor need some of it.
 */
export const PAINT_BUDGET_MS = 12;

/** Full-quality paints looked at before Auto decides, and how many of them must be slow. */
const WINDOW = 6;
const SLOW_OF_WINDOW = 4;

/**
 * Chooses, frame by frame, whether the scene worker paints a draft. Auto starts each
 * play at full quality and turns to draft when most of the last few full-quality
 * paints missed the budget; if the drafts then turn out no faster (a draft's own
 * scaling costs something: at dpr 1 here, with a full paint of 6 ms, a draft took
 * 22), it goes back to full quality for the rest of the play. A pause (or a change
 * of canvas size) starts it over.
 */
export class DraftChooser {
  private full: number[] = [];
  private drafts: number[] = [];
  private state: 'judging' | 'draft' | 'full' = 'judging';

  /** Whether the next paint is a draft. */
  draft(quality: PlaybackQuality, playing: boolean): boolean {
    if (!playing || quality === 'full') return false;
    return quality === 'draft' || this.state === 'draft';
  }

  /** A paint took `ms`. Only paints while playing say how slow each quality is. */
  painted(ms: number, draft: boolean, playing: boolean): void {
    if (!playing || this.state === 'full') return;
    if (draft) {
      if (this.state !== 'draft') return;
      this.drafts.push(ms);
      if (this.drafts.length === WINDOW && median(this.drafts) >= median(this.full))
        this.state = 'full';
      return;
    }
    if (this.state !== 'judging') return;
    this.full.push(ms);
    if (this.full.length > WINDOW) this.full.shift();
    const slow = this.full.filter((t) => t > PAINT_BUDGET_MS).length;
    if (this.full.length === WINDOW && slow >= SLOW_OF_WINDOW) this.state = 'draft';
  }

  /** Play started or stopped, or the canvas changed size: judge afresh. */
  restart(): void {
    this.full = [];
    this.drafts = [];
    this.state = 'judging';
  }
}

function median(v: number[]): number {
  const s = [...v].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s[Math.floor(s.length / 2)];
}
