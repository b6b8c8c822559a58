import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { loadScene, type Scene } from '../src/core/index.ts';
import { animationFrames } from '../src/clip/animationFrames.ts';
import { blendFrame } from '../src/clip/blendFrame.ts';
import { captureShape, meanDisplacement } from '../src/clip/frameShape.ts';
import { createLoopMeter, type LoopJump } from '../src/clip/loopMeter.ts';
import { matchByArcLength } from '../src/clip/matchByArcLength.ts';
import { planLoop, type LoopOptions } from '../src/clip/planLoop.ts';
import { polylineDistanceSum } from '../src/clip/polylineDistance.ts';
import { brush as makeBrush, layer, scene as makeScene } from './support/makeScene.ts';

const EXAMPLES = readdirSync(new URL('../examples/', import.meta.url)).filter((f) =>
  f.endsWith('.json'),
);

function example(file: string): Scene {
  const r = loadScene(
    JSON.parse(readFileSync(new URL(`../examples/${file}`, import.meta.url), 'utf8')),
  );
  if (!r.ok) throw new Error(`${file} does not load`);
  return r.scene;
}

/** Every output frame of the loop (every frameStep-th) through the meter. */
function measure(scene: Scene, options: LoopOptions = {}): LoopJump {
  const plan = planLoop(scene, options);
  const meter = createLoopMeter();
  let i = 0;
  for (const frame of animationFrames(scene, plan, 0)) {
    if (i++ % plan.frameStep === 0) meter.add(frame);
  }
  return meter.result();
}

describe('seamless loops of the bundled examples', () => {
  it.each(EXAMPLES)('%s: the seam is no larger than the mean frame-to-frame step', (file) => {
    const scene = example(file);
    const plan = planLoop(scene);
    const loop = measure(scene);
    expect(loop.frames).toBe(plan.length);
    expect(loop.meanStep).toBeGreaterThan(0);
    expect(loop.jump).toBeLessThanOrEqual(loop.meanStep);
    // The blend never opens the seam wider. (With the elastic pull the examples settle
    // into their repeating pattern, so the raw seam may already be within one step.)
    const raw = measure(scene, { blend: 0 });
    expect(loop.jump).toBeLessThanOrEqual(raw.jump);
  });

  it('closes with the blend a seam that is a visible jump without it', () => {
    // Random emission intervals: no period repeats the particles, so the raw seam jumps.
    const scene = example('smoke.json');
    for (const l of scene.layers) for (const b of l.brushes) b.randomness.interval = 0.5;
    const loop = measure(scene);
    const raw = measure(scene, { blend: 0 });
    expect(raw.jump).toBeGreaterThan(raw.meanStep);
    expect(raw.jump).toBeGreaterThan(1.5 * loop.jump);
    expect(loop.jump).toBeLessThanOrEqual(loop.meanStep);
  });

  it('keeps the seam closed when a GIF keeps every other frame', () => {
    const loop = measure(example('water.json'), { frameStep: 2 });
    expect(loop.jump).toBeLessThanOrEqual(loop.meanStep);
  });
});

describe('planLoop', () => {
  const brush = (id: string, interval: number) =>
    makeBrush({
      id,
      path: [
        [0, 50],
        [300, 50],
      ],
      interval,
      speed: 3,
    });

  it('spans the least common multiple of the brush intervals, at least 2 s', () => {
    const scene = makeScene({
      fps: 30,
      layers: [layer({ brushes: [brush('a', 4), brush('b', 6)] })],
    });
    const plan = planLoop(scene);
    expect(plan.period).toBe(12);
    expect(plan.length).toBe(60);
    expect(plan.partial).toEqual([]);
    // A particle crosses the 300 px path in 100 frames: the warm-up waits for that.
    expect(plan.warmup).toBeGreaterThanOrEqual(100);
    expect(plan.blend).toBeGreaterThan(0);
    expect(plan.blend).toBeLessThanOrEqual(plan.warmup);
  });

  it('rounds a requested length up to whole periods, and to the output frame step', () => {
    const scene = makeScene({ fps: 30, layers: [layer({ brushes: [brush('a', 7)] })] });
    expect(planLoop(scene, { minFrames: 30 }).length).toBe(35);
    const gif = planLoop(scene, { minFrames: 30, frameStep: 2 });
    expect(gif.period).toBe(14);
    expect(gif.length).toBe(42);
  });

  it('includes motion scripts, and leaves out intervals whose LCM would pass 12 s', () => {
    const scene = makeScene({
      fps: 10,
      layers: [
        layer({
          motion: {
            points: [
              [0, 0, 0],
              [50, 10, 0],
              [100, 0, 0],
            ],
            speed: 2,
          },
          brushes: [brush('a', 7), brush('b', 11), brush('c', 13)],
        }),
      ],
    });
    const plan = planLoop(scene);
    // The motion repeats every 100 / 2 = 50 frames; LCM(50, 13) = 650 and LCM(50, 11) = 550 pass 120.
    expect(plan.whole.map((p) => p.frames)).toEqual([50]);
    expect(plan.partial.map((p) => p.frames)).toEqual([13, 11, 7]);
    expect(plan.period).toBe(50);
  });
});

describe('matching strokes between frames', () => {
  const line = Float64Array.from([0, 0, 10, 0, 20, 0, 30, 0]);

  it('matches a polyline to itself, and to a denser copy of its own line', () => {
    const out = new Float64Array(8);
    expect([...matchByArcLength(line, 4, line, 4, false, out)]).toEqual([...line]);
    const dense = Float64Array.from([0, 0, 5, 0, 10, 0, 15, 0, 20, 0, 25, 0, 30, 0]);
    expect([...matchByArcLength(line, 4, dense, 7, false, out)]).toEqual([...line]);
    expect(polylineDistanceSum(dense, 7, line, 4, false)).toBe(0);
  });

  it('measures a shift across the line, but not a slide along it', () => {
    const shifted = Float64Array.from([0, 2, 10, 2, 20, 2, 30, 2]);
    expect(polylineDistanceSum(line, 4, shifted, 4, false) / 4).toBeCloseTo(2, 12);
    const slid = Float64Array.from([-3, 0, 7, 0, 17, 0, 27, 0, 37, 0]);
    expect(polylineDistanceSum(line, 4, slid, 5, false)).toBe(0);
  });

  it('blends a frame fully into a target shape at weight 1, and not at all at 0', () => {
    const scene = example('torch.json');
    const frames = animationFrames(scene, null, 40);
    let target = null;
    let frame = null;
    let i = 0;
    for (const f of frames) {
      if (i === 10) target = captureShape(f);
      if (i === 39) frame = f;
      i++;
    }
    if (!target || !frame) throw new Error('too few frames');
    expect(meanDisplacement(captureShape(frame), target)).toBeGreaterThan(0.5);
    expect(meanDisplacement(captureShape(blendFrame(frame, target, 1)), target)).toBeLessThan(0.05);
    expect(blendFrame(frame, target, 0)).toBe(frame);
  });
});
