/** Issue 13 item 4: when the scene worker paints a draft while playing. */
import { describe, expect, it } from 'vitest';
import {
  DraftChooser,
  frameBudgetMs,
  SETTLE_FRAMES,
  WARM_UP_FRAMES,
} from '../src/editor/live/draftPlayback.ts';

const slow = frameBudgetMs(60) + 20;
const fast = frameBudgetMs(60) / 2;

/** Frames `ms` apart through the chooser, as the painter reports them; the last choice. */
function play(c: DraftChooser, quality: 'auto' | 'draft' | 'full', times: number[]): boolean {
  for (const ms of times) c.painted(ms, c.draft(quality, true), true);
  return c.draft(quality, true);
}

/** A chooser past the start of a play (whose frames, slow or fast, are not judged). */
function warmed(): DraftChooser {
  const c = new DraftChooser();
  play(c, 'auto', Array(WARM_UP_FRAMES).fill(300));
  return c;
}

/** The frames just after turning to draft, not judged either. */
const settle = (ms: number) => Array(SETTLE_FRAMES).fill(ms);

describe('draft playback', () => {
  it('paints full quality whenever paused, whatever the setting', () => {
    const c = new DraftChooser();
    for (const q of ['auto', 'draft', 'full'] as const) expect(c.draft(q, false)).toBe(false);
  });

  it('Draft drafts while playing and Full never does', () => {
    expect(play(new DraftChooser(), 'draft', [fast])).toBe(true);
    expect(play(new DraftChooser(), 'full', Array(20).fill(slow))).toBe(false);
  });

  it('Auto stays full while paints keep within the budget, and drafts once most of them miss it', () => {
    expect(play(warmed(), 'auto', Array(30).fill(fast))).toBe(false);
    // One slow frame (a texture decoded, a GC) is not enough.
    expect(play(warmed(), 'auto', [fast, slow, fast, fast, fast, fast, fast])).toBe(false);
    const c = warmed();
    expect(play(c, 'auto', Array(5).fill(slow))).toBe(false); // not judged yet
    expect(play(c, 'auto', [slow])).toBe(true);
    // Drafts are fast: they do not turn it back within the play.
    expect(play(c, 'auto', Array(10).fill(fast))).toBe(true);
  });

  it('Auto goes back to full quality for the play when its drafts are no faster', () => {
    const c = warmed();
    expect(play(c, 'auto', Array(6).fill(slow))).toBe(true);
    expect(play(c, 'auto', [...settle(slow), ...Array(5).fill(slow + 5)])).toBe(true); // not judged yet
    expect(play(c, 'auto', [slow + 5])).toBe(false);
    expect(play(c, 'auto', Array(10).fill(slow))).toBe(false);
    // Drafts that pay are kept.
    const d = warmed();
    play(d, 'auto', Array(6).fill(slow));
    expect(play(d, 'auto', Array(12).fill(fast))).toBe(true);
  });

  it("does not judge a play's first frames, nor the first drafts, by their start-up costs", () => {
    // Start-up frames as slow as they come do not turn a fast scene to drafts.
    const c = new DraftChooser();
    expect(play(c, 'auto', [...Array(WARM_UP_FRAMES).fill(300), ...Array(20).fill(fast)])).toBe(
      false,
    );
    // Nor do a draft's first frames, slower than full quality was, turn it back.
    const d = warmed();
    play(d, 'auto', Array(6).fill(slow));
    expect(play(d, 'auto', [...settle(5 * slow), ...Array(12).fill(slow / 2)])).toBe(true);
  });

  it('judges afresh after a pause or a new canvas size', () => {
    const c = warmed();
    expect(play(c, 'auto', Array(6).fill(slow))).toBe(true);
    c.restart();
    expect(c.draft('auto', true)).toBe(false);
    expect(play(c, 'auto', Array(WARM_UP_FRAMES + 10).fill(fast))).toBe(false);
    // After the restart, the warm-up again: slow frames then are not judged.
    c.restart();
    expect(play(c, 'auto', Array(WARM_UP_FRAMES).fill(slow))).toBe(false);
  });

  it("judges frames against the scene's own frame period, a 60 Hz display's at most", () => {
    expect(frameBudgetMs(60)).toBeCloseTo(21.7, 1);
    expect(frameBudgetMs(120)).toBeCloseTo(21.7, 1);
    expect(frameBudgetMs(24)).toBeCloseTo(54.2, 1);
    expect(frameBudgetMs(Number.NaN)).toBeCloseTo(21.7, 1);
    // A 24 fps scene shown every 42 ms keeps its time: not a miss.
    const c = warmed();
    for (let i = 0; i < 12; i++) c.painted(42, false, true, frameBudgetMs(24));
    expect(c.draft('auto', true)).toBe(false);
    for (let i = 0; i < 6; i++) c.painted(42, false, true, frameBudgetMs(60));
    expect(c.draft('auto', true)).toBe(true);
  });
});
