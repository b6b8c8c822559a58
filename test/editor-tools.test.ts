import { describe, expect, it } from 'vitest';
import { fc, test as fcTest } from '@fast-check/vitest';
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  type Frame,
  type Point,
  type Scene,
} from '../src/core/index.ts';
import { inRanges, sampleStroke } from '../src/core/strokes/sampleStroke.ts';
import {
  arcFractions,
  densifyPath,
  distanceToSegment,
  fractionRanges,
  isAtRest,
  mergeRanges,
  polylineRangesNear,
  touchedSamples,
} from '../src/editor/tools/constraintRanges.ts';
import { hitBrushHandle } from '../src/editor/tools/hitBrushHandle.ts';
import { polylineLength, simplifyPoints } from '../src/editor/tools/simplifyPoints.ts';
import {
  placementPart,
  polygonArea,
  resizePlacement,
} from '../src/editor/tools/texturePlacement.ts';
import type { ToolContext, ToolPointer } from '../src/editor/tools/CanvasTool.ts';
import { ConstraintTool } from '../src/editor/tools/constraintTool.ts';
import { EnergyBrushTool } from '../src/editor/tools/energyBrushTool.ts';
import { MotionTool } from '../src/editor/tools/motionTool.ts';
import { SelectTool } from '../src/editor/tools/selectTool.ts';
import { StrokeTool } from '../src/editor/tools/strokeTool.ts';
import { hitStroke } from '../src/editor/tools/hitStroke.ts';
import { TextureTool } from '../src/editor/tools/textureTool.ts';
import {
  MAX_ZOOM,
  MIN_ZOOM,
  fitView,
  panView,
  sceneToScreen,
  screenToScene,
  wheelZoomFactor,
  zoomAt,
  type View,
} from '../src/editor/tools/view.ts';
import { LiveSimulation } from '../src/editor/live/LiveSimulation.ts';
import { createEditorStore } from '../src/editor/state/editorStore.ts';
import { textureDraft } from '../src/editor/state/textureDraft.ts';

const finite = (min: number, max: number) => fc.double({ min, max, noNaN: true });
const viewArb = fc.record({
  zoom: finite(MIN_ZOOM, MAX_ZOOM),
  x: finite(-5e3, 5e3),
  y: finite(-5e3, 5e3),
});
const vecArb = fc.record({ x: finite(-1e4, 1e4), y: finite(-1e4, 1e4) });

describe('view', () => {
  fcTest.prop([viewArb, vecArb])('screen ↔ scene round-trips', (view, p) => {
    const back = sceneToScreen(view, screenToScene(view, p));
    expect(back.x).toBeCloseTo(p.x, 6);
    expect(back.y).toBeCloseTo(p.y, 6);
  });

  fcTest.prop([viewArb, vecArb, finite(0.1, 10)])(
    'zooming around a point keeps the scene point under it',
    (view, screen, factor) => {
      const before = screenToScene(view, screen);
      const after = screenToScene(zoomAt(view, screen, factor), screen);
      expect(after.x).toBeCloseTo(before.x, 4);
      expect(after.y).toBeCloseTo(before.y, 4);
    },
  );

  it('clamps the zoom, still around the point', () => {
    const v: View = { zoom: 1, x: 10, y: 20 };
    const z = zoomAt(v, { x: 100, y: 100 }, 1e6);
    expect(z.zoom).toBe(MAX_ZOOM);
    expect(screenToScene(z, { x: 100, y: 100 }).x).toBeCloseTo(90, 9);
    expect(zoomAt(v, { x: 0, y: 0 }, 1e-6).zoom).toBe(MIN_ZOOM);
  });

  it('fits the scene centred with a margin', () => {
    const v = fitView(800, 600, 1000, 1000, 40);
    // Width decides: (1000 − 80) / 800.
    expect(v.zoom).toBeCloseTo(1.15, 9);
    const tl = sceneToScreen(v, { x: 0, y: 0 });
    const br = sceneToScreen(v, { x: 800, y: 600 });
    expect(tl.x).toBeCloseTo(40, 9);
    expect(br.x).toBeCloseTo(960, 9);
    expect((tl.y + br.y) / 2).toBeCloseTo(500, 9);
    // A tiny canvas still shows the scene whole.
    const small = fitView(800, 600, 50, 40);
    expect(800 * small.zoom).toBeLessThanOrEqual(50);
    expect(600 * small.zoom).toBeLessThanOrEqual(40);
  });

  it('pans by screen px', () => {
    expect(panView({ zoom: 2, x: 1, y: 2 }, 5, -3)).toEqual({ zoom: 2, x: 6, y: -1 });
  });

  it('wheel down zooms out, up zooms in; a pinch is steeper; a big delta is capped', () => {
    expect(wheelZoomFactor(100, 0, false)).toBeLessThan(1);
    expect(wheelZoomFactor(-100, 0, false)).toBeGreaterThan(1);
    expect(wheelZoomFactor(-100, 0, false)).toBeCloseTo(Math.exp(0.15), 9);
    expect(wheelZoomFactor(-10, 0, true)).toBeGreaterThan(wheelZoomFactor(-10, 0, false));
    expect(wheelZoomFactor(-3, 1, false)).toBeCloseTo(wheelZoomFactor(-48, 0, false), 9);
    expect(wheelZoomFactor(-1e6, 0, true)).toBeCloseTo(Math.exp(0.5), 9);
  });
});

describe('simplifyPoints', () => {
  it('drops points closer than the distance and keeps the last', () => {
    const pts: Point[] = [
      [0, 0],
      [0.5, 0],
      [1, 0],
      [2, 0],
      [2.2, 0],
      [2.4, 0.1],
    ];
    expect(simplifyPoints(pts, 1.5)).toEqual([
      [0, 0],
      [2.4, 0.1],
    ]);
    expect(simplifyPoints(pts, 0.9)).toEqual([
      [0, 0],
      [1, 0],
      [2.4, 0.1],
    ]);
  });

  it('keeps pressure and leaves far-apart points alone', () => {
    const pts: Point[] = [
      [0, 0, 0.2],
      [10, 0, 0.5],
      [20, 0, 0.9],
    ];
    expect(simplifyPoints(pts, 1.5)).toEqual(pts);
    expect(simplifyPoints([], 1)).toEqual([]);
    expect(simplifyPoints([[3, 4]], 1)).toEqual([[3, 4]]);
  });

  fcTest.prop([
    fc.array(fc.tuple(finite(-100, 100), finite(-100, 100)), { minLength: 2, maxLength: 60 }),
  ])('kept neighbours are ≥ d apart except at the end, and the ends are kept', (raw) => {
    const pts = raw as Point[];
    const out = simplifyPoints(pts, 1.5);
    expect(out[0]).toBe(pts[0]);
    expect(out.at(-1)).toBe(pts.at(-1));
    for (let i = 1; i < out.length - 1; i++) {
      expect(
        Math.hypot(out[i][0] - out[i - 1][0], out[i][1] - out[i - 1][1]),
      ).toBeGreaterThanOrEqual(1.5);
    }
  });

  it('measures a polyline', () => {
    expect(
      polylineLength([
        [0, 0],
        [3, 4],
        [3, 10],
      ]),
    ).toBe(11);
  });
});

describe('brushing constraints: pointer path → arc-length ranges', () => {
  const line: Point[] = [
    [0, 0],
    [100, 0],
  ];

  it('projects onto the drawn polyline', () => {
    // A dab at the start covers the first 10 px of 100.
    expect(polylineRangesNear(line, false, [{ x: 0, y: 0 }], 10)).toEqual([[0, 0.1]]);
    // A dab above the line at x = 50, 6 px off: half-chord 8.
    const [[a, b]] = polylineRangesNear(line, false, [{ x: 50, y: 6 }], 10);
    expect(a).toBeCloseTo(0.42, 2);
    expect(b).toBeCloseTo(0.58, 2);
    // Too far: nothing.
    expect(polylineRangesNear(line, false, [{ x: 50, y: 11 }], 10)).toEqual([]);
    // A sweep along the line covers it, padded and clamped.
    const sweep = polylineRangesNear(
      line,
      false,
      [
        { x: 20, y: 3 },
        { x: 60, y: -3 },
      ],
      10,
      0.05,
    );
    expect(sweep).toHaveLength(1);
    expect(sweep[0][0]).toBeCloseTo(0.05, 2);
    expect(sweep[0][1]).toBeCloseTo(0.75, 2);
  });

  it('measures along a bent polyline, and counts the closing segment of a closed one', () => {
    const bent: Point[] = [
      [0, 0],
      [30, 0],
      [30, 40],
    ];
    // Length 70; a dab at the end covers its last 10 px.
    const [[a, b]] = polylineRangesNear(bent, false, [{ x: 30, y: 40 }], 10);
    expect(a).toBeCloseTo(60 / 70, 6);
    expect(b).toBe(1);
    // Closed: a square of side 10, perimeter 40; a dab at the origin wraps around.
    const square: Point[] = [
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ];
    const wrapped = polylineRangesNear(square, true, [{ x: 0, y: 0 }], 2);
    expect(wrapped).toHaveLength(2);
    expect(wrapped[0][0]).toBe(0);
    expect(wrapped[0][1]).toBeCloseTo(2 / 40, 6);
    expect(wrapped[1][0]).toBeCloseTo(38 / 40, 6);
    expect(wrapped[1][1]).toBe(1);
  });

  // The point of projecting onto the drawn polyline: the core turns the ranges back
  // into per-sample flags with the same u, so exactly the brushed samples are marked.
  fcTest.prop([
    fc.array(fc.tuple(finite(0, 400), finite(0, 400)), { minLength: 2, maxLength: 12 }),
    fc.boolean(),
    fc.array(fc.record({ x: finite(0, 400), y: finite(0, 400) }), { minLength: 1, maxLength: 6 }),
    finite(3, 30),
  ])('marks every sample within the radius and none much farther', (raw, closed, path, r) => {
    const points = raw as Point[];
    const smp = sampleStroke(points, closed);
    const n = smp.u.length;
    if (n < 2) return;
    const pairs = smp.closed ? n : n - 1;
    const ranges = polylineRangesNear(points, closed, path, r, 0.5 / pairs);
    const dense = densifyPath(path, r / 4);
    for (let i = 0; i < n; i++) {
      const s = { x: smp.xy[2 * i], y: smp.xy[2 * i + 1] };
      let d = Infinity;
      for (let k = 0; k < path.length; k++) {
        d = Math.min(
          d,
          k === 0
            ? Math.hypot(s.x - path[0].x, s.y - path[0].y)
            : distanceToSegment(s, path[k - 1], path[k]),
        );
      }
      for (const c of dense) d = Math.min(d, Math.hypot(s.x - c.x, s.y - c.y));
      // Within 0.99 r of the path (the disks' coverage) ⇒ marked; marked ⇒ within r and
      // half a spacing of padding along the line.
      if (d <= 0.99 * r) expect(inRanges(smp.u[i], ranges)).toBe(true);
      if (inRanges(smp.u[i], ranges)) expect(d).toBeLessThanOrEqual(r + smp.spacing / 2 + 1e-6);
    }
    for (const [a, b] of ranges) {
      expect(a).toBeGreaterThanOrEqual(0);
      expect(b).toBeLessThanOrEqual(1);
      expect(a).toBeLessThanOrEqual(b);
    }
  });

  it('finds touched samples of a deformed shape and their arc fractions', () => {
    // Five samples along an L: (0,0) (10,0) (20,0) (20,10) (20,20).
    const xy = Float64Array.of(0, 0, 10, 0, 20, 0, 20, 10, 20, 20);
    expect(touchedSamples(xy, 5, [{ x: 19, y: 11 }], 2)).toEqual([3]);
    expect(
      touchedSamples(
        xy,
        5,
        [
          { x: 0, y: 1 },
          { x: 20, y: 1 },
        ],
        2,
      ),
    ).toEqual([0, 1, 2]);
    expect([...arcFractions(xy, 5, false)]).toEqual([0, 0.25, 0.5, 0.75, 1]);
    // Closed: the closing segment (√800 ≈ 28.3) counts, so the last sample is < 1.
    const u = arcFractions(xy, 5, true);
    expect(u[4]).toBeCloseTo(40 / (40 + Math.sqrt(800)), 9);
  });

  it('merges touched fractions into contiguous runs', () => {
    // Samples 0,1,2 and 6,7 of 10 (spacing 1/9), padded by half a spacing.
    const us = [0, 1, 2, 6, 7].map((i) => i / 9);
    const runs = fractionRanges(us, 0.5 / 9);
    expect(runs).toHaveLength(2);
    expect(runs[0][0]).toBe(0);
    expect(runs[0][1]).toBeCloseTo(2.5 / 9, 9);
    expect(runs[1][0]).toBeCloseTo(5.5 / 9, 9);
    expect(runs[1][1]).toBeCloseTo(7.5 / 9, 9);
    expect(
      mergeRanges([
        [0.5, 0.7],
        [0.1, 0.2],
        [0.65, 0.9],
        [0.2, 0.3],
        [1.2, 0.95],
      ]),
    ).toEqual([
      [0.1, 0.3],
      [0.5, 0.9],
      [0.95, 1],
    ]);
    expect(mergeRanges([])).toEqual([]);
  });

  it('knows a stroke at rest from a deformed one', () => {
    const smp = sampleStroke(line, false);
    expect(isAtRest(smp.xy, smp.u.length, smp.xy)).toBe(true);
    const moved = smp.xy.slice();
    moved[5] += 2;
    expect(isAtRest(moved, smp.u.length, smp.xy)).toBe(false);
    expect(isAtRest(smp.xy.subarray(0, 4), 2, smp.xy)).toBe(false);
  });
});

function frameWithBrushes(brushes: { id: string; path: number[] }[], visible = true): Frame {
  return {
    frame: 0,
    width: 800,
    height: 600,
    background: '#fff',
    layers: [
      {
        id: 'l1',
        name: 'L',
        visible,
        running: true,
        strokes: [],
        forces: [],
        particles: [],
        brushes: brushes.map((b) => ({
          id: b.id,
          particle: 'smoke',
          kind: 'smoke' as const,
          color: '#000',
          path: Float64Array.from(b.path),
          size: 60,
        })),
      },
    ],
    velocityAt: () => {},
  };
}

describe('hitBrushHandle', () => {
  const frame = frameWithBrushes([
    { id: 'a', path: [100, 100, 100, 0] },
    { id: 'b', path: [110, 100, 300, 300] },
  ]);

  it('hits the nearest handle within the radius', () => {
    expect(hitBrushHandle(frame, { x: 101, y: 100 }, 10)).toBe('a');
    expect(hitBrushHandle(frame, { x: 108, y: 101 }, 10)).toBe('b');
    expect(hitBrushHandle(frame, { x: 100, y: 40 }, 10)).toBeNull();
    // Only the start is a handle, not the end.
    expect(hitBrushHandle(frame, { x: 300, y: 300 }, 10)).toBeNull();
  });

  it('prefers the later brush on a tie, ignores hidden layers', () => {
    const same = frameWithBrushes([
      { id: 'a', path: [0, 0, 1, 1] },
      { id: 'b', path: [0, 0, 2, 2] },
    ]);
    expect(hitBrushHandle(same, { x: 0, y: 0 }, 10)).toBe('b');
    const hidden = frameWithBrushes([{ id: 'a', path: [0, 0, 1, 1] }], false);
    expect(hitBrushHandle(hidden, { x: 0, y: 0 }, 10)).toBeNull();
  });
});

describe('texture placement', () => {
  const r = { x: 100, y: 100, width: 200, height: 100 };

  it('tells the resize handle, the move handle and outline, and the inside apart', () => {
    expect(placementPart(r, { x: 298, y: 202 }, 10)).toBe('resize');
    expect(placementPart(r, { x: 102, y: 97 }, 10)).toBe('move');
    expect(placementPart(r, { x: 200, y: 101 }, 10)).toBe('move');
    expect(placementPart(r, { x: 200, y: 150 }, 10)).toBeNull();
    expect(placementPart(r, { x: 50, y: 150 }, 10)).toBeNull();
  });

  it('resizes from the corner keeping the aspect', () => {
    const bigger = resizePlacement(r, { x: 500, y: 200 });
    expect(bigger.x).toBe(100);
    expect(bigger.width / bigger.height).toBeCloseTo(2, 9);
    expect(bigger.width).toBeGreaterThan(200);
    const tiny = resizePlacement(r, { x: 0, y: 0 });
    expect(Math.min(tiny.width, tiny.height)).toBeCloseTo(8, 9);
  });

  it('measures a lasso', () => {
    expect(
      Math.abs(
        polygonArea([
          [0, 0],
          [10, 0],
          [10, 10],
          [0, 10],
        ]),
      ),
    ).toBe(100);
  });
});

// ——— The tools, driven as the canvas drives them, on a real store and simulation ———

function sceneWith(layers: Scene['layers']): Scene {
  return { ...emptyScene(), width: 400, height: 300, layers };
}

function setup(doc: Scene, zoom = 1) {
  const store = createEditorStore(doc);
  const sim = new LiveSimulation(store);
  const ctx: ToolContext = { store, sim, zoom: () => zoom, image: () => undefined };
  return { store, sim, ctx };
}

const at = (x: number, y: number, extra: Partial<ToolPointer> = {}): ToolPointer => ({
  x,
  y,
  pressure: undefined,
  inCanvas: true,
  ...extra,
});

function drag(
  tool: {
    down(p: ToolPointer): boolean;
    move(p: ToolPointer): void;
    up(p: ToolPointer): void;
    tick?(): void;
  },
  pts: ToolPointer[],
) {
  tool.down(pts[0]);
  for (const p of pts.slice(1, -1)) {
    tool.move(p);
    tool.tick?.();
  }
  tool.up(pts[pts.length - 1]);
}

function line(
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  n: number,
  extra?: Partial<ToolPointer>,
) {
  return Array.from({ length: n + 1 }, (_, i) =>
    at(x0 + ((x1 - x0) * i) / n, y0 + ((y1 - y0) * i) / n, extra),
  );
}

describe('StrokeTool', () => {
  it('adds one simplified stroke in the draw style, one undo step', () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    store.getState().set({
      drawStyle: {
        color: '#ff0000',
        width: 5,
        opacity: 0.5,
        dynamic: false,
        rigidBody: true,
        fill: null,
      },
    });
    drag(new StrokeTool(ctx), line(10, 10, 110, 10, 400));
    const [stroke] = store.getState().doc.layers[0].strokes;
    expect(stroke).toMatchObject({
      color: '#ff0000',
      width: 5,
      opacity: 0.5,
      dynamic: false,
      rigidBody: true,
      closed: false,
    });
    // 401 positions 0.25 px apart → points ≥ 1.5 px apart.
    expect(stroke.points.length).toBeLessThan(80);
    expect(stroke.points[0]).toEqual([10, 10]);
    expect(stroke.points.at(-1)).toEqual([110, 10]);
    expect(stroke.points.every((p) => p.length === 2)).toBe(true);
    expect(store.getState().history.past).toHaveLength(1);
  });

  it('keeps pen pressure, closes filled strokes, ignores a click', () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    store.getState().set({ drawStyle: { ...store.getState().drawStyle, fill: '#00ff00' } });
    const tool = new StrokeTool(ctx);
    drag(tool, [at(5, 5, { pressure: 0.3 }), at(5, 5, { pressure: 0.3 })]);
    expect(store.getState().doc.layers[0].strokes).toHaveLength(0);
    drag(tool, line(0, 0, 50, 50, 10, { pressure: 0.7 }));
    const [s] = store.getState().doc.layers[0].strokes;
    expect(s.points[0]).toEqual([0, 0, 0.7]);
    expect(s).toMatchObject({ closed: true, fill: '#00ff00' });
  });

  it('says so when it draws on a hidden layer, with a button that shows the layer', () => {
    const { store, ctx } = setup(sceneWith([{ ...defaultLayer('l1', 'Sky'), visible: false }]));
    store.getState().set({ activeLayerId: 'l1' });
    drag(new StrokeTool(ctx), line(0, 0, 50, 0, 10));
    const [message] = store.getState().messages;
    expect(message.text).toMatch(/hidden/);
    expect(message.action?.label).toBe('Show layer');
    message.action?.run();
    expect(store.getState().doc.layers[0].visible).toBe(true);
    // The stroke and the show are two undo steps.
    expect(store.getState().history.past).toHaveLength(2);
    drag(new StrokeTool(ctx), line(0, 10, 50, 10, 10));
    expect(store.getState().messages).toHaveLength(1);
  });

  it('adds a layer first when there is none, in the same edit', () => {
    const { store, ctx } = setup(sceneWith([]));
    drag(new StrokeTool(ctx), line(0, 0, 50, 0, 10));
    const { doc, activeLayerId, history } = store.getState();
    expect(doc.layers).toHaveLength(1);
    expect(doc.layers[0].strokes).toHaveLength(1);
    expect(activeLayerId).toBe(doc.layers[0].id);
    expect(history.past).toHaveLength(1);
    store.getState().undo();
    expect(store.getState().doc.layers).toHaveLength(0);
  });
});

describe('SelectTool', () => {
  const layerWith = (id: string, strokes: Scene['layers'][0]['strokes']) => ({
    ...defaultLayer(id, id),
    strokes,
  });
  const flat = (id: string, y: number, over: Partial<Scene['layers'][0]['strokes'][0]> = {}) => ({
    ...defaultStroke(id, [
      [100, y],
      [300, y],
    ] as Point[]),
    ...over,
  });

  it('hits the topmost stroke near its line or inside its fill, never a hidden layer', () => {
    const square = {
      ...defaultStroke('sq', [
        [0, 0],
        [50, 0],
        [50, 50],
        [0, 50],
      ] as Point[]),
      closed: true,
      fill: '#ff0000',
    };
    const { sim } = setup(
      sceneWith([layerWith('l1', [flat('a', 100), square]), layerWith('l2', [flat('b', 102)])]),
    );
    const frame = sim.frame();
    expect(hitStroke(frame, { x: 200, y: 101 }, 3)).toEqual({ layer: 'l2', stroke: 'b' });
    expect(hitStroke(frame, { x: 200, y: 96 }, 3)).toEqual({ layer: 'l1', stroke: 'a' });
    expect(hitStroke(frame, { x: 25, y: 25 }, 3)).toEqual({ layer: 'l1', stroke: 'sq' });
    expect(hitStroke(frame, { x: 200, y: 150 }, 3)).toBeNull();
    const { sim: hidden } = setup(
      sceneWith([{ ...layerWith('l1', [flat('a', 100)]), visible: false }]),
    );
    expect(hitStroke(hidden.frame(), { x: 200, y: 100 }, 3)).toBeNull();
  });

  it('selects a stroke and its layer; a drag moves it in one undo step; empty canvas deselects', () => {
    const { store, ctx } = setup(
      sceneWith([layerWith('l1', [flat('a', 100)]), layerWith('l2', [flat('b', 200)])]),
    );
    store.getState().set({ activeLayerId: 'l2', drawMode: 'select' });
    const tool = new SelectTool(ctx);
    drag(tool, line(150, 100, 170, 130, 6));
    const { doc, selectedStrokeId, activeLayerId, history } = store.getState();
    expect([selectedStrokeId, activeLayerId]).toEqual(['a', 'l1']);
    expect(doc.layers[0].strokes[0].points).toEqual([
      [120, 130],
      [320, 130],
    ]);
    expect(history.past).toHaveLength(1);
    expect(tool.down(at(200, 160))).toBe(false);
    expect(store.getState().selectedStrokeId).toBeNull();
    store.getState().undo();
    expect(store.getState().doc.layers[0].strokes[0].points[0]).toEqual([100, 100]);
  });

  it('a cancelled drag puts the stroke back', () => {
    const { store, ctx } = setup(sceneWith([layerWith('l1', [flat('a', 100)])]));
    const tool = new SelectTool(ctx);
    tool.down(at(150, 100));
    tool.move(at(180, 140));
    tool.tick();
    expect(store.getState().doc.layers[0].strokes[0].points[0]).toEqual([130, 140]);
    tool.cancel();
    expect(store.getState().doc.layers[0].strokes[0].points[0]).toEqual([100, 100]);
    expect(store.getState().history.past).toHaveLength(0);
  });
});

describe('ConstraintTool', () => {
  const stroke = () => ({
    ...defaultStroke('s1', [
      [100, 100],
      [300, 100],
    ] as Point[]),
  });

  it('anchors both ends brushed over, in one edit, at the samples brushed', () => {
    const layer = { ...defaultLayer('l1', 'A'), strokes: [stroke()] };
    const { store, sim, ctx } = setup(sceneWith([layer]));
    const tool = new ConstraintTool(ctx, 'anchors');
    drag(tool, line(95, 90, 105, 110, 5));
    drag(tool, line(305, 90, 295, 110, 5));
    const s = store.getState().doc.layers[0].strokes[0];
    expect(s.anchors).toHaveLength(2);
    expect(s.anchors[0][0]).toBe(0);
    expect(s.anchors[1][1]).toBe(1);
    // ~15 px of 200 at each end (radius 10 around x ≤ 105, padded by 3 px).
    expect(s.anchors[0][1]).toBeGreaterThan(0.06);
    expect(s.anchors[0][1]).toBeLessThan(0.1);
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Anchor', 'Anchor']);
    // The core marks exactly the samples near the ends.
    const view = sim.frame().layers[0].strokes[0];
    const marked = [...view.anchored].map((a, i) => (a ? i : -1)).filter((i) => i >= 0);
    for (const i of marked) {
      const x = view.xy[2 * i];
      expect(x <= 118 || x >= 282).toBe(true);
    }
    expect(view.anchored[0]).toBe(1);
    expect(view.anchored[view.count - 1]).toBe(1);
  });

  it('erases what it brushes over, rigidity and anchors alike', () => {
    const layer = {
      ...defaultLayer('l1', 'A'),
      strokes: [
        {
          ...stroke(),
          anchors: [[0, 1]] as [number, number][],
          rigid: [[0.2, 0.8]] as [number, number][],
        },
      ],
    };
    const { store, ctx } = setup(sceneWith([layer]));
    drag(new ConstraintTool(ctx, 'erase'), line(190, 100, 210, 100, 4));
    const s = store.getState().doc.layers[0].strokes[0];
    expect(s.anchors).toHaveLength(2);
    expect(s.rigid).toHaveLength(2);
    expect(s.anchors[0][1]).toBeLessThan(0.45);
    expect(s.anchors[1][0]).toBeGreaterThan(0.55);
  });

  it('leaves other layers and missed strokes alone, and makes no empty undo step', () => {
    const other = { ...defaultLayer('l2', 'B'), strokes: [{ ...stroke(), id: 's2' }] };
    const layer = { ...defaultLayer('l1', 'A'), strokes: [stroke()] };
    const { store, ctx } = setup(sceneWith([layer, other]));
    store.getState().set({ activeLayerId: 'l1' });
    drag(new ConstraintTool(ctx, 'rigid'), line(150, 200, 250, 200, 5));
    expect(store.getState().history.past).toHaveLength(0);
    drag(new ConstraintTool(ctx, 'rigid'), line(150, 100, 250, 100, 5));
    const [l1, l2] = store.getState().doc.layers;
    expect(l1.strokes[0].rigid).toHaveLength(1);
    expect(l2.strokes[0].rigid).toHaveLength(0);
  });

  it('uses the current shape of a deformed stroke', () => {
    // A smoke brush deforms the stroke; brushing over where it is now still hits it.
    // No elastic pull: this strong a jet then stretches the free line to its sample
    // cap, folded many times over the middle, where any fraction is a fair answer.
    const layer = {
      ...defaultLayer('l1', 'A'),
      elasticity: 0,
      strokes: [stroke()],
      brushes: [
        {
          ...defaultBrush(
            'b1',
            [
              [200, 280],
              [200, 20],
            ],
            'smoke',
          ),
          interval: 2,
          size: 80,
          strength: 3,
        },
      ],
    };
    const { store, sim, ctx } = setup(sceneWith([layer]));
    for (let i = 0; i < 120; i++) sim.stepOnce();
    const view = sim.frame().layers[0].strokes[0];
    const mid = Math.floor(view.count / 2);
    const mx = view.xy[2 * mid];
    const my = view.xy[2 * mid + 1];
    expect(Math.abs(my - 100)).toBeGreaterThan(12);
    drag(new ConstraintTool(ctx, 'anchors'), [at(mx, my), at(mx, my)]);
    const [range] = store.getState().doc.layers[0].strokes[0].anchors;
    expect(range[0]).toBeLessThan(0.5 + 0.15);
    expect(range[1]).toBeGreaterThan(0.5 - 0.15);
  });
});

describe('EnergyBrushTool', () => {
  it('sketches a brush of the chosen particle into the active layer and selects it', () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    store.getState().set({ brushParticle: 'swirl' });
    drag(new EnergyBrushTool(ctx), line(200, 280, 200, 20, 100));
    const [b] = store.getState().doc.layers[0].brushes;
    expect(b.particle).toBe('swirl');
    expect(b.path[0]).toEqual([200, 280]);
    expect(b.path.at(-1)).toEqual([200, 20]);
    // ~8 px apart.
    expect(b.path.length).toBeGreaterThan(25);
    expect(b.path.length).toBeLessThan(40);
    expect(store.getState().selectedBrushId).toBe(b.id);
  });

  it('moves a brush by its handle in one undo step; a click elsewhere deselects', () => {
    const brush = defaultBrush('b1', [
      [100, 200],
      [100, 50],
    ]);
    const { store, ctx } = setup(sceneWith([{ ...defaultLayer('l1', 'A'), brushes: [brush] }]));
    const tool = new EnergyBrushTool(ctx);
    drag(tool, line(103, 198, 203, 248, 20));
    expect(store.getState().selectedBrushId).toBe('b1');
    const moved = store.getState().doc.layers[0].brushes[0].path;
    expect(moved[0][0]).toBeCloseTo(200, 6);
    expect(moved[0][1]).toBeCloseTo(250, 6);
    expect(moved[1][0]).toBeCloseTo(200, 6);
    expect(moved[1][1]).toBeCloseTo(100, 6);
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Move brush']);
    // A second drag is its own step.
    drag(tool, line(200, 250, 210, 250, 4));
    expect(store.getState().history.past).toHaveLength(2);
    drag(tool, [at(350, 20), at(350, 20)]);
    expect(store.getState().selectedBrushId).toBeNull();
    store.getState().undo();
    store.getState().undo();
    expect(store.getState().doc.layers[0].brushes[0].path).toEqual(brush.path);
  });

  it('deletes a brush dropped outside the canvas or far outside the scene; undo restores it where it was', () => {
    const brush = defaultBrush('b1', [
      [100, 200],
      [100, 50],
    ]);
    const { store, ctx } = setup(sceneWith([{ ...defaultLayer('l1', 'A'), brushes: [brush] }]));
    const tool = new EnergyBrushTool(ctx);
    const out = line(100, 200, -100, 200, 10);
    out[out.length - 1] = { ...out[out.length - 1], inCanvas: false };
    drag(tool, out);
    expect(store.getState().doc.layers[0].brushes).toHaveLength(0);
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Delete brush']);
    store.getState().undo();
    expect(store.getState().doc.layers[0].brushes[0].path).toEqual(brush.path);
    // Inside the canvas but 60 px beyond the scene's right edge (400): deleted too.
    drag(tool, line(100, 200, 460, 200, 10));
    expect(store.getState().doc.layers[0].brushes).toHaveLength(0);
    store.getState().undo();
    // 20 px beyond: only moved.
    drag(tool, line(100, 200, 420, 200, 10));
    expect(store.getState().doc.layers[0].brushes).toHaveLength(1);
  });
});

describe('TextureTool', () => {
  it('moves and resizes the placed image, then a lasso makes a textured stroke', () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    store.getState().set({ drawMode: 'texture' });
    textureDraft.setState({
      image: 'data:image/png;base64,AAAA',
      x: 50,
      y: 50,
      width: 100,
      height: 50,
    });
    const tool = new TextureTool(ctx);
    // Move by the top-left handle.
    drag(tool, line(50, 50, 60, 70, 4));
    expect(textureDraft.getState()).toMatchObject({ x: 60, y: 70, width: 100, height: 50 });
    // Resize by the bottom-right corner: aspect kept.
    drag(tool, line(160, 120, 260, 170, 4));
    const placed = textureDraft.getState();
    expect(placed.width).toBeCloseTo(200, 6);
    expect(placed.height).toBeCloseTo(100, 6);
    expect(store.getState().history.past).toHaveLength(0);
    // Lasso a square inside it.
    drag(tool, [
      ...line(100, 100, 150, 100, 10),
      ...line(150, 100, 150, 150, 10),
      ...line(150, 150, 100, 150, 10),
    ]);
    const [s] = store.getState().doc.layers[0].strokes;
    expect(s).toMatchObject({ closed: true, fill: null });
    expect(s.texture).toEqual({
      image: 'data:image/png;base64,AAAA',
      x: 60,
      y: 70,
      width: placed.width,
      height: placed.height,
    });
    expect(textureDraft.getState().image).toBeNull();
    expect(store.getState().drawMode).toBe('brush');
  });
});

describe('MotionTool', () => {
  it("records the drag at the scene's fps as the active layer's motion, one edit", () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    let now = 1000;
    const tool = new MotionTool(ctx, () => now);
    tool.down(at(100, 100));
    for (let i = 1; i <= 30; i++) {
      now += 1000 / 60;
      tool.move(at(100 + 2 * i, 100 - i));
      // Two events in one frame keep the later one.
      tool.move(at(100 + 2 * i, 100 - i));
    }
    tool.up(at(160, 70));
    const motion = store.getState().doc.layers[0].motion;
    expect(motion?.speed).toBe(1);
    const pts = motion!.points;
    expect(pts[0]).toEqual([0, 0, 0]);
    expect(pts.at(-1)).toEqual([30, 60, -30]);
    for (let i = 1; i < pts.length; i++) expect(pts[i][0]).toBeGreaterThan(pts[i - 1][0]);
    expect(store.getState().history.past.map((e) => e.label)).toEqual(['Record motion']);
  });

  it('keeps the press as the start when the first moves come in its frame', () => {
    const { store, ctx } = setup(sceneWith([defaultLayer('l1', 'A')]));
    let now = 1000;
    const tool = new MotionTool(ctx, () => now);
    tool.down(at(100, 100));
    now += 2;
    tool.move(at(108, 98));
    tool.move(at(110, 97));
    now += 1000 / 60;
    tool.up(at(116, 95));
    const pts = store.getState().doc.layers[0].motion!.points;
    expect(pts[0]).toEqual([0, 0, 0]);
    expect(pts[1]).toEqual([1, 16, -5]);
    expect(pts).toHaveLength(2);
  });

  it('needs a layer and a drag', () => {
    const { store, ctx } = setup(sceneWith([]));
    expect(new MotionTool(ctx).down(at(0, 0))).toBe(false);
    const withLayer = setup(sceneWith([defaultLayer('l1', 'A')]));
    const tool = new MotionTool(withLayer.ctx, () => 0);
    tool.down(at(5, 5));
    tool.up(at(5, 5));
    expect(withLayer.store.getState().doc.layers[0].motion).toBeNull();
    expect(store.getState().history.past).toHaveLength(0);
  });
});
