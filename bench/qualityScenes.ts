/**
 * The test scenes of issue 11 ("Shapes that hold and motion that lives"), built in
 * code from the editor's defaults (src/core/format/sceneDefaults.ts) so they change when
 * the defaults do: what an artist gets who draws them with the editor's tools.
 *
 * (a) flag: a filled 300×180 rectangle anchored along its pole side, one default
 *     wind brush across its middle, the cloth material.
 * (b) textured flag: the same, with a checkerboard-and-word texture placed over it.
 * (c) water split: six lines anchored at the top (a falling stream) and two default
 *     wind brushes from one point, splitting it left and right.
 */
import { createCanvas } from '@napi-rs/canvas';
import {
  defaultBrush,
  defaultLayer,
  defaultStroke,
  emptyScene,
  MATERIALS,
  type Layer,
  type Scene,
  type Texture,
} from '../src/core/index.ts';

/**
 * What a material sets on a layer. Spread over the layer, so fields this branch's
 * Layer does not know yet (elasticity) ride along as extra fields.
 */
export type MaterialSettings = Pick<Layer, 'stretch' | 'rigidity'> & {
  elasticity?: number;
  flutter?: number;
};

/** The cloth material, as the Energy bar's Material choice sets it. */
export const CLOTH: MaterialSettings = MATERIALS.cloth;

/** The flag's place on the default 1280×720 canvas: its pole corner (top left) and size. */
export const FLAG = { x: 400, y: 220, width: 300, height: 180 } as const;

/** The flag's outline from the top of the pole, down the pole first. */
function flagPoints(): [number, number][] {
  const { x, y, width: w, height: h } = FLAG;
  return [
    [x, y],
    [x, y + h],
    [x + w, y + h],
    [x + w, y],
  ];
}

/** The pole side as an arc-length range of the outline: its first side. */
export const POLE_RANGE: [number, number] = [0, FLAG.height / (2 * (FLAG.width + FLAG.height))];

/** Scene (a): the flag, `material` on its layer (default the cloth). */
export function flagScene(
  material: MaterialSettings = CLOTH,
  texture: Texture | null = null,
): Scene {
  const cloth = defaultStroke('cloth', flagPoints());
  cloth.closed = true;
  cloth.fill = '#dc2626';
  cloth.anchors = [POLE_RANGE];
  cloth.texture = texture;
  const midY = FLAG.y + FLAG.height / 2;
  // From left of the pole to well past the fly end, so particles cross all of it.
  const gust = defaultBrush('gust', [
    [FLAG.x - 60, midY],
    [FLAG.x + FLAG.width + 260, midY],
  ]);
  const layer: Layer = { ...defaultLayer('flag', 'Flag'), ...material };
  layer.strokes = [cloth];
  layer.brushes = [gust];
  return { ...emptyScene(), layers: [layer] };
}

/** Scene (b): the flag with `flagTexture()` over it. */
export function texturedFlagScene(material: MaterialSettings = CLOTH): Scene {
  return flagScene(material, flagTexture());
}

/** A PNG checkerboard with "FLAG" across it, as a data URL, placed exactly over the flag. */
export function flagTexture(): Texture {
  const { x, y, width, height } = FLAG;
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const cell = 30;
  for (let r = 0; r < height / cell; r++) {
    for (let c = 0; c < width / cell; c++) {
      ctx.fillStyle = (r + c) % 2 === 0 ? '#fde68a' : '#1d4ed8';
      ctx.fillRect(c * cell, r * cell, cell, cell);
    }
  }
  ctx.fillStyle = '#dc2626';
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 4;
  ctx.font = 'bold 96px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.strokeText('FLAG', width / 2, height / 2);
  ctx.fillText('FLAG', width / 2, height / 2);
  return { image: canvas.toDataURL('image/png'), x, y, width, height };
}

/** The stream: six lines 10 px apart, falling from y 100 to 480, centred on x 640. */
export const STREAM = { x: 615, gap: 10, lines: 6, top: 100, bottom: 480 } as const;

/** Scene (c): the water split, editor defaults throughout. */
export function waterSplitScene(): Scene {
  const layer = defaultLayer('water', 'Water');
  for (let i = 0; i < STREAM.lines; i++) {
    const x = STREAM.x + i * STREAM.gap;
    const line = defaultStroke(`water${i}`, [
      [x, STREAM.top],
      [x, STREAM.bottom],
    ]);
    line.anchors = [[0, 0.04]];
    layer.strokes.push(line);
  }
  // Both from one point in the stream's middle, curving down and out to either side.
  const cx = STREAM.x + ((STREAM.lines - 1) * STREAM.gap) / 2;
  const split = 280;
  layer.brushes.push(
    defaultBrush('left', [
      [cx, split],
      [cx - 40, split + 120],
      [cx - 170, split + 260],
    ]),
    defaultBrush('right', [
      [cx, split],
      [cx + 40, split + 120],
      [cx + 170, split + 260],
    ]),
  );
  return { ...emptyScene(), layers: [layer] };
}

/** The three test scenes, by name, built fresh on each call; `cloth`: the shape targets apply. */
export function qualityScenes(
  material: MaterialSettings = CLOTH,
): { name: string; scene: Scene; cloth: boolean }[] {
  return [
    { name: 'flag (a)', scene: flagScene(material), cloth: true },
    { name: 'textured flag (b)', scene: texturedFlagScene(material), cloth: true },
    { name: 'water split (c)', scene: waterSplitScene(), cloth: false },
  ];
}
