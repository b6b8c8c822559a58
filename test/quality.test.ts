/**
 * Issue 11, "Shapes that hold and motion that lives": the thresholds
 * (QUALITY_TARGETS) on the figures of bench/quality.ts, for every bundled example
 * and the test scenes of bench/qualityScenes.ts; and the yardstick itself, on tiny
 * hand-made polylines. One 30 s simulation per scene, shared by its assertions.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import {
  allQualityScenes,
  boundsHeight,
  countNewKinks,
  createQualityMeter,
  findKinks,
  lifeRatio,
  measureScene,
  polygonArea,
  QUALITY_TARGETS as T,
  triangleArea,
  validated,
  type LayerQuality,
  type SceneQuality,
} from '../bench/quality.ts';
import {
  FLAG,
  POLE_RANGE,
  flagScene,
  texturedFlagScene,
  waterSplitScene,
} from '../bench/qualityScenes.ts';
import {
  compile,
  defaultLayer,
  defaultStroke,
  emptyScene,
  frameOf,
  type Frame,
  type Scene,
  type StrokeView,
} from '../src/core/index.ts';

/** Points 6 px apart along a polyline through `corners` (the sample spacing). */
function sampled(corners: [number, number][], closed = false): Float64Array {
  const pts: number[] = [];
  const ends = closed ? [...corners, corners[0]] : corners;
  for (let k = 0; k + 1 < ends.length; k++) {
    const [ax, ay] = ends[k];
    const [bx, by] = ends[k + 1];
    const steps = Math.round(Math.hypot(bx - ax, by - ay) / 6);
    for (let i = 0; i < steps; i++)
      pts.push(ax + ((bx - ax) * i) / steps, ay + ((by - ay) * i) / steps);
  }
  if (!closed) pts.push(...ends[ends.length - 1]);
  return Float64Array.from(pts);
}

describe('the quality yardstick', () => {
  it('measures the area and height of a square', () => {
    const square = [0, 0, 10, 0, 10, 10, 0, 10];
    expect(Math.abs(polygonArea(square, 4))).toBe(100);
    // Reversed, the same square has the opposite sign.
    expect(polygonArea([0, 0, 0, 10, 10, 10, 10, 0], 4)).toBe(-polygonArea(square, 4));
    expect(boundsHeight(square, 4)).toBe(10);
  });

  it('counts a sharp turn between short segments as a kink, at its arc-length position', () => {
    // A straight line of 6 px segments with one sample pushed 5 px sideways: a zig.
    const line = sampled([
      [0, 0],
      [120, 0],
    ]);
    line[10 * 2 + 1] = 5;
    const kinks = findKinks(line, line.length / 2, false);
    expect(kinks.at).toHaveLength(1);
    expect(kinks.at[0] / kinks.length).toBeGreaterThan(0.45);
    expect(kinks.at[0] / kinks.length).toBeLessThan(0.55);
    const straight = sampled([
      [0, 0],
      [120, 0],
    ]);
    expect(countNewKinks(kinks, findKinks(straight, straight.length / 2, false), false)).toBe(1);
  });

  it('does not count a gentle turn, or a sharp one between long segments', () => {
    const gentle = Float64Array.from([0, 0, 6, 0, 11, 3, 15, 8]); // ~30° and ~20° turns
    expect(findKinks(gentle, 4, false).at).toEqual([]);
    const long = Float64Array.from([0, 0, 20, 0, 20, 20]); // 90°, but 20 px segments
    expect(findKinks(long, 3, false).at).toEqual([]);
    // An open line's ends have no turn; a repeated point has no direction.
    expect(findKinks(Float64Array.from([0, 0, 0, 0, 5, 5]), 3, false).at).toEqual([]);
  });

  it('does not count a corner the drawn shape has, but counts one elsewhere', () => {
    // An L at 6 px spacing: its corner is a kink of the drawing itself.
    const L = (arm: number, zigAt = -1) => {
      const xy = sampled([
        [0, 0],
        [arm, 0],
        [arm, 60],
      ]);
      if (zigAt >= 0) xy[zigAt * 2 + 1] = 5;
      return findKinks(xy, xy.length / 2, false);
    };
    const drawn = L(60);
    expect(drawn.at).toEqual([60]);
    // The same L: its corner is not new.
    expect(countNewKinks(L(60), drawn, false)).toBe(0);
    // Its first arm stretched to 66 px: the corner slid one sample along, still the drawn one.
    expect(countNewKinks(L(66), drawn, false)).toBe(0);
    // Its first arm stretched to 120 px: the corner is at another relative place, but
    // at its old arc length from the far end (as by an anchor): still the drawn one.
    expect(countNewKinks(L(120), drawn, false)).toBe(0);
    // A zig a quarter of the way along the first arm is new.
    expect(countNewKinks(L(120, 5), drawn, false)).toBe(1);
  });

  it('matches kinks of a loop across its seam', () => {
    // The four corners of a square at 6 px spacing; the first is at sample 0.
    const square = sampled(
      [
        [0, 0],
        [60, 0],
        [60, 60],
        [0, 60],
      ],
      true,
    );
    const corners = findKinks(square, square.length / 2, true);
    expect(corners).toMatchObject({ at: [0, 60, 120, 180], length: 240 });
    // A kink 2 px before the end of the loop is the corner at its start.
    const nearSeam = { at: [238], index: [39], length: 240, sample: corners.sample };
    expect(countNewKinks(nearSeam, corners, true)).toBe(0);
    // Halfway between two corners it is new.
    expect(countNewKinks({ ...nearSeam, at: [30] }, corners, true)).toBe(1);
  });

  it('matches a mesh outline’s kinks sample by sample', () => {
    // A mesh's outline keeps its samples: a corner that slid along the edge is still
    // the drawn corner at its own sample, and a kink two samples away is new.
    const square = sampled(
      [
        [0, 0],
        [60, 0],
        [60, 60],
        [0, 60],
      ],
      true,
    );
    const corners = findKinks(square, square.length / 2, true);
    expect(corners.index).toEqual([0, 10, 20, 30]);
    const slid = { at: [75], index: [11], length: 240, sample: corners.sample };
    expect(countNewKinks(slid, corners, true)).toBe(1); // by arc length: 15 px off
    expect(countNewKinks(slid, corners, true, true)).toBe(0);
    expect(countNewKinks({ ...slid, index: [12] }, corners, true, true)).toBe(1);
  });

  it('gives a triangle a signed area that changes sign when it flips', () => {
    const tri = Uint32Array.from([0, 1, 2]);
    const rest = triangleArea([0, 0, 10, 0, 0, 10], tri, 0);
    expect(Math.abs(rest)).toBe(50);
    expect(Math.sign(triangleArea([0, 0, 10, 0, 0, -10], tri, 0))).toBe(-Math.sign(rest));
  });

  it('leaves a still layer unjudged (life ratio NaN) and finds nothing new in it', () => {
    expect(lifeRatio(0, 0)).toBeNaN();
    expect(lifeRatio(2, 1)).toBe(0.5);
    const layer = defaultLayer('still', 'Still');
    const square = defaultStroke('square', [
      [100, 100],
      [200, 100],
      [200, 200],
      [100, 200],
    ]);
    square.closed = true;
    square.fill = '#888888';
    const line = defaultStroke('line', [
      [300, 100],
      [300, 300],
    ]);
    // Static: a dynamic square with no brush still settles a little (stretch, resampling).
    layer.strokes = [square, line].map((s) => ({ ...s, dynamic: false }));
    const scene = validated('still', { ...emptyScene(), fps: 10, layers: [layer] });
    const r = measureScene('still', scene, {
      seconds: 3,
      shapeSeconds: 3,
      early: [0, 1],
      late: [2, 3],
    });
    const l = r.layers[0];
    expect(r.frames).toBe(30);
    expect(l.lifeEarly).toBe(0);
    expect(l.lifeLate).toBe(0);
    expect(l.lifeRatio).toBeNaN();
    expect(l.kinksMax).toBe(0);
    expect(l.shape).toMatchObject({
      areaMin: 1,
      areaMax: 1,
      heightMin: 1,
      heightMax: 1,
      crossingFrames: 0,
    });
    expect(l.mesh).toMatchObject({ topologyChange: null, flips: 0, areaMin: 1, areaMax: 1 });
    expect(l.samplesMax).toBe(l.samples0);
  });

  it('counts the flips of a mesh that keeps its triangles, reading its vertices', () => {
    // A filled square; frames are made by hand: a mesh of 5 vertices (outline + centre).
    const layer = defaultLayer('mesh', 'Mesh');
    const square = defaultStroke('square', [
      [0, 0],
      [12, 0],
      [12, 12],
      [0, 12],
    ]);
    square.closed = true;
    square.fill = '#888888';
    layer.strokes = [square];
    const world = compile(validated('mesh', { ...emptyScene(), fps: 1, layers: [layer] }));
    const n = frameOf(world).layers[0].strokes[0].count;
    const outline = frameOf(world).layers[0].strokes[0].xy.slice();
    // One triangle on the bottom edge (0–1), one on the top edge (m–m+1).
    let m = 0;
    while (!(outline[m * 2 + 1] === 12 && outline[m * 2 + 3] === 12)) m++;
    const triangles = Uint32Array.from([0, 1, n, m, m + 1, n]);
    const frameWith = (f: number, centre: [number, number]): Frame => {
      const vertices = new Float64Array(n * 2 + 2);
      vertices.set(outline);
      vertices.set(centre, n * 2);
      const view = { ...frameOf(world).layers[0].strokes[0], triangles, vertices } as StrokeView;
      return {
        ...frameOf(world),
        frame: f,
        layers: [{ ...frameOf(world).layers[0], strokes: [view] }],
      };
    };
    const meter = createQualityMeter(world, {
      seconds: 3,
      shapeSeconds: 3,
      early: [0, 1],
      late: [2, 3],
    });
    meter.add(frameWith(0, [6, 6]));
    meter.add(frameWith(1, [6, 9])); // both triangles keep their sense
    meter.add(frameWith(2, [6, -3])); // the centre crosses the bottom edge: one flips
    const mesh = meter.result()[0].mesh!;
    expect(mesh.topologyChange).toBeNull();
    expect(mesh.flips).toBe(1);
    expect(mesh.firstFlip).toBe(2);
    expect(mesh.areaMin).toBeLessThan(0);
  });

  it('builds the test scenes the issue describes, from the editor defaults', () => {
    const flag = validated('flag', flagScene()).layers[0];
    const cloth = flag.strokes[0];
    expect(cloth.points).toHaveLength(4);
    expect(cloth).toMatchObject({
      closed: true,
      dynamic: true,
      texture: null,
      anchors: [POLE_RANGE],
    });
    expect(cloth.fill).toMatch(/^#/);
    // The anchored range is the pole side: its samples are the ones at x = FLAG.x.
    const view = frameOf(compile(validated('flag', flagScene()))).layers[0].strokes[0];
    for (let i = 0; i < view.count; i++) {
      expect(view.anchored[i] === 1, `sample ${i}`).toBe(Math.abs(view.xy[i * 2] - FLAG.x) < 1e-9);
    }
    expect(flag.brushes).toHaveLength(1);
    expect(flag.brushes[0].path[0][1]).toBe(FLAG.y + FLAG.height / 2);
    const textured = validated('textured', texturedFlagScene()).layers[0].strokes[0];
    expect(textured.texture).toMatchObject({ x: FLAG.x, y: FLAG.y, width: 300, height: 180 });
    expect(textured.texture!.image).toMatch(/^data:image\/png;base64,/);
    const water = validated('water', waterSplitScene()).layers[0];
    expect(water.strokes).toHaveLength(6);
    expect(water.strokes.every((s) => s.anchors.length === 1 && !s.closed)).toBe(true);
    expect(water.brushes).toHaveLength(2);
    expect(water.brushes[0].path[0]).toEqual(water.brushes[1].path[0]);
    // Left and right of the stream.
    expect(water.brushes[0].path.at(-1)![0]).toBeLessThan(600);
    expect(water.brushes[1].path.at(-1)![0]).toBeGreaterThan(680);
  });
});

/** A layer's failures of one target, as readable lines (an empty list passes). */
function misses(r: SceneQuality, miss: (l: LayerQuality) => string | null): string[] {
  return r.layers.flatMap((l) => {
    const m = miss(l);
    return m ? [`${l.id}: ${m}`] : [];
  });
}

const pct = (v: number) => `${(100 * v).toFixed(1)}%`;

type Target = 'life' | 'growth' | 'smooth' | 'shape' | 'crossing' | 'mesh';

/**
 * Targets not met yet (issue 11 stays open for them), by scene. Each is checked to be
 * still missed, so a fix that meets one fails here until it is taken off the list:
 * the list can only shrink, and says at every commit what is left.
 */
const OPEN: Record<string, Target[]> = {};

function expectMet(scene: string, target: Target, found: string[]): void {
  if (OPEN[scene]?.includes(target))
    expect(found, `${scene}: ${target} is met now: take it off OPEN`).not.toEqual([]);
  else expect(found).toEqual([]);
}

for (const { name, scene, cloth } of allQualityScenes()) {
  describe(`quality of ${name}`, () => {
    let r: SceneQuality;
    beforeAll(() => {
      r = measureScene(name, scene as Scene);
    }, 120_000);

    it(`lives: motion over s 20–30 is at least ${T.life * 100}% of that over s 2–5 (moving layers)`, () => {
      expectMet(
        name,
        'life',
        misses(r, (l) =>
          l.lifeRatio < T.life
            ? `ratio ${l.lifeRatio.toFixed(2)} (${l.lifeEarly.toFixed(3)} → ${l.lifeLate.toFixed(3)} px/frame)`
            : null,
        ),
      );
    });

    it('grows without bound nowhere: no stroke reaches its sample cap, coordinates stay near the canvas', () => {
      const reach = T.reach * Math.max(r.width, r.height);
      expectMet(
        name,
        'growth',
        misses(r, (l) =>
          l.capacityReached
            ? `a stroke reached its sample capacity (${l.samples0} → ${l.samplesMax} samples)`
            : !(l.maxAbs <= reach)
              ? `|xy| ${l.maxAbs} > ${reach}`
              : null,
        ),
      );
    });

    it(`is smooth: new kinks are at most ${pct(T.kinks)} of a layer's samples at every frame`, () => {
      expectMet(
        name,
        'smooth',
        misses(r, (l) =>
          l.kinksMax > T.kinks ? `${pct(l.kinksMax)} at frame ${l.kinksMaxFrame}` : null,
        ),
      );
    });

    if (!cloth) return;

    it(`holds its shape: area within ±15% and height within 80–135% of the drawn, every frame of 20 s`, () => {
      const shaped = r.layers.filter((l) => l.shape);
      expect(shaped.length).toBeGreaterThan(0);
      expectMet(
        name,
        'shape',
        misses(r, (l) => {
          const s = l.shape;
          if (!s) return null;
          const out = [];
          if (s.areaMin < T.area[0] || s.areaMax > T.area[1])
            out.push(`area ${pct(s.areaMin)}–${pct(s.areaMax)}`);
          if (s.heightMin < T.height[0] || s.heightMax > T.height[1])
            out.push(`height ${pct(s.heightMin)}–${pct(s.heightMax)}`);
          return out.length > 0 ? out.join(', ') : null;
        }),
      );
    });

    it('never crosses its own outline', () => {
      expectMet(
        name,
        'crossing',
        misses(r, (l) =>
          l.shape && l.shape.crossingFrames > 0
            ? `${l.shape.crossingFrames} frames, first ${l.shape.firstCrossing}`
            : null,
        ),
      );
    });

    it('keeps its mesh: no triangle flips, each within ½–2× of its rest area', () => {
      const meshed = r.layers.filter((l) => l.mesh);
      expect(meshed.length).toBeGreaterThan(0);
      expectMet(
        name,
        'mesh',
        misses(r, (l) => {
          const m = l.mesh;
          if (!m) return null;
          // Re-made triangles have no rest area: flips cannot be told (today's code).
          if (m.topologyChange !== null) return `re-triangulated at frame ${m.topologyChange}`;
          if (m.flips > 0) return `${m.flips} triangle flips, first at frame ${m.firstFlip}`;
          if (m.areaMin < T.triangleArea[0] || m.areaMax > T.triangleArea[1])
            return `triangle area ${m.areaMin.toFixed(2)}–${m.areaMax.toFixed(2)}× rest`;
          return null;
        }),
      );
    });
  });
}
