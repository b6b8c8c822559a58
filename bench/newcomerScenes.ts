/**
 * Issue 22's default-made scenes: what a newcomer makes with the editor's defaults
 * and one Material recipe, touching no slider: the README's walk-throughs. Built in
 * code from the same defaults the editor uses (src/core/format/sceneDefaults.ts for layers
 * and strokes, the Energy toolbar's new-brush settings for brushes, MATERIALS for the
 * recipe), so they change when the defaults do.
 *
 * - flag: a filled 300×180 rectangle anchored along its pole side, `Cloth`, one `Wind`
 *   brush along it from before the pole to past its fly end;
 * - hair: eight gently wavy strands anchored at their roots, `Strand`, one `Wind`
 *   brush across them;
 * - water: five lines falling from anchored tops, `Water`, one `Wind` brush down the
 *   stream;
 * - smoke: a gently wavy line anchored at both ends, `Smoke`, one `Smoke` brush from
 *   below it to well above it (the README's first animation);
 * - fire: a red filled flame anchored along its base, `Fire`, one `Wind` brush up
 *   through it.
 */
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  MATERIALS,
  type EnergyBrush,
  type Layer,
  type MaterialName,
  type Point,
  type Scene,
  type Stroke,
} from '../src/core/index.ts';
import { newBrushSettings } from '../src/editor/state/brushDefaults.ts';

/** A layer as the editor makes it, set to a material by the Material menu. */
function layerOf(material: MaterialName): Layer {
  return { ...defaultLayer('l1', 'Layer 1'), ...MATERIALS[material], material };
}

/** A brush as the Energy brush tool makes it with no slider touched. */
function brushOf(id: string, particle: string, path: [number, number][]): EnergyBrush {
  return { ...defaultBrush(id, path, particle), ...newBrushSettings() };
}

function sceneOf(layer: Layer): Scene {
  return { ...emptyScene(), layers: [layer] };
}

/** Points along a line from a to b with a sideways wave of `amp` px, `waves` periods. */
function wavy(a: Point, b: Point, amp: number, waves: number, n = 12): Point[] {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len = Math.hypot(dx, dy);
  const nx = -dy / len;
  const ny = dx / len;
  return Array.from({ length: n + 1 }, (_, i): Point => {
    const t = i / n;
    const w = amp * Math.sin(2 * Math.PI * waves * t);
    return [a[0] + dx * t + nx * w, a[1] + dy * t + ny * w];
  });
}

export function newcomerFlag(): Scene {
  const layer = layerOf('cloth');
  const cloth: Stroke = defaultStroke('cloth', [
    [400, 220],
    [400, 400],
    [700, 400],
    [700, 220],
  ]);
  cloth.closed = true;
  cloth.fill = '#dc2626';
  // The pole side, the outline's first side (180 of its 960 px), as the Anchor brush
  // paints it: with 15 px of the top and bottom edges by the pole's ends.
  cloth.anchors = [
    [0, 195 / 960],
    [945 / 960, 1],
  ];
  layer.strokes = [cloth];
  layer.brushes = [
    brushOf('wind', 'wind', [
      [340, 310],
      [960, 310],
    ]),
  ];
  return sceneOf(layer);
}

export function newcomerHair(): Scene {
  const layer = layerOf('strand');
  for (let i = 0; i < 8; i++) {
    const x = 520 + i * 30;
    const s = defaultStroke(`hair${i}`, wavy([x, 160], [x - 20 + (i % 3) * 10, 460], 8, 1.5));
    s.color = '#7c2d12';
    s.anchors = [[0, 0.05]];
    layer.strokes.push(s);
  }
  layer.brushes = [
    brushOf('wind', 'wind', [
      [420, 330],
      [980, 330],
    ]),
  ];
  return sceneOf(layer);
}

export function newcomerWater(): Scene {
  const layer = layerOf('water');
  for (let i = 0; i < 5; i++) {
    const x = 610 + i * 14;
    const s = defaultStroke(`water${i}`, wavy([x, 100], [x, 520], 2, 2));
    s.color = '#1d4ed8';
    s.anchors = [[0, 0.05]];
    layer.strokes.push(s);
  }
  layer.brushes = [
    brushOf('wind', 'wind', [
      [640, 120],
      [640, 640],
    ]),
  ];
  return sceneOf(layer);
}

export function newcomerSmoke(): Scene {
  const layer = layerOf('smoke');
  const line = defaultStroke('line', wavy([440, 420], [840, 420], 10, 1.5));
  line.anchors = [
    [0, 0.05],
    [0.95, 1],
  ];
  layer.strokes = [line];
  layer.brushes = [
    brushOf('smoke', 'smoke', [
      [640, 560],
      [640, 80],
    ]),
  ];
  return sceneOf(layer);
}

export function newcomerFire(): Scene {
  const layer = layerOf('fire');
  // Drawn as a hand draws a flame: curved sides and a round tip, not a corner.
  const flame = defaultStroke('flame', [
    [600, 520],
    [584, 480],
    [583, 440],
    [594, 400],
    [609, 366],
    [620, 346],
    [628, 336],
    [636, 333],
    [643, 338],
    [650, 356],
    [662, 396],
    [682, 440],
    [690, 480],
    [680, 520],
  ]);
  flame.closed = true;
  flame.fill = '#dc2626';
  flame.color = '#b91c1c';
  // The base (the closing side from the last point back to the first) and the foot
  // of the right side, so the corner between them is held with its neighbours.
  flame.anchors = [[0.82, 1]];
  layer.strokes = [flame];
  layer.brushes = [
    brushOf('wind', 'wind', [
      [640, 580],
      [640, 200],
    ]),
  ];
  return sceneOf(layer);
}

/** The default-made scenes, by name, built fresh on each call. */
export function newcomerScenes(): { name: string; scene: Scene }[] {
  return [
    { name: 'newcomer flag', scene: newcomerFlag() },
    { name: 'newcomer hair', scene: newcomerHair() },
    { name: 'newcomer water', scene: newcomerWater() },
    { name: 'newcomer smoke', scene: newcomerSmoke() },
    { name: 'newcomer fire', scene: newcomerFire() },
  ];
}
