/**
 * The timeline's bookkeeping, without React: where the playhead stands while a seek
 * is on its way, and where I and O put the export range.
 */
import { describe, expect, it } from 'vitest';
import { Playhead, TARGET_MS, type SeekableSimulation } from '../src/editor/timeline/Playhead.ts';
import { endRangeAt, startRangeAt } from '../src/editor/export/exportRange.ts';

/** A simulation that answers seeks when told to, as a worker does. */
function lateSim() {
  const sim = {
    frameNumber: 0,
    frameAsked: null as number | null,
    seeks: [] as number[],
    seek(f: number) {
      sim.seeks.push(f);
      sim.frameAsked = f;
    },
    /** The worker reports `frame` (and has done all it was asked, when `done`). */
    report(frame: number, done = true) {
      sim.frameNumber = frame;
      if (done) sim.frameAsked = null;
    },
  };
  return sim satisfies SeekableSimulation;
}

function clock() {
  const c = { t: 1000, now: () => c.t };
  return c;
}

describe('Playhead', () => {
  it('seeks whole frames, not before 0', () => {
    const sim = lateSim();
    const p = new Playhead(sim, clock().now);
    expect(p.seek(12.4)).toBe(12);
    expect(p.seek(-3)).toBe(0);
    expect(sim.seeks).toEqual([12, 0]);
  });

  it('stands at the frame asked until the simulation shows it', () => {
    const sim = lateSim();
    const p = new Playhead(sim, clock().now);
    p.seek(40);
    expect(p.current()).toBe(40);
    // An old frame reported while the seek is on its way: the playhead stays.
    sim.report(5, false);
    expect(p.reported(false)).toBe(false);
    expect(p.current()).toBe(40);
    sim.report(40);
    expect(p.reported(false)).toBe(true);
    expect(p.current()).toBe(40);
  });

  it('follows the simulation once it has done all it was asked', () => {
    const sim = lateSim();
    const p = new Playhead(sim, clock().now);
    p.seek(40);
    // The seek and a step after it, reported as one frame.
    sim.report(41);
    expect(p.reported(false)).toBe(true);
    expect(p.current()).toBe(41);
  });

  it('gives up the frame asked after TARGET_MS, unless a drag holds it', () => {
    const sim = lateSim();
    const c = clock();
    const p = new Playhead(sim, c.now);
    p.seek(40);
    sim.frameAsked = null;
    sim.frameNumber = 7;
    // With nothing on its way, the asked frame is not what is shown: the report wins.
    expect(p.reported(true)).toBe(true);

    p.seek(50);
    sim.report(8, false);
    c.t += TARGET_MS + 1;
    expect(p.reported(true)).toBe(false);
    expect(p.current()).toBe(50);
    expect(p.reported(false)).toBe(true);
  });

  it('asks for nothing to wait for when seeking to the frame shown', () => {
    const sim = lateSim();
    sim.frameNumber = 9;
    const p = new Playhead(sim, clock().now);
    p.seek(9);
    sim.frameAsked = null;
    expect(p.current()).toBe(9);
    sim.frameNumber = 10;
    expect(p.reported(true)).toBe(true);
  });
});

describe('I and O on the timeline', () => {
  const range = { start: 10, frames: 21 }; // frames 10–30

  it('I starts the range at the playhead, keeping its end, or its length past it', () => {
    expect(startRangeAt(15, range)).toEqual({ start: 15, frames: 16 });
    expect(startRangeAt(30, range)).toEqual({ start: 30, frames: 1 });
    expect(startRangeAt(0, range)).toEqual({ start: 0, frames: 31 });
    expect(startRangeAt(40, range)).toEqual({ start: 40, frames: 21 });
  });

  it('O ends the range at the playhead, keeping its start, or its length before it', () => {
    expect(endRangeAt(20, range)).toEqual({ start: 10, frames: 11 });
    expect(endRangeAt(10, range)).toEqual({ start: 10, frames: 1 });
    expect(endRangeAt(50, range)).toEqual({ start: 10, frames: 41 });
    expect(endRangeAt(5, range)).toEqual({ start: 0, frames: 6 });
    expect(endRangeAt(25, { start: 30, frames: 3 })).toEqual({ start: 23, frames: 3 });
  });
});
