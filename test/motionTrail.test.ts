/**
 * Motion scripting (paper, Figure 18), end to end without a browser: a motion is
 * recorded with the Motion tool on a layer holding a fire stroke (anchored at its
 * base, blown up by wind), then the document is played and traced as `simulate`
 * traces it. The anchored base follows the path exactly; the free tip trails it;
 * faster playback (Speed) trails more; particles already emitted keep their path.
 */
import { describe, expect, it } from 'vitest';
import { compile, emptyScene, frameOf, step, type Scene } from '../src/core/index.ts';
import { motionOffset } from '../src/core/sim/motion.ts';
import { traceFrame, type TraceFrame } from '../src/cli/traceFrame.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { LiveSimulation } from '../src/editor/live/LiveSimulation.ts';
import { MotionTool } from '../src/editor/tools/motionTool.ts';
import { setMotionSpeed } from '../src/editor/state/commands.ts';
import { brush, layer, stroke } from './support/makeScene.ts';

function torch(): Scene {
  const points: [number, number][] = [];
  for (let y = 440; y >= 260; y -= 10) points.push([300, y]);
  return {
    ...emptyScene(),
    width: 800,
    height: 600,
    layers: [
      layer({
        id: 'fire',
        stretch: 4,
        rigidity: 0,
        strokes: [stroke({ id: 'flame', points, anchors: [[0, 0.05]] })],
        brushes: [
          brush({
            id: 'wind',
            particle: 'wind',
            path: [
              [300, 470],
              [300, 200],
            ],
            interval: 12,
            speed: 3,
            strength: 0.3,
            size: 60,
          }),
        ],
      }),
    ],
  };
}

/**
 * Drag 200 px to the right over one second (60 frames), a pointer event per frame,
 * then hold still for two seconds before letting go: the torch stops, the flame catches up.
 */
function record(doc: Scene): Scene {
  const store = createEditorStore(doc);
  const sim = new LiveSimulation(store);
  let now = 0;
  const tool = new MotionTool({ store, sim, zoom: () => 1, image: () => undefined }, () => now);
  const at = (x: number) => ({ x, y: 500, pressure: undefined, inCanvas: true });
  expect(tool.down(at(250))).toBe(true);
  for (let f = 1; f <= 60; f++) {
    now = (f * 1000) / 60;
    tool.move(at(250 + (200 * f) / 60));
  }
  for (let f = 61; f <= 180; f++) {
    now = (f * 1000) / 60;
    tool.move(at(450));
  }
  tool.up(at(450));
  sim.dispose();
  return store.getState().doc;
}

function trace(doc: Scene, frames: number): TraceFrame[] {
  const w = compile(doc);
  const out = [traceFrame(frameOf(w), 0)];
  for (let f = 1; f <= frames; f++) {
    step(w);
    out.push(traceFrame(frameOf(w), f));
  }
  return out;
}

/** Frames between the base and the tip first getting half way (100 px), and the largest gap. */
function trailing(tr: TraceFrame[]) {
  const base = tr.map((f) => f.strokes[0].points[0][0] - 300);
  const tip = tr.map((f) => f.strokes[0].points.at(-1)![0] - 300);
  const baseHalf = base.findIndex((x) => x >= 100);
  const tipHalf = tip.findIndex((x) => x >= 100);
  return {
    lag: tipHalf < 0 ? Infinity : tipHalf - baseHalf,
    behind: Math.max(...base.map((b, t) => b - tip[t])),
  };
}

describe('motion scripting on a fire stroke', () => {
  const recorded = record(torch());
  const motion = recorded.layers[0].motion!;

  it('the Motion tool records the drag with its timing', () => {
    expect(motion.points[0]).toEqual([0, 0, 0]);
    expect(motion.points[60]).toEqual([60, 200, 0]);
    expect(motion.points.at(-1)).toEqual([180, 200, 0]);
    expect(motion.speed).toBe(1);
  });

  it('anchored samples follow the path exactly, looping; the free tip trails behind', () => {
    const tr = trace(recorded, 200);
    const o = { x: 0, y: 0 };
    for (const f of tr.slice(1)) {
      motionOffset(motion, f.frame, o);
      expect(f.strokes[0].points[0][0]).toBeCloseTo(300 + o.x, 2);
      expect(f.strokes[0].points[0][1]).toBeCloseTo(440 + o.y, 2);
    }
    // Looping: frame 190 is frame 10 again.
    expect(tr[190].strokes[0].points[0][0]).toBeCloseTo(tr[10].strokes[0].points[0][0], 6);
    const t = trailing(tr.slice(0, 181));
    expect(t.lag).toBeGreaterThanOrEqual(3);
    // It trails, and is not left behind: once the torch holds still, the tip catches up.
    expect(Number.isFinite(t.lag)).toBe(true);
    expect(t.behind).toBeGreaterThan(10);
  });

  it('faster playback (Speed 2) drags the tip further behind', () => {
    const store = createEditorStore(recorded);
    store.getState().edit('Speed', setMotionSpeed('fire', 2));
    const slow = trailing(trace(recorded, 180));
    const fast = trailing(trace(store.getState().doc, 90));
    expect(fast.behind).toBeGreaterThan(slow.behind);
    console.log(
      `trailing over a 200 px move and a hold: speed 1 (moving 60 frames) — tip half way ${slow.lag} frames after the base, ` +
        `up to ${slow.behind.toFixed(1)} px behind; speed 2 (moving 30 frames) — ${fast.lag} frames, up to ${fast.behind.toFixed(1)} px`,
    );
  });

  it('particles already emitted keep their trajectories while the layer moves', () => {
    const tr = trace(recorded, 50);
    // The first particle was emitted at frame 0, before the layer moved: it stays on x = 300.
    const firstX = tr.slice(1, 50).map((f) => f.particles[0].x);
    for (const x of firstX) expect(x).toBeCloseTo(firstX[0], 6);
    // A particle emitted later starts from where the brush is then.
    expect(tr[50].particles.at(-1)!.x).toBeGreaterThan(firstX[0] + 100);
  });
});
