/**
 * The timeline's pieces: the frame ↔ x mapping of the strip, the export range's
 * clamping, and the seek it scrubs with, which must show what playing shows.
 */
import { describe, expect, it } from 'vitest';
import { fc, test as prop } from '@fast-check/vitest';
import { compile, frameOf, step, type Scene, type World } from '../src/core/index.ts';
import { LiveSimulation } from '../src/editor/live/LiveSimulation.ts';
import { LiveCheckpoints, LIVE_CHECKPOINT_EVERY } from '../src/editor/live/LiveCheckpoints.ts';
import * as cmd from '../src/editor/state/commands.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import {
  clampRange,
  maxRangeFrames,
  rangeBetween,
  resolveRange,
} from '../src/editor/export/exportRange.ts';
import {
  formatTime,
  frameToX,
  timelineSpan,
  timelineTicks,
  xToFrame,
} from '../src/editor/timeline/timelineScale.ts';
import { MAX_FRAME } from '../src/playback/playbackRange.ts';
import { animationFrames } from '../src/clip/animationFrames.ts';
import { planLoop } from '../src/clip/planLoop.ts';
import { loadExample } from './support/examples.ts';

/** Every sample and particle position and size, as exact bits. */
function fingerprint(f: ReturnType<typeof frameOf>): string {
  const parts: number[] = [f.frame];
  for (const l of f.layers) {
    for (const s of l.strokes) parts.push(s.count, ...s.xy.subarray(0, 2 * s.count));
    for (const p of l.particles) parts.push(p.x, p.y, p.size, p.strength);
  }
  return Buffer.from(Float64Array.from(parts).buffer).toString('base64');
}

function straightTo(scene: Scene, frame: number): World {
  const w = compile(scene);
  while (w.frame < frame) step(w);
  return w;
}

describe('timeline scale', () => {
  it('spans 10 s at least, doubling to fit what it must show', () => {
    expect(timelineSpan(60, 0)).toBe(600);
    expect(timelineSpan(60, 600)).toBe(600);
    expect(timelineSpan(60, 601)).toBe(1200);
    expect(timelineSpan(24, 5000)).toBe(7680);
    expect(timelineSpan(60, Number.NaN)).toBe(600);
  });

  prop.prop([fc.integer({ min: 1, max: 20_000 }), fc.integer({ min: 40, max: 4000 })])(
    'x → frame → x → frame is the same frame, for every frame of the span',
    (span, width) => {
      for (const frame of [0, 1, Math.floor(span / 3), span - 1, span]) {
        const x = frameToX(frame, span, width);
        expect(x).toBeGreaterThanOrEqual(0);
        expect(x).toBeLessThanOrEqual(width);
        expect(xToFrame(x, span, width)).toBe(frame);
      }
    },
  );

  it('clamps to the strip: left of it is frame 0, right of it the span', () => {
    expect(xToFrame(-30, 600, 300)).toBe(0);
    expect(xToFrame(900, 600, 300)).toBe(600);
    expect(xToFrame(150, 600, 300)).toBe(300);
    expect(xToFrame(Number.NaN, 600, 300)).toBe(0);
    expect(frameToX(-5, 600, 300)).toBe(0);
    expect(frameToX(10_000, 600, 300)).toBe(300);
    expect(frameToX(10, 0, 300)).toBe(0);
  });

  it('labels whole steps of seconds with room between them', () => {
    const ticks = timelineTicks(600, 60, 900);
    const labelled = ticks.filter((t) => t.seconds !== null);
    expect(labelled[0]).toEqual({ frame: 0, seconds: 0 });
    expect(labelled.at(-1)!.frame).toBe(600);
    const gap = ((labelled[1].frame - labelled[0].frame) / 600) * 900;
    expect(gap).toBeGreaterThanOrEqual(56);
    expect(timelineTicks(600, 60, 0)).toEqual([]);
    expect(formatTime(90, 60)).toBe('1.50 s');
  });
});

describe('export range', () => {
  it('keeps whole frames within what an export can do', () => {
    expect(clampRange(12.4, 30.6, 60)).toEqual({ start: 12, frames: 31 });
    expect(clampRange(-5, 0, 60)).toEqual({ start: 0, frames: 1 });
    expect(clampRange(MAX_FRAME + 10, 1e9, 60)).toEqual({
      start: MAX_FRAME,
      frames: maxRangeFrames(60),
    });
    expect(clampRange(Number.NaN, Number.POSITIVE_INFINITY, 60)).toEqual({ start: 0, frames: 1 });
    expect(maxRangeFrames(60)).toBe(3600);
  });

  it('between two handles: either order, both ends shown, no longer than the longest export', () => {
    expect(rangeBetween(100, 40, 60)).toEqual({ start: 40, frames: 61 });
    expect(rangeBetween(40, 100, 60)).toEqual({ start: 40, frames: 61 });
    expect(rangeBetween(40, 40, 60)).toEqual({ start: 40, frames: 1 });
    // The kept end stays; the moved one stops at the longest range.
    expect(rangeBetween(10, 100_000, 60)).toEqual({ start: 10, frames: 3600 });
    expect(rangeBetween(5000, 0, 60)).toEqual({ start: 1401, frames: 3600 });
  });

  it('an export of the range shows frames start … start+frames−1 of the played animation', () => {
    const scene = loadExample('smoke');
    const frames = [...animationFrames(scene, null, 3, 40)].map((f) => f.frame);
    expect(frames).toEqual([40, 41, 42]);
    const first = animationFrames(scene, null, 1, 75).next().value!;
    expect(fingerprint(first)).toBe(fingerprint(frameOf(straightTo(scene, 75))));
    // A seamless loop of a chosen range starts at its start (no seam search moves it).
    expect(planLoop(scene, { warmup: 90, minFrames: 120 }).warmup).toBe(90);
  });

  it('without a length set, takes the dialog’s default duration', () => {
    expect(resolveRange({ start: 30, frames: null }, 60, 2)).toEqual({ start: 30, frames: 120 });
    expect(resolveRange({ start: 30, frames: 45 }, 60, 2)).toEqual({ start: 30, frames: 45 });
  });
});

describe('seek (the scrub)', () => {
  it('any frame, back and forth, equals that frame played from the start', () => {
    const scene = loadExample('smoke');
    const store = createEditorStore(scene);
    const sim = new LiveSimulation(store);
    // Played (the live world stepped, snapshots kept on the way)…
    const played = new Map<number, string>();
    for (let i = 0; i < 200; i++) {
      sim.stepOnce();
      if ([37, 60, 61, 150, 200].includes(sim.frameNumber)) {
        played.set(sim.frameNumber, fingerprint(sim.frame()));
      }
    }
    // …and scrubbed to in a jumble, each frame the same bits.
    for (const f of [150, 37, 200, 61, 60, 37, 150, 0]) {
      sim.seek(f);
      expect(sim.frameNumber).toBe(f);
      if (f === 0) expect(fingerprint(sim.frame())).toBe(fingerprint(frameOf(compile(scene))));
      else expect(fingerprint(sim.frame())).toBe(played.get(f));
    }
    // Past what was played, and playing on from a seek.
    sim.seek(260);
    expect(fingerprint(sim.frame())).toBe(fingerprint(frameOf(straightTo(scene, 260))));
    sim.seek(37);
    for (let i = 0; i < 113; i++) sim.stepOnce();
    expect(fingerprint(sim.frame())).toBe(played.get(150));
    sim.dispose();
  });

  it('an edit applies where the world is (as paused); a seek then runs the edited document', () => {
    const scene = loadExample('smoke');
    const store = createEditorStore(scene);
    const sim = new LiveSimulation(store);
    sim.seek(90);
    store.getState().edit('Add layer', cmd.addLayer('l-test', 'Second'));
    // Where it was, the edit patched in: the same frame, now two layers.
    expect(sim.frameNumber).toBe(90);
    expect(sim.frame().layers).toHaveLength(2);
    // A seek afterwards shows the edited document from its start, not the old one's snapshots.
    const edited = store.getState().doc;
    sim.seek(70);
    expect(fingerprint(sim.frame())).toBe(fingerprint(frameOf(straightTo(edited, 70))));
    sim.seek(130);
    expect(fingerprint(sim.frame())).toBe(fingerprint(frameOf(straightTo(edited, 130))));
    sim.dispose();
  });

  it('keeps snapshots while the world is the document’s, none of an edited run', () => {
    const scene = loadExample('smoke');
    const cp = new LiveCheckpoints();
    let world = compile(scene);
    cp.compiled(world);
    for (let i = 0; i < 2 * LIVE_CHECKPOINT_EVERY; i++) {
      step(world);
      cp.stepped(world);
    }
    expect(cp.isPure).toBe(true);
    cp.patched();
    expect(cp.isPure).toBe(false);
    // The live (patched) world is not taken as a start: the seek compiles again.
    const live = world;
    world = cp.seek(live, scene, 10);
    expect(world).not.toBe(live);
    expect(world.frame).toBe(10);
    expect(cp.isPure).toBe(true);
  });
});
