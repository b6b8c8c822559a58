/**
 * Writes the bundled examples, each modelled on a figure of the paper, to
 * examples/*.json: `npx tsx scripts/write-examples.ts`. The shapes are computed
 * (curves, hair strands, the explosion particle's projected fields) so they are
 * easy to adjust; the JSON files are what ships and what tests read.
 */
import { writeFileSync } from 'node:fs';
import { createCanvas } from '@napi-rs/canvas';
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  loadScene,
  projectDivergenceFree,
  saveScene,
  formatSceneError,
  MATERIALS,
  type CustomParticle,
  type EnergyBrush,
  type Layer,
  type Point,
  type Scene,
  type Stroke,
} from '../src/core/index.ts';

type XY = [number, number];

/** A material recipe's settings, as the Material menu sets them (without its label). */
function recipe(name: keyof typeof MATERIALS): Partial<Layer> {
  const { label: _, ...settings } = MATERIALS[name];
  return { material: name, ...settings };
}
const r1 = (v: number) => Math.round(v * 10) / 10;

function polyline(n: number, f: (t: number) => XY): XY[] {
  return Array.from({ length: n + 1 }, (_, i) => f(i / n).map(r1) as XY);
}

function stroke(id: string, points: Point[], over: Partial<Stroke> = {}): Stroke {
  return { ...defaultStroke(id, points), ...over };
}

function brush(
  id: string,
  particle: string,
  path: XY[],
  over: Partial<EnergyBrush> = {},
): EnergyBrush {
  return { ...defaultBrush(id, path, particle), ...over };
}

function layer(id: string, name: string, over: Partial<Layer>): Layer {
  return { ...defaultLayer(id, name), ...over };
}

function scene(description: string, over: Partial<Scene>): Scene & { description: string } {
  return { ...emptyScene(), description, ...over };
}

/**
 * A custom particle key-frame "sketched" as a flow in one direction (local frame,
 * +y = the particle's travel) with a soft disk falloff, then made divergence-free
 * by the same projection the designer applies.
 */
function sketchedField(n: number, angleDeg: number, spread = 0): number[] {
  const a = (angleDeg * Math.PI) / 180;
  const field: number[] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const x = -1 + (2 * i) / (n - 1);
      const y = -1 + (2 * j) / (n - 1);
      const r = Math.hypot(x, y);
      const w = Math.max(0, 1 - r) ** 2 * 2;
      // Direction: the key-frame's angle from +y (travel), bent outward by `spread`.
      const b = a + spread * x;
      field.push(Math.sin(b) * w, Math.cos(b) * w);
    }
  }
  return Array.from(projectDivergenceFree(field, n), (v) => Math.round(v * 1e4) / 1e4);
}

/** The paper's explosion (Figure 16): three key-frames that emit in different directions, each briefly. */
const explosion: CustomParticle = {
  id: 'explosion',
  name: 'Explosion',
  color: '#e040a0',
  resolution: 16,
  keyframes: [
    { lifetime: 5, field: sketchedField(16, -60, 0.8) },
    { lifetime: 4, field: sketchedField(16, 70, 0.8) },
    { lifetime: 6, field: sketchedField(16, 0, 1.2) },
  ],
};

// Figure 13: a stroke anchored at both ends, a smoke brush from bottom to top, then swirl and wind.
const smoke = scene(
  'Figure 13: a stroke anchored at both ends rises and curls under smoke, swirl and wind brushes.',
  {
    width: 800,
    height: 600,
    seed: 13,
    layers: [
      layer('smoke', 'Smoke', {
        material: 'smoke',
        stretch: 1,
        rigidity: 0,
        strokes: [
          stroke(
            'filament',
            polyline(20, (t) => [180 + 440 * t, 420 + 10 * Math.sin(t * Math.PI * 3)]),
            {
              color: '#334155',
              width: 4,
              anchors: [
                [0, 0.03],
                [0.97, 1],
              ],
            },
          ),
        ],
        brushes: [
          brush(
            'rise',
            'smoke',
            [
              [400, 580],
              [395, 400],
              [405, 220],
              [400, 40],
            ],
            {
              interval: 16,
              speed: 2.5,
              strength: 0.25,
              size: 90,
              randomness: { interval: 0.1, speed: 0.1, strength: 0.1, size: 0.1 },
              fade: { strength: { in: 0.1, out: 0.3 } },
            },
          ),
          brush(
            'curl',
            'swirl',
            [
              [300, 480],
              [320, 300],
              [300, 120],
            ],
            { interval: 30, speed: 2, strength: 0.25, size: 70, clockwise: false },
          ),
          brush(
            'drift',
            'wind',
            [
              [150, 300],
              [650, 250],
            ],
            { interval: 24, speed: 3, strength: 0.12, size: 110 },
          ),
        ],
      }),
    ],
  },
);

/**
 * The breeze of a flag whose pole side is at x, from `top`, w × h: a gust along its
 * middle and two rows of swirls, turning opposite ways, along its top and bottom edges.
 * Brush ids get `prefix-` when a prefix is given.
 */
function flagBreeze(prefix: string, x: number, top: number, w: number, h: number): EnergyBrush[] {
  const id = (name: string) => (prefix ? `${prefix}-${name}` : name);
  return [
    brush(
      id('gust'),
      'wind',
      [
        [x - 80, top + h / 2],
        [x + w + 260, top + h / 2],
      ],
      {
        interval: 15,
        speed: 6,
        strength: 0.14,
        size: 130,
        randomness: { interval: 0.2, speed: 0, strength: 0.2, size: 0.1 },
        gust: 0.5,
      },
    ),
    brush(
      id('ripple'),
      'swirl',
      [
        [x - 20, top + 10],
        [x + w + 260, top + 10],
      ],
      { interval: 30, speed: 6, strength: 0.5, size: 70, clockwise: true },
    ),
    brush(
      id('ripple2'),
      'swirl',
      [
        [x - 20, top + h - 10],
        [x + w + 260, top + h - 10],
      ],
      { interval: 30, speed: 6, strength: 0.5, size: 70, clockwise: false },
    ),
  ];
}

// Figure 15: a flag anchored to its pole flaps in a gusting wind, waves running to its fly.
const flagTop = 140;
const flagH = 180;
const flagW = 300;
const poleX = 200;
const flag = scene(
  'Figure 15: a flag fixed to its pole flaps in a gusting wind; it folds, yet keeps its size.',
  {
    width: 800,
    height: 600,
    seed: 15,
    layers: [
      layer('pole', 'Pole', {
        strokes: [
          stroke(
            'pole',
            [
              [poleX - 4, flagTop - 20],
              [poleX - 4, 560],
            ],
            { dynamic: false, color: '#57534e', width: 8 },
          ),
        ],
      }),
      layer('flag', 'Flag', {
        // A mesh: its triangles keep their area and tethers its length while it folds.
        ...recipe('cloth'),
        strokes: [
          // Drawn from the top at the pole, along the top, down the fly end, back along the bottom, up the pole.
          stroke(
            'cloth',
            [
              [poleX, flagTop],
              [poleX + flagW, flagTop],
              [poleX + flagW, flagTop + flagH],
              [poleX, flagTop + flagH],
            ],
            {
              closed: true,
              fill: '#dc2626',
              color: '#7f1d1d',
              width: 2,
              anchors: [
                [0, 0.01],
                [0.76, 1],
              ],
            },
          ),
        ],
        brushes: flagBreeze('', poleX, flagTop, flagW, flagH),
      }),
    ],
  },
);

// Figure 7 / 24: falling water split in the middle by two brushes that part left and right.
const strands: Stroke[] = [];
for (let k = 0; k < 7; k++) {
  const x = 370 + k * 10;
  strands.push(
    stroke(
      `water${k}`,
      polyline(12, (t) => [x, 60 + 380 * t]),
      {
        color: k % 2 ? '#0284c7' : '#38bdf8',
        width: 3,
        anchors: [[0, 0.04]],
      },
    ),
  );
}
const water = scene(
  'Figure 7: a falling stream of water, split in the middle by brushes that part left and right.',
  {
    width: 800,
    height: 600,
    seed: 7,
    layers: [
      layer('water', 'Water', {
        ...recipe('water'),
        strokes: strands,
        brushes: [
          brush(
            'fall',
            'wind',
            [
              [400, 40],
              [400, 300],
            ],
            { interval: 10, speed: 4, strength: 0.15, size: 80, gust: 0.5 },
          ),
          brush(
            'left',
            'wind',
            [
              [400, 260],
              [360, 380],
              [230, 520],
            ],
            {
              interval: 12,
              speed: 4,
              strength: 0.18,
              size: 60,
              randomness: { interval: 0.2, speed: 0.1, strength: 0.2, size: 0.2 },
              gust: 0.5,
            },
          ),
          brush(
            'right',
            'wind',
            [
              [400, 260],
              [440, 380],
              [570, 520],
            ],
            {
              interval: 12,
              speed: 4,
              strength: 0.18,
              size: 60,
              randomness: { interval: 0.2, speed: 0.1, strength: 0.2, size: 0.2 },
              gust: 0.5,
            },
          ),
          brush(
            'ripple',
            'swirl',
            [
              [400, 120],
              [400, 420],
            ],
            { interval: 36, speed: 3, strength: 0.15, size: 40, clockwise: true },
          ),
        ],
      }),
    ],
  },
);

// Figures 16–17: a red filled stroke anchored at its base; wind and explosion brushes.
const fireOutline = (cx: number, base: number, w: number, h: number): XY[] =>
  polyline(24, (t) => {
    // Start at the base's left corner, go up and over the flame's tip, back down to the base.
    const a = Math.PI * t;
    return [cx - Math.cos(a) * w * (1 - 0.3 * Math.sin(a)), base - Math.sin(a) ** 1.5 * h];
  });
/** Anchors for a closed outline whose last edge (closing back to the start) is its base. */
function baseAnchors(outline: XY[]): [number, number][] {
  let curve = 0;
  for (let i = 1; i < outline.length; i++) {
    curve += Math.hypot(outline[i][0] - outline[i - 1][0], outline[i][1] - outline[i - 1][1]);
  }
  const a = outline[0];
  const b = outline[outline.length - 1];
  const total = curve + Math.hypot(a[0] - b[0], a[1] - b[1]);
  const corner = curve / total;
  return [
    [0, 0.02],
    [Math.floor((corner - 0.02) * 1000) / 1000, 1],
  ];
}

const fire = scene(
  'Figures 16–17: a red filled stroke flickers under wind and the custom explosion particle; the updraft turns it yellow, then orange, then dark as it rises (colour change, beyond the paper).',
  {
    width: 800,
    height: 600,
    seed: 16,
    particles: [explosion],
    layers: [
      layer('fire', 'Fire', {
        // More stretch than the recipe's: the bursts would tear the outline apart.
        ...recipe('fire'),
        stretch: 8,
        strokes: [
          stroke('flame', fireOutline(400, 480, 110, 220), {
            closed: true,
            fill: '#ef4444',
            color: '#b91c1c',
            width: 2,
            anchors: baseAnchors(fireOutline(400, 480, 110, 220)),
          }),
          stroke('core', fireOutline(400, 480, 55, 120), {
            closed: true,
            fill: '#fbbf24',
            color: '#f59e0b',
            width: 1.5,
            anchors: baseAnchors(fireOutline(400, 480, 55, 120)),
          }),
        ],
        brushes: [
          brush(
            'updraft',
            'wind',
            [
              [400, 520],
              [400, 120],
            ],
            {
              interval: 10,
              speed: 3,
              strength: 0.05,
              size: 120,
              // Colour change (beyond the paper): yellow low, orange, dark as it rises.
              tint: {
                stops: [
                  { at: 0, color: '#ffd23f', opacity: 1 },
                  { at: 0.45, color: '#f97316', opacity: 1 },
                  { at: 1, color: '#7c2d12', opacity: 0.9 },
                ],
                amount: 0.1,
                recovery: 0.03,
              },
            },
          ),
          brush(
            'curl-left',
            'swirl',
            [
              [330, 500],
              [360, 150],
            ],
            {
              interval: 26,
              speed: 3,
              strength: 0.5,
              size: 60,
              clockwise: false,
              randomness: { interval: 0.3, speed: 0.2, strength: 0.3, size: 0.2 },
            },
          ),
          brush(
            'curl-right',
            'swirl',
            [
              [470, 500],
              [440, 150],
            ],
            {
              interval: 30,
              speed: 3,
              strength: 0.5,
              size: 60,
              clockwise: true,
              randomness: { interval: 0.3, speed: 0.2, strength: 0.3, size: 0.2 },
            },
          ),
          brush(
            'burst',
            'explosion',
            [
              [400, 470],
              [400, 200],
            ],
            {
              interval: 28,
              speed: 4,
              strength: 1.6,
              size: 70,
              fade: { strength: { in: 0, out: 0.5 } },
              randomness: { interval: 0.5, speed: 0.3, strength: 0.4, size: 0.3 },
            },
          ),
          brush(
            'lick-left',
            'explosion',
            [
              [350, 420],
              [320, 250],
            ],
            {
              interval: 21,
              speed: 3,
              strength: 1.6,
              size: 35,
              fade: { strength: { in: 0, out: 0.5 } },
              randomness: { interval: 0.5, speed: 0.3, strength: 0.4, size: 0.3 },
            },
          ),
          brush(
            'lick-right',
            'explosion',
            [
              [450, 420],
              [480, 260],
            ],
            {
              interval: 25,
              speed: 3,
              strength: 1.6,
              size: 35,
              fade: { strength: { in: 0, out: 0.5 } },
              randomness: { interval: 0.5, speed: 0.3, strength: 0.4, size: 0.3 },
            },
          ),
        ],
      }),
    ],
  },
);

// Figure 1: hair strands in layers, each layer with its own brushes.
function hairStrands(
  prefix: string,
  n: number,
  x0: number,
  x1: number,
  color: string,
  seed: number,
): Stroke[] {
  let s = seed;
  const rnd = () => (s = (s * 16807) % 2147483647) / 2147483647;
  return Array.from({ length: n }, (_, k) => {
    const x = x0 + ((x1 - x0) * k) / (n - 1);
    const len = 260 + rnd() * 120;
    const bend = (rnd() - 0.5) * 60;
    return stroke(
      `${prefix}${k}`,
      polyline(14, (t) => [x + bend * t * t + 30 * Math.sin(t * 3 + k), 140 + len * t]),
      {
        color,
        width: 2.5 + rnd() * 1.5,
        anchors: [[0, 0.05]],
        rigid: k % 3 === 0 ? [[0.8, 1]] : [],
      },
    );
  });
}
const hair = scene(
  'Figure 1: hair strands in two layers, blown by wind and swirls that act on their own layer only.',
  {
    width: 800,
    height: 600,
    seed: 1,
    layers: [
      layer('back', 'Back hair', {
        ...recipe('strand'),
        strokes: hairStrands('back', 10, 260, 540, '#78350f', 3),
        brushes: [
          brush(
            'breeze',
            'wind',
            [
              [200, 340],
              [700, 400],
            ],
            {
              interval: 18,
              speed: 3,
              strength: 0.05,
              size: 150,
              randomness: { interval: 0.3, speed: 0.1, strength: 0.3, size: 0.1 },
              gust: 0.5,
            },
          ),
        ],
      }),
      layer('front', 'Front hair', {
        ...recipe('strand'),
        strokes: hairStrands('front', 8, 290, 510, '#b45309', 11),
        brushes: [
          brush(
            'sway',
            'wind',
            [
              [660, 360],
              [140, 460],
            ],
            {
              interval: 20,
              speed: 3,
              strength: 0.05,
              size: 150,
              randomness: { interval: 0.3, speed: 0.1, strength: 0.3, size: 0.1 },
              gust: 0.6,
            },
          ),
          brush(
            'twirl',
            'swirl',
            [
              [300, 520],
              [420, 380],
              [560, 520],
            ],
            { interval: 30, speed: 2, strength: 0.08, size: 110, clockwise: true, gust: 0.5 },
          ),
        ],
      }),
    ],
  },
);

// Figure 18: a torch carried along a motion path; the flame trails behind it.
const torchMotion: [number, number, number][] = [];
for (let f = 0; f <= 480; f += 10) {
  const t = (f / 480) * Math.PI * 2;
  torchMotion.push([f, r1(Math.sin(t) * 160), r1(-Math.abs(Math.sin(t)) * 30)]);
}
const torch = scene('Figure 18: a torch moved by a motion script; its flame trails behind it.', {
  width: 800,
  height: 600,
  seed: 18,
  layers: [
    layer('torch', 'Torch', {
      material: 'fire',
      stretch: 6,
      rigidity: 0,
      motion: { points: torchMotion, speed: 1 },
      strokes: [
        stroke(
          'handle',
          [
            [400, 380],
            [392, 560],
          ],
          { dynamic: false, color: '#78350f', width: 14 },
        ),
        stroke('flame', fireOutline(400, 380, 45, 150), {
          closed: true,
          fill: '#f97316',
          color: '#c2410c',
          width: 2,
          anchors: baseAnchors(fireOutline(400, 380, 45, 150)),
        }),
      ],
      brushes: [
        brush(
          'updraft',
          'smoke',
          [
            [400, 400],
            [400, 180],
          ],
          {
            interval: 8,
            speed: 3,
            strength: 0.3,
            size: 70,
            randomness: { interval: 0.3, speed: 0.2, strength: 0.3, size: 0.2 },
          },
        ),
      ],
    }),
  ],
});

// Beyond the paper (static forces): a banner hung from a rod hangs under gravity and
// billows in gusts of wind; cords hung from the rod's ends sway and curl.
const bannerTop = 130;
const bannerL = 260;
const bannerR = 540;
const bannerB = 380;
const banner = scene(
  'Static forces: a banner hangs from its rod under gravity and billows in gusts; cords hang and swirl.',
  {
    width: 800,
    height: 600,
    seed: 21,
    layers: [
      layer('rod', 'Rod', {
        strokes: [
          stroke(
            'rod',
            [
              [bannerL - 30, bannerTop - 6],
              [bannerR + 30, bannerTop - 6],
            ],
            { dynamic: false, color: '#44403c', width: 7 },
          ),
        ],
      }),
      layer('banner', 'Banner', {
        ...recipe('cloth'),
        strokes: [
          // From the rod's left end along the top, down the right side, back along the bottom, up.
          stroke(
            'cloth',
            [
              [bannerL, bannerTop],
              [bannerR, bannerTop],
              [bannerR, bannerB],
              [bannerL, bannerB],
            ],
            { closed: true, fill: '#2563eb', color: '#1e3a8a', width: 2, anchors: [[0, 0.26]] },
          ),
          // Cords hung from the rod's ends.
          ...[bannerL - 22, bannerR + 22].map((x, i) =>
            stroke(
              `cord${i + 1}`,
              polyline(12, (t) => [x, bannerTop - 2 + 240 * t]),
              {
                color: '#b45309',
                width: 3,
                anchors: [[0, 0.04]],
              },
            ),
          ),
        ],
        brushes: [
          brush(
            'gust',
            'wind',
            [
              [120, 300],
              [760, 290],
            ],
            {
              interval: 54,
              speed: 5,
              strength: 0.07,
              size: 150,
              randomness: { interval: 0.3, speed: 0.2, strength: 0.3, size: 0.1 },
              gust: 0.6,
            },
          ),
          brush(
            'curl',
            'swirl',
            [
              [120, 330],
              [720, 330],
            ],
            { interval: 36, speed: 4, strength: 0.2, size: 60, clockwise: false },
          ),
        ],
        forces: [
          { id: 'gravity', kind: 'gravity', strength: 15, direction: [0, 1], path: [], size: 80 },
        ],
      }),
    ],
  },
);

/**
 * A cloth's picture, drawn here so the repository carries no binary: teal and cream
 * stripes with an orange corner of cream dots, sharp-edged, so any sliding or smearing
 * of the texture shows at once. Geometry only (no text: fonts differ between machines).
 */
function clothTexture(w: number, h: number): string {
  const canvas = createCanvas(w, h);
  const ctx = canvas.getContext('2d');
  const stripe = h / 7;
  for (let k = 0; k < 7; k++) {
    ctx.fillStyle = k % 2 ? '#fef3c7' : '#0f766e';
    ctx.fillRect(0, k * stripe, w, stripe + 1);
  }
  const cw = Math.round(w * 0.42);
  const ch = Math.round(stripe * 4);
  ctx.fillStyle = '#ea580c';
  ctx.fillRect(0, 0, cw, ch);
  ctx.fillStyle = '#fef3c7';
  for (let r = 0; r < 4; r++)
    for (let c = 0; c < 5; c++) {
      ctx.beginPath();
      ctx.arc(((c + 0.5 + (r % 2) * 0.25) * cw) / 5.3, ((r + 0.5) * ch) / 4, 4, 0, 2 * Math.PI);
      ctx.fill();
    }
  return `data:image/png;base64,${canvas.toBuffer('image/png').toString('base64')}`;
}

/**
 * A textured cloth on its pole: the lassoed picture is the stroke's texture, the
 * outline drawn around it, anchored along the pole; wind along it and two rows of
 * swirls make it wave. Returns the pole's and the cloth's layers.
 */
function texturedFlag(id: string, x: number, top: number, w: number, h: number): Layer[] {
  return [
    layer(`${id}-pole`, 'Pole', {
      strokes: [
        stroke(
          `${id}-pole`,
          [
            [x - 4, top - 20],
            [x - 4, top + h + 240],
          ],
          { dynamic: false, color: '#57534e', width: 8 },
        ),
      ],
    }),
    layer(id, 'Cloth', {
      ...recipe('cloth'),
      strokes: [
        stroke(
          id,
          [
            [x, top],
            [x + w, top],
            [x + w, top + h],
            [x, top + h],
          ],
          {
            closed: true,
            color: '#134e4a',
            width: 1.5,
            texture: { image: clothTexture(w, h), x, y: top, width: w, height: h },
            anchors: [
              [0, 0.01],
              [0.76, 1],
            ],
          },
        ),
      ],
      brushes: flagBreeze(id, x, top, w, h),
    }),
  ];
}

// Figure 24's cloth: a textured flag whose picture stays pinned to it while it waves.
const cloth = scene(
  'Figure 24 (the cloth): a textured flag on its pole; the picture stays on the cloth as it waves.',
  { width: 800, height: 600, seed: 24, layers: texturedFlag('cloth', 200, 140, 300, 180) },
);

// Figure 24, the exercise task: a falling stream split in the middle, beside a textured cloth.
const exerciseStrands: Stroke[] = [];
for (let k = 0; k < 6; k++) {
  const x = 175 + k * 10;
  exerciseStrands.push(
    stroke(
      `water${k}`,
      polyline(12, (t) => [x, 70 + 400 * t]),
      { color: k % 2 ? '#0284c7' : '#38bdf8', width: 3, anchors: [[0, 0.04]] },
    ),
  );
}
const split = (id: string, side: number) =>
  brush(
    id,
    'wind',
    [
      [200, 270],
      [200 + 40 * side, 390],
      [200 + 150 * side, 530],
    ],
    { interval: 12, speed: 4, strength: 0.3, size: 70, gust: 0.5 },
  );
const exercise = scene(
  'Figure 24, the exercise task: water split in the middle, and a cloth made from a given texture.',
  {
    width: 960,
    height: 600,
    seed: 2424,
    layers: [
      layer('water', 'Water', {
        ...recipe('water'),
        strokes: exerciseStrands,
        brushes: [
          brush(
            'fall',
            'wind',
            [
              [200, 50],
              [200, 300],
            ],
            { interval: 10, speed: 4, strength: 0.15, size: 80, gust: 0.5 },
          ),
          split('left', -1),
          split('right', 1),
        ],
      }),
      ...texturedFlag('cloth', 520, 150, 260, 160),
    ],
  },
);

// Beyond the paper (rigid bodies): leaves carried by a stream keep their shape while
// the current pushes and turns them; a lantern pinned at its hook swings in a breeze.
/** A leaf: two arcs meeting at pointed tips, `l` long and `w` wide, about (cx, cy), turned by `deg`. */
function leafOutline(cx: number, cy: number, l: number, w: number, deg: number): XY[] {
  const a = (deg * Math.PI) / 180;
  const pts: XY[] = [];
  const n = 10;
  for (let k = 0; k < 2 * n; k++) {
    // Along the top arc from tip to tip, then back along the bottom one.
    const t = k < n ? k / n : 2 - k / n;
    const x = (t - 0.5) * l;
    const y = (k < n ? -1 : 1) * (w / 2) * (1 - (2 * t - 1) ** 2);
    pts.push([
      r1(cx + x * Math.cos(a) - y * Math.sin(a)),
      r1(cy + x * Math.sin(a) + y * Math.cos(a)),
    ]);
  }
  return pts;
}
const streamLines: Stroke[] = [];
for (let k = 0; k < 7; k++) {
  const y0 = 230 + k * 34;
  streamLines.push(
    stroke(
      `stream${k}`,
      polyline(16, (t) => [30 + 740 * t, y0 + 5 * Math.sin(2 * Math.PI * (3 * t + k * 0.15))]),
      { color: k % 2 ? '#0284c7' : '#38bdf8', width: 3, anchors: [[0, 0.04]] },
    ),
  );
}
const leafDoc = (id: string, xy: XY[], fill: string, color: string) =>
  stroke(id, xy, { closed: true, fill, color, width: 2, rigidBody: true });
const current = (id: string, y: number, interval: number) =>
  brush(
    id,
    'wind',
    [
      [0, y],
      [800, y + 10],
    ],
    {
      interval,
      speed: 4,
      strength: 0.16,
      size: 80,
      randomness: { interval: 0.2, speed: 0.1, strength: 0.2, size: 0.2 },
      gust: 0.5,
    },
  );
const leafScene = scene(
  'Beyond the paper: leaves carried by a gusting stream keep their shape as the current pushes and turns them; a lantern pinned at its hook swings in the breeze (rigid bodies).',
  {
    width: 800,
    height: 500,
    seed: 23,
    layers: [
      layer('stream', 'Stream', {
        ...recipe('water'),
        strokes: [
          ...streamLines,
          leafDoc('leaf1', leafOutline(190, 262, 56, 22, -15), '#84cc16', '#3f6212'),
          leafDoc('leaf2', leafOutline(420, 330, 50, 20, 20), '#f97316', '#9a3412'),
          leafDoc('leaf3', leafOutline(540, 400, 46, 18, -35), '#facc15', '#a16207'),
        ],
        brushes: [
          current('upper', 265, 10),
          current('lower', 380, 12),
          brush(
            'eddy',
            'swirl',
            [
              [0, 320],
              [800, 330],
            ],
            { interval: 30, speed: 3, strength: 0.2, size: 45, clockwise: true },
          ),
          brush(
            'backeddy',
            'swirl',
            [
              [0, 420],
              [800, 410],
            ],
            { interval: 40, speed: 3, strength: 0.2, size: 45, clockwise: false },
          ),
        ],
      }),
      layer('lantern', 'Lantern', {
        elasticity: 0.01,
        swing: 0.9,
        strokes: [
          stroke(
            'branch',
            [
              [520, 28],
              [620, 40],
              [700, 38],
              [790, 52],
            ],
            { dynamic: false, color: '#57534e', width: 7 },
          ),
          stroke(
            'string',
            [
              [660, 40],
              [660, 80],
            ],
            { dynamic: false, color: '#44403c', width: 1.5 },
          ),
          stroke(
            'lamp',
            [
              [660, 80],
              [684, 96],
              [690, 130],
              [676, 156],
              [644, 156],
              [630, 130],
              [636, 96],
            ],
            {
              closed: true,
              fill: '#ef4444',
              color: '#7f1d1d',
              width: 2,
              anchors: [[0, 0]],
              rigidBody: true,
            },
          ),
        ],
        brushes: [
          brush(
            'breeze',
            'wind',
            [
              [480, 125],
              [800, 120],
            ],
            { interval: 20, speed: 3, strength: 0.12, size: 50, gust: 0.8 },
          ),
        ],
      }),
    ],
  },
);

const examples = {
  smoke,
  flag,
  water,
  fire,
  hair,
  torch,
  banner,
  cloth,
  exercise,
  leaf: leafScene,
};
for (const [name, doc] of Object.entries(examples)) {
  const check = loadScene(doc);
  if (!check.ok) {
    console.error(`${name}: ${check.errors.map(formatSceneError).join('\n')}`);
    process.exit(1);
  }
  writeFileSync(`examples/${name}.json`, saveScene(check.scene));
  console.log(`examples/${name}.json`);
}
