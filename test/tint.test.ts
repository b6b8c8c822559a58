import { createCanvas } from '@napi-rs/canvas';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { loadScene } from '../src/core/load/loadScene.ts';
import { compileTint, tintAt } from '../src/core/particles/particleTint.ts';
import type { EnergyBrush, Scene, Tint } from '../src/core/format/scene.ts';
import { draw } from '../src/render/draw.ts';
import { traceFrame } from '../src/cli/traceFrame.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';
import { sceneArb } from './support/sceneArb.ts';

// Particles that change colour and opacity (issue #6, item 2): the blend each frame,
// the recovery, stops along the path, what the renderer paints and what the trace says.

const RED: Tint = { stops: [{ at: 0, color: '#ff0000', opacity: 1 }], amount: 0.5, recovery: 0.05 };

/** A black horizontal line at y = 200, x 100..500, anchored at both ends, and an upward brush at x = 300. */
function tintScene(tint: Tint | null, over: Partial<EnergyBrush> = {}): Scene {
  return scene({
    layers: [
      layer({
        strokes: [
          stroke({
            points: line(100, 500, 200),
            color: '#000000',
            anchors: [
              [0, 0.02],
              [0.98, 1],
            ],
          }),
        ],
        brushes: [
          brush({
            path: [
              [300, 460],
              [300, -60],
            ],
            // No push: only colour changes, so positions stay put.
            strength: 0,
            size: 60,
            interval: 8,
            speed: 4,
            tint,
            ...over,
          }),
        ],
      }),
    ],
  });
}

function run(world: World, frames: number): void {
  for (let i = 0; i < frames; i++) step(world);
}

/** Shown [r, g, b] (0..1) and opacity factor of sample i of the first stroke. */
function shown(world: World, i: number, own = [0, 0, 0]): [number, number, number, number] {
  const s = frameOf(world).layers[0].strokes[0];
  const t = s.tint!;
  const m = t[i * 5 + 3];
  return [
    own[0] * (1 - m) + t[i * 5],
    own[1] * (1 - m) + t[i * 5 + 1],
    own[2] * (1 - m) + t[i * 5 + 2],
    t[i * 5 + 4],
  ];
}

/** Index of the sample nearest x on the first stroke. */
function sampleAt(world: World, x: number): number {
  const s = frameOf(world).layers[0].strokes[0];
  let best = 0;
  for (let i = 0; i < s.count; i++) {
    if (Math.abs(s.xy[i * 2] - x) < Math.abs(s.xy[best * 2] - x)) best = i;
  }
  return best;
}

describe('tint in the core', () => {
  it('leaves strokes without colour state until a tinting brush is on their layer', () => {
    const world = compile(tintScene(null));
    run(world, 60);
    expect(frameOf(world).layers[0].strokes[0].tint).toBeNull();
  });

  it('turns the samples a particle passes toward its colour, and no others', () => {
    const world = compile(tintScene(RED));
    run(world, 120);
    const near = shown(world, sampleAt(world, 300));
    expect(near[0]).toBeGreaterThan(0.9);
    expect(near[1]).toBeLessThan(0.05);
    // 200 px from the brush, beyond its particles' 60 px: its own black, opacity kept.
    expect(shown(world, sampleAt(world, 100))).toEqual([0, 0, 0, 1]);
    // Positions are untouched by colour (strength 0).
    const s = frameOf(world).layers[0].strokes[0];
    for (let i = 0; i < s.count; i++) expect(s.xy[i * 2 + 1]).toBeCloseTo(200, 9);
  });

  it('moves a sample by α = min(1, Σ amount·(1 − r²)²) toward the target, exactly', () => {
    const world = compile(tintScene({ ...RED, recovery: 0 }));
    step(world);
    const i = sampleAt(world, 320);
    // Step until this frame's particles (after the move stage) reach the sample.
    let before = shown(world, i);
    let sum = 0;
    for (let frame = 0; frame < 300 && sum === 0; frame++) {
      before = shown(world, i);
      step(world);
      const f = frameOf(world);
      const s = f.layers[0].strokes[0];
      const x = s.xy[i * 2];
      const y = s.xy[i * 2 + 1];
      for (const p of f.layers[0].particles) {
        const r2 = ((x - p.x) ** 2 + (y - p.y) ** 2) / p.size ** 2;
        if (r2 < 1) sum += 0.5 * (1 - r2) ** 2;
      }
    }
    expect(sum).toBeGreaterThan(0);
    const alpha = Math.min(1, sum);
    const after = shown(world, i);
    expect(after[0]).toBeCloseTo(before[0] + alpha * (1 - before[0]), 12);
    expect(after[1]).toBeCloseTo(before[1] * (1 - alpha), 12);
  });

  it('returns to the stroke’s own colour by its recovery rate once no particle is near', () => {
    const doc = tintScene(RED);
    const world = compile(doc);
    run(world, 120);
    const i = sampleAt(world, 300);
    // The brush is removed: its particles go, the colour state stays and recovers.
    patchWorld(world, { ...doc, layers: [{ ...doc.layers[0], brushes: [] }] });
    let m = frameOf(world).layers[0].strokes[0].tint![i * 5 + 3];
    expect(m).toBeGreaterThan(0.9);
    for (let k = 0; k < 20; k++) {
      step(world);
      const next = frameOf(world).layers[0].strokes[0].tint![i * 5 + 3];
      // Geometric: m′ = (1 − ρ)·m, ρ close to the brush's 0.05 after so many passes.
      expect(next / m).toBeGreaterThan(0.949);
      expect(next / m).toBeLessThan(0.951);
      m = next;
    }
    run(world, 400);
    const back = shown(world, i);
    expect(back[0]).toBeLessThan(1e-3);
    expect(back[3]).toBeCloseTo(1, 3);
  });

  it('a stop without a colour changes only opacity: smoke that thins out', () => {
    const world = compile(
      tintScene({ stops: [{ at: 0, color: null, opacity: 0.2 }], amount: 0.5, recovery: 0 }),
    );
    run(world, 120);
    const [r, g, b, o] = shown(world, sampleAt(world, 300), [0.2, 0.4, 0.6]);
    expect([r, g, b].map((v) => Math.round(v * 1000) / 1000)).toEqual([0.2, 0.4, 0.6]);
    expect(o).toBeCloseTo(0.2, 3);
  });

  it('colours follow the stops over the particle’s progress: yellow low, red high', () => {
    const fire: Tint = {
      stops: [
        { at: 0, color: '#ffff00', opacity: 1 },
        { at: 1, color: '#ff0000', opacity: 1 },
      ],
      amount: 1,
      recovery: 0,
    };
    const at = (y: number) => {
      const doc = tintScene(fire);
      const l = doc.layers[0];
      const moved = { ...l.strokes[0], points: line(100, 500, y) };
      const world = compile({ ...doc, layers: [{ ...l, strokes: [moved] }] });
      run(world, 200);
      return shown(world, sampleAt(world, 300));
    };
    // The path runs from y = 460 up to y = −60: y = 400 is 11% along, y = 40 is 81%.
    const low = at(400);
    const high = at(40);
    expect(low[0]).toBeCloseTo(1, 2);
    expect(low[1]).toBeCloseTo(1 - 0.115, 1);
    expect(high[1]).toBeCloseTo(1 - 0.808, 1);
    const ct = compileTint(fire)!;
    const out = new Float64Array(5);
    tintAt(ct, 0.25, out, 0);
    expect(Array.from(out)).toEqual([1, 0.75, 0, 1, 1]);
  });

  it('a custom particle’s tint serves its brushes; a brush’s own tint wins', () => {
    const base = tintScene(null, { particle: 'p1' });
    const particle = {
      id: 'p1',
      name: 'p1',
      color: '#000000',
      resolution: 2,
      keyframes: [{ lifetime: 1, field: [0, 0, 0, 0, 0, 0, 0, 0] }],
      tint: RED,
    };
    const world = compile({ ...base, particles: [particle] });
    run(world, 120);
    expect(shown(world, sampleAt(world, 300))[0]).toBeGreaterThan(0.9);

    const blue: Tint = { ...RED, stops: [{ at: 0, color: '#0000ff', opacity: 1 }] };
    const own = tintScene(blue, { particle: 'p1' });
    const w2 = compile({ ...own, particles: [particle] });
    run(w2, 120);
    const c = shown(w2, sampleAt(w2, 300));
    expect(c[2]).toBeGreaterThan(0.9);
    expect(c[0]).toBeLessThan(0.05);
  });

  it('resampling carries colour state with the samples', () => {
    // A free strand pushed hard grows new samples; their colours lie between their neighbours'.
    const doc = tintScene(RED, { strength: 3 });
    const world = compile(doc);
    const n0 = frameOf(world).layers[0].strokes[0].count;
    run(world, 150);
    const s = frameOf(world).layers[0].strokes[0];
    expect(s.count).toBeGreaterThan(n0);
    expect(s.tint!.length).toBe(s.count * 5);
    let tinted = 0;
    for (let i = 0; i < s.count; i++) if (s.tint![i * 5 + 3] > 0.2) tinted++;
    expect(tinted).toBeGreaterThan(10);
  });

  it('keeps every colour state in range on random documents (no NaN, 0 ≤ q ≤ m ≤ 1, 0 ≤ o ≤ 1)', () => {
    fc.assert(
      fc.property(sceneArb, (sc) => {
        const world = compile(sc);
        run(world, 40);
        for (const l of frameOf(world).layers) {
          for (const s of l.strokes) {
            if (!s.tint) continue;
            for (let i = 0; i < s.count; i++) {
              const k = i * 5;
              const m = s.tint[k + 3];
              if (!(m >= 0 && m <= 1 + 1e-12)) return false;
              for (let c = 0; c < 3; c++) {
                if (!(s.tint[k + c] >= -1e-12 && s.tint[k + c] <= m + 1e-12)) return false;
              }
              if (!(s.tint[k + 4] >= -1e-12 && s.tint[k + 4] <= 1 + 1e-12)) return false;
            }
          }
        }
        return true;
      }),
      { numRuns: 60 },
    );
  });
});

describe('tint in files', () => {
  it('loads with defaults and names bad values by JSON path', () => {
    const doc = JSON.parse(JSON.stringify(tintScene(null))) as Scene;
    (doc.layers[0].brushes[0] as unknown as Record<string, unknown>).tint = {
      stops: [{ at: 0.2, color: '#ff0000' }],
    };
    const ok = loadScene(doc);
    expect(ok.ok).toBe(true);
    if (ok.ok) {
      expect(ok.scene.layers[0].brushes[0].tint).toEqual({
        stops: [{ at: 0.2, color: '#ff0000', opacity: 1 }],
        amount: 0.2,
        recovery: 0.02,
      });
    }
    (doc.layers[0].brushes[0] as unknown as Record<string, unknown>).tint = {
      stops: [
        { at: 0.8, color: 'not a colour', opacity: 2 },
        { at: 0.1, color: null },
      ],
      amount: -1,
    };
    const bad = loadScene(doc);
    expect(bad.ok).toBe(false);
    if (bad.ok) return;
    const paths = bad.errors.map((e) => e.path);
    expect(paths).toContain('layers[0].brushes[0].tint.stops[0].color');
    expect(paths).toContain('layers[0].brushes[0].tint.stops[0].opacity');
    expect(paths).toContain('layers[0].brushes[0].tint.amount');
    // Out of order is told once the stops themselves are sound.
    (doc.layers[0].brushes[0] as unknown as Record<string, unknown>).tint = {
      stops: [{ at: 0.8 }, { at: 0.1 }],
    };
    const order = loadScene(doc);
    expect(order.ok).toBe(false);
    if (!order.ok) {
      expect(order.errors.map((e) => e.path)).toEqual(['layers[0].brushes[0].tint.stops']);
    }
  });
});

describe('tint in the renderer and the trace', () => {
  it('paints the tinted part of the line in the particle’s colour, the rest in its own', () => {
    const world = compile(tintScene(RED));
    run(world, 120);
    const canvas = createCanvas(640, 480);
    draw(canvas.getContext('2d'), frameOf(world));
    const px = (x: number, y: number) =>
      Array.from(canvas.getContext('2d').getImageData(x, y, 1, 1).data);
    const mid = px(300, 200);
    expect(mid[0]).toBeGreaterThan(200);
    expect(mid[1]).toBeLessThan(60);
    expect(
      px(110, 200)
        .slice(0, 3)
        .every((v) => v < 40),
    ).toBe(true);
    // Untinted strokes paint exactly as before: the same frame without colour state.
    const f = frameOf(world);
    const plain = {
      ...f,
      layers: f.layers.map((l) => ({
        ...l,
        strokes: l.strokes.map((s) => ({ ...s, tint: null })),
      })),
    };
    const a = createCanvas(640, 480);
    draw(a.getContext('2d'), plain);
    const neutral = compile(tintScene({ ...RED, amount: 1e-9 }));
    run(neutral, 10);
    const b = createCanvas(640, 480);
    draw(b.getContext('2d'), frameOf(neutral));
    expect(b.toBuffer('image/png').equals(a.toBuffer('image/png'))).toBe(true);
  });

  it('fills take the tint too, as a gradient', () => {
    const doc = tintScene(RED);
    const l = doc.layers[0];
    // A closed square around the brush's path, filled light grey.
    const square = stroke({
      points: [
        [260, 160],
        [340, 160],
        [340, 240],
        [260, 240],
      ],
      closed: true,
      fill: '#dddddd',
      anchors: [[0, 1]],
    });
    const world = compile({ ...doc, layers: [{ ...l, strokes: [square] }] });
    run(world, 120);
    const canvas = createCanvas(640, 480);
    draw(canvas.getContext('2d'), frameOf(world));
    const [r, g, b] = canvas.getContext('2d').getImageData(300, 200, 1, 1).data;
    expect(r).toBeGreaterThan(200);
    expect(g).toBeLessThan(120);
    expect(b).toBeLessThan(120);
  });

  it('the trace lists shown colours per sample, only once a stroke is tinted', () => {
    const plain = compile(tintScene(null));
    run(plain, 10);
    expect(traceFrame(frameOf(plain), 10).strokes[0]).not.toHaveProperty('colors');

    const world = compile(tintScene(RED));
    run(world, 120);
    const t = traceFrame(frameOf(world), 120).strokes[0];
    expect(t.colors).toHaveLength(t.points.length);
    const i = t.points.findIndex(([x]) => Math.abs(x - 300) < 3);
    expect(t.colors![i][0]).toBeGreaterThan(230);
    expect(t.colors![i][3]).toBe(1);
    expect(t.colors![0]).toEqual([0, 0, 0, 1]);
  });
});
