import { createCanvas, type Canvas } from '@napi-rs/canvas';
import { describe, expect, it } from 'vitest';
import type {
  BrushView,
  Frame,
  LayerView,
  ParticleKind,
  ParticleView,
  StrokeView,
} from '../src/core/index.ts';
import { draw, FORCE_COLORS, PARTICLE_COLORS, type DrawOptions } from '../src/render/index.ts';
import { compile, frameOf } from '../src/core/index.ts';
import { paintedFlagScene } from '../bench/rigidHold.ts';
import { FLAG } from '../bench/qualityScenes.ts';

// ---- hand-made frames -------------------------------------------------------

interface StrokeSpec {
  points: [number, number][];
  width?: number | number[];
  color?: string;
  opacity?: number;
  fill?: string | null;
  closed?: boolean;
  triangles?: number[] | null;
  texture?: { image: string; uv: [number, number][] } | null;
  anchored?: number[];
  rigid?: number[];
  /** Per sample [q·r, q·g, q·b, mix, opacity factor]. */
  tint?: number[][];
}

function makeStroke(spec: StrokeSpec, id = 's'): StrokeView {
  const count = spec.points.length;
  const width = new Float64Array(count);
  for (let i = 0; i < count; i++) {
    width[i] = Array.isArray(spec.width) ? spec.width[i] : (spec.width ?? 4);
  }
  return {
    id,
    layer: 'l1',
    dynamic: true,
    closed: spec.closed ?? false,
    count,
    xy: Float64Array.from(spec.points.flat()),
    width,
    anchored: Uint8Array.from(spec.anchored ?? new Array(count).fill(0)),
    rigid: Uint8Array.from(spec.rigid ?? new Array(count).fill(0)),
    color: spec.color ?? '#000000',
    opacity: spec.opacity ?? 1,
    fill: spec.fill ?? null,
    vertices: spec.triangles ? Float64Array.from(spec.points.flat()) : null,
    texture: spec.texture
      ? { image: spec.texture.image, uv: Float64Array.from(spec.texture.uv.flat()) }
      : null,
    triangles: spec.triangles ? Uint32Array.from(spec.triangles) : null,
    tint: spec.tint ? Float64Array.from(spec.tint.flat()) : null,
  };
}

/** Samples every `step` px along a polyline, like the core's 6 px resampling. */
function resample(points: [number, number][], step = 6): [number, number][] {
  const out: [number, number][] = [points[0]];
  for (let i = 1; i < points.length; i++) {
    const [x0, y0] = points[i - 1];
    const [x1, y1] = points[i];
    const n = Math.max(1, Math.round(Math.hypot(x1 - x0, y1 - y0) / step));
    for (let k = 1; k <= n; k++) out.push([x0 + ((x1 - x0) * k) / n, y0 + ((y1 - y0) * k) / n]);
  }
  return out;
}

function makeParticle(kind: ParticleKind, x: number, y: number, more: Partial<ParticleView> = {}) {
  return {
    brush: 'b',
    kind,
    particle: kind === 'custom' ? 'explosion' : kind,
    color: '#e040a0',
    x,
    y,
    dx: 0,
    dy: -1,
    size: 30,
    strength: 1,
    clockwise: true,
    ...more,
  } satisfies ParticleView;
}

function makeLayer(more: Partial<LayerView> = {}): LayerView {
  return {
    id: 'l1',
    name: 'Layer',
    visible: true,
    running: true,
    strokes: [],
    brushes: [],
    forces: [],
    particles: [],
    ...more,
  };
}

function makeFrame(layers: LayerView[], more: Partial<Frame> = {}): Frame {
  return {
    frame: 0,
    width: 200,
    height: 200,
    background: '#ffffff',
    layers,
    velocityAt: (_l, _x, _y, out) => {
      out.x = 0;
      out.y = 0;
    },
    ...more,
  };
}

// ---- pixels -----------------------------------------------------------------

type RGBA = [number, number, number, number];

function render(frame: Frame, options: DrawOptions<Canvas> = {}): Canvas {
  const scale = options.scale ?? 1;
  const canvas = createCanvas(frame.width * scale, frame.height * scale);
  draw(canvas.getContext('2d'), frame, options);
  return canvas;
}

function pixel(canvas: Canvas, x: number, y: number): RGBA {
  const d = canvas.getContext('2d').getImageData(Math.floor(x), Math.floor(y), 1, 1).data;
  return [d[0], d[1], d[2], d[3]];
}

function hex(color: string): [number, number, number] {
  const n = parseInt(color.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

function near(p: RGBA, rgb: [number, number, number], tolerance = 6): boolean {
  return (
    Math.abs(p[0] - rgb[0]) <= tolerance &&
    Math.abs(p[1] - rgb[1]) <= tolerance &&
    Math.abs(p[2] - rgb[2]) <= tolerance
  );
}

/** Pixels of the disc around (cx, cy) whose colour is near rgb. */
function countNear(
  canvas: Canvas,
  cx: number,
  cy: number,
  r: number,
  rgb: [number, number, number],
  tolerance = 40,
): number {
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  cx = Math.round(cx);
  cy = Math.round(cy);
  let n = 0;
  for (let y = Math.max(0, cy - r); y < Math.min(canvas.height, cy + r); y++) {
    for (let x = Math.max(0, cx - r); x < Math.min(canvas.width, cx + r); x++) {
      if ((x - cx) ** 2 + (y - cy) ** 2 > r * r) continue;
      const o = 4 * (y * canvas.width + x);
      if (near([data[o], data[o + 1], data[o + 2], data[o + 3]], rgb, tolerance)) n++;
    }
  }
  return n;
}

const WHITE: [number, number, number] = [255, 255, 255];
const RED: [number, number, number] = [255, 0, 0];

// ---- tests ------------------------------------------------------------------

describe('draw: background', () => {
  it('fills with the frame background, or leaves the canvas transparent', () => {
    const frame = makeFrame([], { background: '#336699' });
    expect(near(pixel(render(frame), 10, 10), hex('#336699'), 1)).toBe(true);
    expect(pixel(render(frame, { background: false }), 10, 10)[3]).toBe(0);
  });
});

describe('draw: stroke lines', () => {
  const line = resample([
    [20, 100],
    [180, 100],
  ]);

  it("puts the stroke's colour along its path and nowhere else", () => {
    const c = render(
      makeFrame([
        makeLayer({ strokes: [makeStroke({ points: line, width: 8, color: '#ff0000' })] }),
      ]),
    );
    for (let x = 20; x <= 180; x += 3) expect(near(pixel(c, x, 100), RED), `x=${x}`).toBe(true);
    // Round caps reach width/2 beyond the ends, no further.
    expect(near(pixel(c, 17, 100), RED)).toBe(true);
    expect(near(pixel(c, 13, 100), WHITE)).toBe(true);
    expect(near(pixel(c, 187, 100), WHITE)).toBe(true);
    // Half the width each side.
    expect(near(pixel(c, 100, 102), RED)).toBe(true);
    expect(near(pixel(c, 100, 106), WHITE)).toBe(true);
    expect(near(pixel(c, 100, 94), WHITE)).toBe(true);
    expect(countNear(c, 100, 40, 30, RED)).toBe(0);
  });

  it('follows a curved path as one smooth line (no gaps between samples)', () => {
    const wave: [number, number][] = [];
    for (let x = 20; x <= 180; x += 6) wave.push([x, 100 + 40 * Math.sin(x / 25)]);
    const c = render(
      makeFrame([
        makeLayer({ strokes: [makeStroke({ points: wave, width: 5, color: '#ff0000' })] }),
      ]),
    );
    // Midpoints between samples lie on the line too.
    for (let i = 0; i + 1 < wave.length; i++) {
      const mx = (wave[i][0] + wave[i + 1][0]) / 2;
      const my = (wave[i][1] + wave[i + 1][1]) / 2;
      expect(near(pixel(c, mx, my), RED, 60), `segment ${i}`).toBe(true);
    }
  });

  it('varies its width per sample (pen pressure)', () => {
    const widths = line.map((_, i) => 2 + (18 * i) / (line.length - 1));
    const c = render(
      makeFrame([
        makeLayer({ strokes: [makeStroke({ points: line, width: widths, color: '#ff0000' })] }),
      ]),
    );
    expect(near(pixel(c, 170, 107), RED)).toBe(true); // ≈19 px wide there
    expect(near(pixel(c, 30, 107), WHITE)).toBe(true); // ≈3 px wide there
  });

  it('blends a translucent stroke once, even where it overlaps itself', () => {
    // A loop that crosses itself, plus dense samples where discs and quads overlap.
    const loop = resample([
      [30, 150],
      [150, 50],
      [150, 150],
      [30, 50],
    ]);
    const c = render(
      makeFrame([
        makeLayer({
          strokes: [makeStroke({ points: loop, width: 12, color: '#ff0000', opacity: 0.5 })],
        }),
      ]),
    );
    const data = c.getContext('2d').getImageData(0, 0, 200, 200).data;
    let inked = 0;
    let darkest = 255;
    for (let o = 0; o < data.length; o += 4) {
      if (data[o + 1] < 250) {
        inked++;
        darkest = Math.min(darkest, data[o + 1]);
      }
    }
    expect(inked).toBeGreaterThan(1000);
    // Half-blended red over white is (255, 128, 128); an overlap would go to ≈64.
    expect(darkest).toBeGreaterThanOrEqual(124);
    expect(near(pixel(c, 90, 100), [255, 128, 128], 4)).toBe(true); // the crossing
    expect(near(pixel(c, 60, 125), [255, 128, 128], 4)).toBe(true);
  });
});

describe('draw: fills', () => {
  const tri: [number, number][] = [
    [40, 160],
    [160, 160],
    [100, 40],
  ];

  it('fills the triangles of a filled stroke', () => {
    const s = makeStroke({
      points: tri,
      closed: true,
      fill: '#0000ff',
      width: 2,
      triangles: [0, 1, 2],
    });
    const c = render(makeFrame([makeLayer({ strokes: [s] })]));
    expect(near(pixel(c, 100, 120), hex('#0000ff'))).toBe(true);
    expect(near(pixel(c, 100, 60), hex('#0000ff'))).toBe(true);
    expect(near(pixel(c, 30, 60), WHITE)).toBe(true);
    expect(near(pixel(c, 170, 60), WHITE)).toBe(true);
  });

  it('fills the outline polygon when there are no triangles, and nothing with showFill off', () => {
    const s = makeStroke({ points: tri, closed: true, fill: '#0000ff', width: 2 });
    const frame = makeFrame([makeLayer({ strokes: [s] })]);
    expect(near(pixel(render(frame), 100, 120), hex('#0000ff'))).toBe(true);
    expect(near(pixel(render(frame, { showFill: false }), 100, 120), WHITE)).toBe(true);
  });

  it('leaves no seam between adjacent triangles of mixed orientation', () => {
    const square: [number, number][] = [
      [40, 40],
      [160, 40],
      [160, 160],
      [40, 160],
    ];
    // 0,1,2 and 0,3,2 wind opposite ways.
    const s = makeStroke({
      points: square,
      closed: true,
      fill: '#0000ff',
      width: 0,
      triangles: [0, 1, 2, 0, 3, 2],
    });
    const c = render(makeFrame([makeLayer({ strokes: [s] })]));
    for (let t = 50; t <= 150; t += 7)
      expect(near(pixel(c, t, t), hex('#0000ff'), 2), `at ${t}`).toBe(true);
  });
});

describe('draw: textured meshes', () => {
  // A 4×4 image of four 2×2 blocks: red, green / blue, yellow.
  const texture = createCanvas(4, 4);
  const tctx = texture.getContext('2d');
  const blocks: [string, number, number][] = [
    ['#ff0000', 0, 0],
    ['#00ff00', 2, 0],
    ['#0000ff', 0, 2],
    ['#ffff00', 2, 2],
  ];
  for (const [color, x, y] of blocks) {
    tctx.fillStyle = color;
    tctx.fillRect(x, y, 2, 2);
  }
  const url = 'data:image/png;base64,test';
  const images = new Map([[url, texture]]);
  const uv: [number, number][] = [
    [0, 0],
    [1, 0],
    [1, 1],
    [0, 1],
  ];

  function meshStroke(points: [number, number][]): StrokeView {
    return makeStroke({
      points,
      closed: true,
      width: 0,
      triangles: [0, 1, 2, 0, 2, 3],
      texture: { image: url, uv },
    });
  }

  it('maps the texture onto the triangles through their uv', () => {
    const s = meshStroke([
      [40, 40],
      [160, 40],
      [160, 160],
      [40, 160],
    ]);
    const c = render(makeFrame([makeLayer({ strokes: [s] })]), { images });
    expect(near(pixel(c, 60, 60), RED, 10)).toBe(true);
    expect(near(pixel(c, 140, 60), [0, 255, 0], 10)).toBe(true);
    expect(near(pixel(c, 60, 140), [0, 0, 255], 10)).toBe(true);
    expect(near(pixel(c, 140, 140), [255, 255, 0], 10)).toBe(true);
    expect(near(pixel(c, 20, 20), WHITE)).toBe(true);
    // No seam along the shared diagonal: nothing of the white background shows.
    for (let t = 45; t <= 155; t += 5)
      expect(pixel(c, t, t)[2] < 250 || pixel(c, t, t)[0] < 250).toBe(true);
  });

  it('follows the samples when the mesh turns (texture travels with them)', () => {
    // The same square turned a quarter clockwise: corner 0 is now top right.
    const s = meshStroke([
      [160, 40],
      [160, 160],
      [40, 160],
      [40, 40],
    ]);
    const c = render(makeFrame([makeLayer({ strokes: [s] })]), { images });
    expect(near(pixel(c, 140, 60), RED, 10)).toBe(true);
    expect(near(pixel(c, 60, 140), [255, 255, 0], 10)).toBe(true);
  });

  it('skips a texture that has not been decoded', () => {
    const s = meshStroke([
      [40, 40],
      [160, 40],
      [160, 160],
      [40, 160],
    ]);
    const c = render(makeFrame([makeLayer({ strokes: [s] })]), { images: new Map() });
    expect(near(pixel(c, 60, 60), WHITE)).toBe(true);
  });
});

describe('draw: particle icons', () => {
  const particles = [
    makeParticle('wind', 50, 50),
    makeParticle('smoke', 150, 50),
    makeParticle('swirl', 50, 150),
    makeParticle('custom', 150, 150, { color: '#e040a0' }),
  ];
  const colors = [
    PARTICLE_COLORS.wind,
    PARTICLE_COLORS.smoke,
    PARTICLE_COLORS.swirl,
    '#e040a0',
  ].map(hex);
  const frame = makeFrame([makeLayer({ particles })]);

  it("draws each particle at its position in its kind's colour when shown", () => {
    const c = render(frame, { showParticles: true });
    particles.forEach((p, i) => {
      expect(countNear(c, p.x, p.y, 16, colors[i]), p.kind).toBeGreaterThan(10);
      // …and not in another kind's colour.
      for (let j = 0; j < colors.length; j++) {
        if (j !== i) expect(countNear(c, p.x, p.y, 16, colors[j], 20), `${p.kind} vs ${j}`).toBe(0);
      }
    });
  });

  it('draws no particles unless asked', () => {
    const c = render(frame);
    particles.forEach((p, i) => expect(countNear(c, p.x, p.y, 20, colors[i])).toBe(0));
  });

  it('sizes icons by particle size and fades them by strength', () => {
    const big = render(
      makeFrame([makeLayer({ particles: [makeParticle('custom', 100, 100, { size: 120 })] })]),
      { showParticles: true },
    );
    const small = render(
      makeFrame([makeLayer({ particles: [makeParticle('custom', 100, 100, { size: 30 })] })]),
      { showParticles: true },
    );
    // The ring of the big icon is at radius 60; the small one's is at 15.
    expect(countNear(big, 100, 100, 62, hex('#e040a0'), 30)).toBeGreaterThan(
      countNear(small, 100, 100, 62, hex('#e040a0'), 30),
    );
    const weak = render(
      makeFrame([makeLayer({ particles: [makeParticle('wind', 100, 100, { strength: 0.3 })] })]),
      { showParticles: true },
    );
    // The arrow's shaft passes through the particle: pale green when weak.
    const strong = pixel(
      render(makeFrame([makeLayer({ particles: [makeParticle('wind', 100, 100)] })]), {
        showParticles: true,
      }),
      100,
      100,
    );
    const faint = pixel(weak, 100, 100);
    expect(near(strong, hex(PARTICLE_COLORS.wind), 30)).toBe(true);
    expect(faint[0]).toBeGreaterThan(strong[0] + 60);
  });

  it('draws a swirl turning each way differently', () => {
    const cw = render(
      makeFrame([makeLayer({ particles: [makeParticle('swirl', 100, 100, { clockwise: true })] })]),
      { showParticles: true },
    );
    const ccw = render(
      makeFrame([
        makeLayer({ particles: [makeParticle('swirl', 100, 100, { clockwise: false })] }),
      ]),
      { showParticles: true },
    );
    const a = cw.getContext('2d').getImageData(0, 0, 200, 200).data;
    const b = ccw.getContext('2d').getImageData(0, 0, 200, 200).data;
    let differ = 0;
    for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i + 1] - b[i + 1]) > 60) differ++;
    expect(differ).toBeGreaterThan(20);
  });
});

describe('draw: velocity field', () => {
  // A layer whose particle pushes right within 50 px of (100, 100).
  const frame = makeFrame([makeLayer({ particles: [makeParticle('wind', 100, 100)] })], {
    velocityAt: (_l, x, y, out) => {
      const inside = Math.hypot(x - 100, y - 100) < 50;
      out.x = inside ? 50 : 0;
      out.y = 0;
    },
  });
  const dark: [number, number, number] = hex('#334155');

  it('draws arrows where the field is non-zero, only when shown', () => {
    const c = render(frame, { showField: true });
    expect(countNear(c, 100, 100, 45, dark, 60)).toBeGreaterThan(30);
    expect(countNear(c, 20, 20, 15, dark, 60)).toBe(0);
    expect(countNear(render(frame), 100, 100, 45, dark, 60)).toBe(0);
  });

  it('makes arrows longer for a stronger field, up to a cell', () => {
    const at = (speed: number) =>
      makeFrame([makeLayer({ particles: [makeParticle('wind', 100, 100)] })], {
        velocityAt: (_l, x, y, out) => {
          out.x = Math.hypot(x - 100, y - 100) < 50 ? speed : 0;
          out.y = 0;
        },
      });
    const ink = (speed: number, fieldScale?: number | null) =>
      countNear(render(at(speed), { showField: true, fieldScale }), 100, 100, 60, dark, 90);
    expect(ink(40)).toBeGreaterThan(ink(15) * 1.5);
    // Capped: far beyond the cap, more speed draws nothing more.
    expect(ink(1e4)).toBe(ink(1e5));
    // null fits the strongest arrow to a cell whatever the units.
    expect(ink(0.01, null)).toBe(ink(1e5));
  });
});

describe('draw: constraints and brushes', () => {
  it('marks anchored samples red and rigid samples green', () => {
    const points = resample([
      [20, 100],
      [180, 100],
    ]);
    const anchored = points.map((_, i) => (i < 3 ? 1 : 0));
    const rigid = points.map((_, i) => (i >= 12 && i < 16 ? 1 : 0));
    const s = makeStroke({ points, width: 1, color: '#000000', anchored, rigid });
    const frame = makeFrame([makeLayer({ strokes: [s] })]);
    const c = render(frame, { showConstraints: true });
    expect(countNear(c, points[1][0], 100, 4, hex('#dc2626'), 30)).toBeGreaterThan(3);
    expect(countNear(c, points[13][0], 100, 4, hex('#16a34a'), 30)).toBeGreaterThan(3);
    expect(countNear(c, points[8][0], 100, 4, hex('#dc2626'), 30)).toBe(0);
    expect(countNear(render(frame), points[1][0], 100, 4, hex('#dc2626'), 30)).toBe(0);
  });

  it('washes a mesh’s painted rigid region green, inside it as well as on its outline', () => {
    // The flag of bench/rigidHold.ts, its pole-side quarter painted rigid, as compiled.
    const frame = frameOf(compile(paintedFlagScene(true)));
    const plain = frameOf(compile(paintedFlagScene(false)));
    const inRegion: [number, number] = [FLAG.x + 30, FLAG.y + FLAG.height / 2];
    const free: [number, number] = [FLAG.x + 220, FLAG.y + FLAG.height / 2];
    const shown = render(frame, { showConstraints: true });
    const green = (c: Canvas, [x, y]: [number, number]) => pixel(c, x, y)[1];
    // The fill is red (#dc2626, green 38); the wash lifts the green channel.
    expect(green(render(frame), inRegion)).toBeLessThan(50);
    expect(green(shown, inRegion)).toBeGreaterThan(60);
    expect(green(shown, free)).toBeLessThan(50);
    // Nothing painted: no wash anywhere.
    expect(green(render(plain, { showConstraints: true }), inRegion)).toBeLessThan(50);
  });

  it('marks a lone constrained sample with a dot, and a run as one band', () => {
    const points = resample([
      [20, 100],
      [180, 100],
    ]);
    const anchored = points.map((_, i) => (i === 8 ? 1 : 0));
    const rigid = points.map((_, i) => (i >= 12 && i < 20 ? 1 : 0));
    const s = makeStroke({ points, width: 1, color: '#000000', anchored, rigid });
    const c = render(makeFrame([makeLayer({ strokes: [s] })]), { showConstraints: true });
    expect(countNear(c, points[8][0], 100, 3, hex('#dc2626'), 30)).toBeGreaterThan(3);
    expect(countNear(c, points[6][0], 100, 3, hex('#dc2626'), 30)).toBe(0);
    // Between two marked samples the band has no gap.
    const between = (points[15][0] + points[16][0]) / 2;
    expect(countNear(c, between, 100, 1, hex('#16a34a'), 30)).toBeGreaterThan(0);
  });

  it('draws static forces with the brushes: a gravity badge, an attractor with its reach', () => {
    const forces = [
      {
        id: 'g',
        kind: 'gravity' as const,
        strength: 10,
        dx: 0,
        dy: 1,
        path: new Float64Array(0),
        size: 80,
      },
      {
        id: 'a',
        kind: 'attractor' as const,
        strength: 10,
        dx: 0,
        dy: 1,
        path: Float64Array.from([120, 120]),
        size: 40,
      },
    ];
    const frame = makeFrame([makeLayer({ forces })]);
    const c = render(frame, { showBrushes: true });
    // Gravity's arrow runs down from its badge at (48, 48); the attractor's rim at r = 40.
    expect(countNear(c, 48, 70, 3, hex(FORCE_COLORS.gravity), 40)).toBeGreaterThan(2);
    expect(countNear(c, 160, 120, 2, hex(FORCE_COLORS.attractor), 60)).toBeGreaterThan(1);
    expect(countNear(render(frame), 48, 70, 3, hex(FORCE_COLORS.gravity), 40)).toBe(0);
  });

  it('draws brush paths in their particle colour with a handle at the start', () => {
    const brush: BrushView = {
      id: 'b1',
      particle: 'smoke',
      kind: 'smoke',
      color: '#000000',
      path: Float64Array.from([100, 180, 100, 20]),
      size: 10,
    };
    const frame = makeFrame([makeLayer({ brushes: [brush] })]);
    const c = render(frame, { showBrushes: true });
    const blue = hex(PARTICLE_COLORS.smoke);
    expect(near(pixel(c, 100, 100), blue, 10)).toBe(true);
    // The handle is wider than the line.
    expect(countNear(c, 100, 180, 6, blue, 10)).toBeGreaterThan(
      countNear(c, 100, 100, 6, blue, 10),
    );
    expect(countNear(render(frame), 100, 100, 6, blue, 40)).toBe(0);
    // The selected brush is drawn bolder.
    const selected = render(frame, { showBrushes: true, selectedBrush: 'b1' });
    expect(countNear(selected, 100, 100, 6, blue, 70)).toBeGreaterThan(
      countNear(c, 100, 100, 6, blue, 70),
    );
  });
});

describe('draw: layers and scale', () => {
  it('skips invisible layers', () => {
    const s = makeStroke({
      points: resample([
        [20, 100],
        [180, 100],
      ]),
      width: 8,
      color: '#ff0000',
    });
    const c = render(makeFrame([makeLayer({ strokes: [s], visible: false })]));
    expect(near(pixel(c, 100, 100), WHITE)).toBe(true);
  });

  it('maps scene px to scale× device px', () => {
    const s = makeStroke({
      points: resample([
        [20, 100],
        [180, 100],
      ]),
      width: 4,
      color: '#ff0000',
    });
    const c = render(makeFrame([makeLayer({ strokes: [s] })]), { scale: 2 });
    expect(c.width).toBe(400);
    expect(near(pixel(c, 200, 200), RED)).toBe(true);
    expect(near(pixel(c, 200, 203), RED)).toBe(true); // 8 device px wide
    expect(near(pixel(c, 200, 100), WHITE)).toBe(true);
  });
});

describe('draw: hairlines (the draft)', () => {
  const line = resample([
    [20, 100.5],
    [180, 100.5],
  ]);
  /** Pixels of column x touched by the red line (any coverage), within 20 px of y. */
  const inked = (c: Canvas, x: number, y0 = 100) => {
    let n = 0;
    for (let y = y0 - 20; y < y0 + 20; y++) if (pixel(c, x, y)[1] < 250) n++;
    return n;
  };

  it('draws a line no wider than the hairline width one device px wide, and wider ones at their width', () => {
    const frame = (width: number | number[]) =>
      makeFrame([makeLayer({ strokes: [makeStroke({ points: line, width, color: '#ff0000' })] })]);
    expect(inked(render(frame(4)), 100)).toBeGreaterThanOrEqual(4);
    const thin = render(frame(4), { hairline: 4 });
    expect(inked(thin, 100)).toBeLessThanOrEqual(2);
    expect(near(pixel(thin, 100, 100), RED, 60)).toBe(true);
    // At scale 2 the 4 px line is 8 device px: over a hairline of 4, drawn at its width.
    expect(inked(render(frame(4), { scale: 2, hairline: 4 }), 200, 200)).toBeGreaterThanOrEqual(8);
    // Pen pressure (widths 1–4) is left out of a hairline.
    const pressure = line.map((_, i) => 1 + (3 * i) / (line.length - 1));
    expect(inked(render(frame(pressure), { hairline: 4 }), 170)).toBeLessThanOrEqual(2);
    expect(inked(render(frame(pressure)), 170)).toBeGreaterThanOrEqual(4);
  });

  it('draws a line thinner than a device px at its own width, fainter', () => {
    const frame = makeFrame([
      makeLayer({ strokes: [makeStroke({ points: line, width: 0.4, color: '#ff0000' })] }),
    ]);
    const faint = pixel(render(frame, { hairline: 4 }), 100, 100);
    expect(faint[1]).toBeGreaterThan(60);
    expect(faint[1]).toBeLessThan(250);
  });
});

describe('offset (the editor’s pan)', () => {
  it('shifts everything by the offset in device px, particles included', () => {
    const stroke = makeStroke({
      points: resample([
        [20, 100],
        [180, 100],
      ]),
      color: '#ff0000',
      width: 6,
    });
    const frame = makeFrame([
      makeLayer({
        strokes: [stroke],
        particles: [makeParticle('wind', 100, 50, { size: 40, strength: 1 })],
      }),
    ]);
    const canvas = createCanvas(400, 400);
    draw(canvas.getContext('2d'), frame, { offset: { x: 100, y: 150 }, showParticles: true });
    expect(near(pixel(canvas, 200, 250), RED)).toBe(true); // the stroke's middle, moved
    expect(near(pixel(canvas, 100, 100), RED)).toBe(false);
    expect(near(pixel(canvas, 200, 200), WHITE, 40)).toBe(false); // the wind icon at (100, 50) + offset
    expect(pixel(canvas, 50, 50)[3]).toBe(0); // outside the scene's rectangle: untouched
  });
});
