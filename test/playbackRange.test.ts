import { describe, expect, it } from 'vitest';
import {
  clampFrame,
  DEFAULT_LOOP_SECONDS,
  MAX_FRAME,
  playbackRange,
} from '../src/playback/playbackRange.ts';
import { frameReadout, scrubberSpan } from '../src/player-element/frameReadout.ts';

const attrs = (over: Partial<Parameters<typeof playbackRange>[0]> = {}) => ({
  start: null,
  frames: null,
  duration: null,
  loop: false,
  ...over,
});

describe('playbackRange', () => {
  it('has no end without frames, duration or loop', () => {
    expect(playbackRange(attrs(), 60)).toEqual({ start: 0, last: null, loop: false });
  });

  it('frames is a count: frames="120" shows 0…119', () => {
    expect(playbackRange(attrs({ frames: '120', loop: true }), 60)).toEqual({
      start: 0,
      last: 119,
      loop: true,
    });
  });

  it('duration is seconds at the scene fps; frames wins over it', () => {
    expect(playbackRange(attrs({ duration: '2.5' }), 30).last).toBe(74);
    expect(playbackRange(attrs({ duration: '2.5', frames: '10' }), 30).last).toBe(9);
  });

  it('counts from start, a warm-up that is simulated but not shown', () => {
    expect(playbackRange(attrs({ start: '90', frames: '60', loop: true }), 60)).toEqual({
      start: 90,
      last: 149,
      loop: true,
    });
  });

  it('a loop without a length loops every DEFAULT_LOOP_SECONDS', () => {
    expect(playbackRange(attrs({ loop: true }), 24).last).toBe(DEFAULT_LOOP_SECONDS * 24 - 1);
  });

  it('ignores values that are not positive numbers, as <video> ignores bad attributes', () => {
    for (const bad of ['', 'abc', '-5', '0', 'NaN', 'Infinity']) {
      expect(playbackRange(attrs({ frames: bad }), 60).last).toBeNull();
      expect(playbackRange(attrs({ start: bad === '0' ? '-1' : bad }), 60).start).toBe(0);
    }
  });

  it('never reaches past MAX_FRAME', () => {
    const r = playbackRange(attrs({ start: '1e9', frames: '1e9' }), 60);
    expect(r.start).toBe(MAX_FRAME);
    expect(r.last).toBe(MAX_FRAME);
  });
});

describe('clampFrame', () => {
  it('rounds into 0…MAX_FRAME; NaN is 0', () => {
    expect(clampFrame(12.4)).toBe(12);
    expect(clampFrame(-3)).toBe(0);
    expect(clampFrame(Number.NaN)).toBe(0);
    expect(clampFrame(Infinity)).toBe(0);
    expect(clampFrame(1e12)).toBe(MAX_FRAME);
  });
});

describe('controls', () => {
  it('the scrubber spans the range, or a horizon that grows with the frame', () => {
    expect(scrubberSpan({ start: 30, last: 149, loop: true }, 50, 600)).toEqual({
      min: 30,
      max: 149,
    });
    expect(scrubberSpan({ start: 0, last: null, loop: false }, 50, 600)).toEqual({
      min: 0,
      max: 600,
    });
    expect(scrubberSpan({ start: 0, last: null, loop: false }, 900, 600).max).toBe(900);
  });

  it('the readout shows the last frame when there is one', () => {
    expect(frameReadout({ start: 0, last: 119, loop: true }, 7)).toBe('7 / 119');
    expect(frameReadout({ start: 0, last: null, loop: false }, 7)).toBe('7');
  });
});
