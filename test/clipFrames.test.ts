/**
 * The one clip both the editor's export and the command line's render take their
 * frames from (src/clip/clipFrames.ts): the frames of animationFrames, every k-th or
 * only the last, and the loop's seam measured over the kept ones.
 */
import { describe, expect, it } from 'vitest';
import { animationFrames } from '../src/clip/animationFrames.ts';
import { clipFrames, keeps, keptFrames, planClip } from '../src/clip/clipFrames.ts';
import { captureShape } from '../src/clip/frameShape.ts';
import { createLoopMeter } from '../src/clip/loopMeter.ts';
import { planLoop } from '../src/clip/planLoop.ts';
import { loadExample } from './support/examples.ts';

describe('planClip', () => {
  const scene = loadExample('smoke');

  it('is 2 s of frames from frame 0, all kept, when not told otherwise', () => {
    expect(planClip(scene, { loop: false })).toEqual({
      loop: null,
      frames: Math.round(2 * scene.fps),
      start: 0,
      keep: 1,
    });
  });

  it('plans the loop as planLoop does, in whole kept frames, the start as its warm-up', () => {
    const clip = planClip(scene, { frames: 90, keep: 2, start: 30, loop: true });
    expect(clip.loop).toEqual(planLoop(scene, { minFrames: 90, frameStep: 2, warmup: 30 }));
    expect(clip.frames).toBe(clip.loop!.length);
    expect(planClip(scene, { keep: 'last', loop: true }).loop).toEqual(planLoop(scene));
  });

  it('keeps every k-th frame from the first, or only the last', () => {
    const every3 = { frames: 10, keep: 3 } as const;
    expect([...Array(10).keys()].filter((i) => keeps(every3, i))).toEqual([0, 3, 6, 9]);
    expect(keptFrames(every3)).toBe(4);
    const last = { frames: 10, keep: 'last' } as const;
    expect([...Array(10).keys()].filter((i) => keeps(last, i))).toEqual([9]);
    expect(keptFrames(last)).toBe(1);
  });
});

describe('clipFrames', () => {
  const scene = loadExample('smoke');

  it('yields the kept frames of animationFrames, from the start, and tells each frame done', () => {
    const clip = planClip(scene, { frames: 12, start: 5, keep: 4, loop: false });
    const all = [...animationFrames(scene, null, 12, 5)].map((f) => captureShape(f));
    const done: number[] = [];
    const kept = [...clipFrames(scene, clip, (n) => done.push(n))];
    expect(kept.map((k) => k.index)).toEqual([0, 4, 8]);
    expect(done).toEqual([...Array(12).keys()].map((i) => i + 1));
    const again = [...clipFrames(scene, clip)].map((k) => captureShape(k.frame));
    expect(again).toEqual([all[0], all[4], all[8]]);
  });

  it('returns the seam of a loop measured over the kept frames, and null without one', () => {
    const clip = planClip(scene, { frames: 60, keep: 2, loop: true });
    const meter = createLoopMeter();
    let i = 0;
    for (const f of animationFrames(scene, clip.loop, clip.frames)) if (i++ % 2 === 0) meter.add(f);
    const run = clipFrames(scene, clip);
    let next = run.next();
    while (!next.done) next = run.next();
    expect(next.value).toEqual(meter.result());
    const plain = clipFrames(scene, planClip(scene, { frames: 3, loop: false }));
    let n = plain.next();
    while (!n.done) n = plain.next();
    expect(n.value).toBeNull();
  });
});
