/**
 * Draft playback (issue 13): on a machine without a GPU the scene canvas is
 * rasterized in software, and a large scene's paint alone outlasts a display frame
 * (bench/NOTES.md). While playing, a draft paints the
 * scene at half the resolution (a quarter of the pixels), its thin lines as hairlines,
 * and the page's compositor blows it up (scenePainter.ts); paused, the canvas is at
 * full quality again, and exports always are (they draw on their own).
 */
import type { PlaybackQuality } from '../state/playbackQuality.ts';

/** A draft's resolution, as a fraction of the canvas's on each side. */
export const DRAFT_SCALE = 0.5;

/**
 * A painted frame that came more than this many of the scene's frame periods (a
 * 60 Hz display's, at most) after the one before missed the display period. The
 * time between frames, not a paint's 2D calls, is what says it: software raster
 * runs when the canvas commits, after the calls return.
 */
export const FRAME_BUDGET = 1.3;

/** FRAME_BUDGET in ms for a scene of `fps`. */
export function frameBudgetMs(fps: number): number {
  return (FRAME_BUDGET * 1000) / Math.min(60, Number.isFinite(fps) && fps > 0 ? fps : 60);
}

/** Full-quality frames looked at before Auto decides, and how many of them must be slow. */
const WINDOW = 6;
const SLOW_OF_WINDOW = 4;

/**
 * Frames not judged at the start of a play, and after turning to draft: they carry
 * the start's costs (a compile, the first paints of a path, a canvas resized), 100–300
 * ms where the frames after take 20–40, and Auto judged by them went either way.
 */
export const WARM_UP_FRAMES = 10;
export const SETTLE_FRAMES = 3;

/**
 * Chooses, frame by frame, whether the painter paints a draft. Auto starts each play
 * at full quality and turns to draft when most of the last few full-quality frames
 * missed the budget; if the drafts then turn out no faster (the stepping, not the
 * paint, holds the frames back: a heavy scene), it goes back to full quality for the
 * rest of the play. A pause (or a change of canvas size) starts it over.
 */
export class DraftChooser {
  private full: number[] = [];
  private drafts: number[] = [];
  private state: 'judging' | 'draft' | 'full' = 'judging';
  private skip = WARM_UP_FRAMES;

  /** Whether the next paint is a draft. */
  draft(quality: PlaybackQuality, playing: boolean): boolean {
    if (!playing || quality === 'full') return false;
    return quality === 'draft' || this.state === 'draft';
  }

  /**
   * A frame came `ms` after the one before, against a budget of `budgetMs`. Only
   * frames while playing say how slow each quality is.
   */
  painted(ms: number, draft: boolean, playing: boolean, budgetMs = frameBudgetMs(60)): void {
    if (!playing || this.state === 'full') return;
    if (this.skip > 0) {
      this.skip--;
      return;
    }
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
    const slow = this.full.filter((t) => t > budgetMs).length;
    if (this.full.length === WINDOW && slow >= SLOW_OF_WINDOW) {
      this.state = 'draft';
      this.skip = SETTLE_FRAMES;
    }
  }

  /** Play started or stopped, or the canvas changed size: judge afresh. */
  restart(): void {
    this.full = [];
    this.drafts = [];
    this.state = 'judging';
    this.skip = WARM_UP_FRAMES;
  }
}

function median(v: number[]): number {
  const s = [...v].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s[Math.floor(s.length / 2)];
}
