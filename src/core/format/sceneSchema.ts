/**
 * The zod schema of scene format version 2 (docs/ARCHITECTURE.md §3; version 1 is
 * migrated): the single description of what a valid document is, from which the
 * loader validates and fills defaults and from which `schema/scene.schema.json` is
 * generated.
 *
 * Every object is loose: fields this version does not know are kept and written back.
 * Checks that span objects (unique ids, particle references, the sample budget) are in
 * `checkSceneConsistency`; counts of arrays are checked first by `preflightScene`.
 */
import * as z from 'zod';
import { BUILTIN_PARTICLES, SCENE_FORMAT, SCENE_VERSION, type Point } from './scene.ts';
import { SCENE_LIMITS as L } from './sceneLimits.ts';
import { isCssColor } from './isCssColor.ts';
import { HEX_COLOR } from '../math/parseColor.ts';
import { numberSchema, type NumberRule } from './numberRule.ts';
import { numberList, type NumberList } from './numberList.ts';
import { DEFAULT_ELASTICITY } from './sceneDefaults.ts';
import { MATERIAL_NAMES } from './materials.ts';

// ---- numbers -------------------------------------------------------------------------

const COORD: NumberRule = { min: -L.maxCoordinate, max: L.maxCoordinate };
const FRACTION: NumberRule = { min: 0, max: 1 };
const num = numberSchema;

// ---- strings -------------------------------------------------------------------------

/**
 * A string of at most `max` UTF-16 units. The length is checked first and stops the
 * other checks: zod's own `.max` counts code points, which scans (and for a rope,
 * first flattens) the whole string, ≈ 150 ms for 50 MB. It stays for the JSON Schema,
 * and never fails where this passes (a string has no more code points than units).
 */
const boundedString = (max: number) =>
  z
    .string()
    .check((ctx) => {
      if (ctx.value.length <= max) return;
      ctx.issues.push({
        code: 'too_big',
        origin: 'string',
        maximum: max,
        inclusive: true,
        input: ctx.value,
        continue: false,
      });
    })
    .max(max);
const text = () => boundedString(L.maxStringChars);
const idSchema = () => text().min(1);

const COLOR_MESSAGE = 'must be a CSS colour such as "#1d4ed8", "rgb(29 78 216)" or "navy"';
/** What the JSON Schema can say of colours; looser than `isCssColor`, never stricter. */
const COLOR_PATTERN = '^\\s*(#[0-9A-Fa-f]{3,8}|[A-Za-z]+\\([^()]*\\)|[A-Za-z]+)\\s*$';
const color = () =>
  text()
    .refine(isCssColor, { message: COLOR_MESSAGE })
    .meta({ pattern: COLOR_PATTERN, description: 'A CSS colour: hex, rgb(), hsl() or a name.' });

export const DATA_URL = /^data:image\/(?:png|jpeg|webp|gif);base64,[A-Za-z0-9+/]*={0,2}$/;

// ---- number lists (fast path, see numberList.ts) -------------------------------------

export const strokePoints: NumberList<Point> = numberList<Point>({
  columns: [COORD, COORD, { ...FRACTION, optional: true }],
  min: L.minPointsPerStroke,
  max: L.maxPointsPerStroke,
  shape: 'must be [x, y] or [x, y, pressure]',
  items: 'points',
  description: 'The stroke as drawn: [x, y] or [x, y, pen pressure 0..1], canvas px.',
});

export const brushPath: NumberList<[number, number]> = numberList<[number, number]>({
  columns: [COORD, COORD],
  min: L.minBrushPathPoints,
  max: L.maxBrushPathPoints,
  shape: 'must be [x, y]',
  items: 'points',
  description: 'Particles travel from the first point to the last.',
});

export const forcePath: NumberList<[number, number]> = numberList<[number, number]>({
  columns: [COORD, COORD],
  min: 0,
  max: L.maxBrushPathPoints,
  shape: 'must be [x, y]',
  items: 'points',
  description:
    'Steady wind: the path it follows (2 points or more); attractor, repeller: [[x, y]].',
});

export const motionPoints: NumberList<[number, number, number]> = numberList<
  [number, number, number]
>({
  columns: [{ min: 0, max: L.maxMotionFrame }, COORD, COORD],
  min: 0,
  max: L.maxMotionPoints,
  shape: 'must be [frame, dx, dy]',
  items: 'points',
  nonDecreasing: true,
  description: '[frame, dx, dy]: the layer offset recorded at each frame; frames never decrease.',
});

export const fieldValues: NumberList<number> = numberList<number>({
  number: { min: -L.maxFieldValue, max: L.maxFieldValue },
  min: 2 * L.minResolution ** 2,
  max: 2 * L.maxResolution ** 2,
  shape: 'must be a number',
  items: 'numbers',
  description: '2·n·n numbers: [vx, vy] per grid node, row-major, in the particle frame.',
});

/** Every fast list, for the JSON Schema override and the equivalence test. */
export const NUMBER_LISTS: readonly NumberList<unknown>[] = [
  strokePoints,
  brushPath,
  forcePath,
  motionPoints,
  fieldValues,
] as NumberList<unknown>[];

// ---- objects -------------------------------------------------------------------------

const RANGE_MESSAGE = 'must be [start, end] with 0 ≤ start ≤ end ≤ 1';
const rangeSchema = z
  // The tuple's own issues (not an array, wrong length) get the range's message.
  .tuple([num(FRACTION), num(FRACTION)], {
    error: (iss) => (iss.input === undefined ? undefined : RANGE_MESSAGE),
  })
  .refine(([a, b]) => a <= b, { message: RANGE_MESSAGE, when: (p) => p.issues.length === 0 });
const ranges = () =>
  z
    .array(rangeSchema)
    .max(L.maxRangesPerStroke)
    .default(() => []);

export const TextureSchema = z.looseObject({
  image: boundedString(L.maxImageChars).regex(
    DATA_URL,
    'must be a data URL of a PNG, JPEG, WebP or GIF image (data:image/png;base64,…)',
  ),
  x: num(COORD).default(0),
  y: num(COORD).default(0),
  width: num({ min: 0, gt: true, max: L.maxTextureSize }),
  height: num({ min: 0, gt: true, max: L.maxTextureSize }),
});

export const StrokeSchema = z.looseObject({
  id: idSchema()
    .optional()
    .describe('Unique among the strokes of the scene; generated if missing.'),
  points: strokePoints.schema,
  closed: z.boolean().default(false),
  fill: color().nullable().default(null),
  dynamic: z.boolean().default(true).describe('Static strokes are never moved.'),
  color: color().default('#000000'),
  width: num({ min: 0, gt: true, max: L.maxStrokeWidth }).default(3),
  opacity: num(FRACTION).default(1),
  texture: TextureSchema.nullable().default(null),
  anchors: ranges().describe('Arc-length ranges, fractions 0..1 of the drawn length.'),
  rigid: ranges(),
  rigidBody: z
    .boolean()
    .default(false)
    .describe(
      'Keeps the drawn shape exactly: the flow moves and turns the stroke as a whole; one anchored sample pins it, two or more hold it (an extension of v1).',
    ),
});

const fraction0 = () => num(FRACTION).default(0);

export const RandomnessSchema = z.looseObject({
  interval: fraction0(),
  speed: fraction0(),
  strength: fraction0(),
  size: fraction0(),
});

export const FadeSchema = z.looseObject({ in: fraction0(), out: fraction0() });

/** Fade curves by parameter; a parameter without one does not fade. */
export const FadesSchema = z.looseObject({
  interval: FadeSchema.optional(),
  speed: FadeSchema.optional(),
  strength: FadeSchema.optional(),
  size: FadeSchema.optional(),
});

const STOPS_MESSAGE = 'stops must be in order of `at`';

const HEX_MESSAGE = 'must be a hex colour such as "#ffd23f", or null for the stroke\'s own';

export const TintStopSchema = z.looseObject({
  at: num(FRACTION),
  color: boundedString(9)
    .regex(HEX_COLOR, HEX_MESSAGE)
    .nullable()
    .default(null)
    .describe("A hex colour; null keeps the stroke's own colour."),
  opacity: num(FRACTION).default(1).describe("Factor on the stroke's opacity."),
});

export const TintSchema = z.looseObject({
  stops: z
    .array(TintStopSchema)
    .min(1)
    .max(L.maxTintStops)
    .refine((stops) => stops.every((st, i) => i === 0 || stops[i - 1].at <= st.at), {
      message: STOPS_MESSAGE,
      when: (p) => p.issues.length === 0,
    })
    .describe("Colour and opacity over the particle's progress along its path, 0..1."),
  amount: num(FRACTION).default(0.2).describe('Pull per frame toward the colour, at the centre.'),
  recovery: num(FRACTION)
    .default(0.02)
    .describe("Return per frame toward the stroke's own colour where no particle is."),
});

/** `wind, swirl or smoke`: the built-in kinds, for the descriptions. */
const BUILTIN_LIST = BUILTIN_PARTICLES.join(', ').replace(/, (?=[^,]*$)/, ' or ');

export const BrushSchema = z.looseObject({
  id: idSchema()
    .optional()
    .describe('Unique among the brushes of the scene; generated if missing.'),
  particle: idSchema()
    .default('wind')
    .describe(`${BUILTIN_PARTICLES.join(', ')} or a custom particle id.`),
  path: brushPath.schema,
  interval: num({ min: L.minBrushInterval, max: L.maxBrushInterval }).default(12),
  speed: num({ min: 0, gt: true, max: L.maxBrushSpeed }).default(3),
  strength: num({ min: -L.maxBrushStrength, max: L.maxBrushStrength }).default(1),
  size: num({ min: 0, gt: true, max: L.maxBrushSize }).default(60),
  clockwise: z.boolean().default(true),
  randomness: RandomnessSchema.prefault({}).describe('Per-particle jitter, fractions 0..1.'),
  gust: num(FRACTION)
    .default(0)
    .describe(
      'Gusts: how far the strength of the particles emitted rises and falls over time, a fraction 0..1 of it, over a few seconds (an extension of v1).',
    ),
  fade: FadesSchema.prefault({}).describe('Fractions of the path over which a parameter ramps.'),
  tint: TintSchema.nullable()
    .default(null)
    .describe("Colour and opacity influence: an extension of v1; null takes the particle's."),
});

const DIRECTION_MESSAGE = 'must be [dx, dy], not both 0';

export const ForceSchema = z.looseObject({
  id: idSchema()
    .optional()
    .describe('Unique among the static forces of the scene; generated if missing.'),
  kind: z.enum(['gravity', 'wind', 'attractor', 'repeller']),
  strength: num({ min: -L.maxForceStrength, max: L.maxForceStrength }).default(10),
  direction: z
    .tuple([num(COORD), num(COORD)])
    .refine(([x, y]) => x !== 0 || y !== 0, { message: DIRECTION_MESSAGE })
    .default([0, 1])
    .describe('Gravity: the direction it pulls (y down).'),
  path: forcePath.schema.default(() => []),
  size: num({ min: 0, gt: true, max: L.maxForceSize }).default(80),
});

export const MotionSchema = z.looseObject({
  points: motionPoints.schema,
  speed: num({ min: 0, gt: true, max: L.maxMotionSpeed }).default(1),
});

export const LayerSchema = z.looseObject({
  id: idSchema().optional().describe('Unique among the layers; generated if missing.'),
  name: text().optional().describe('Defaults to "Layer N" (N = position from 1).'),
  visible: z.boolean().default(true),
  running: z.boolean().default(true),
  stretch: num({ min: 0, max: L.maxStretch, int: true }).default(4),
  rigidity: num(FRACTION).default(0.97),
  elasticity: num(FRACTION)
    .default(DEFAULT_ELASTICITY)
    .describe(
      'Elastic pull toward the drawn shape: the fraction of a free sample’s offset from its drawn place taken back per frame (an extension of v1).',
    ),
  flutter: num(FRACTION)
    .default(0)
    .describe(
      'How far each flow particle tilts its push off its travel, alternately left and right from one particle to the next, as a transverse fraction (1: 45°); makes cloth wave in a wind along it (an extension of v1).',
    ),
  swing: num(FRACTION)
    .default(0)
    .describe(
      'Inertia: the share of its last frame’s motion each free sample keeps, so strands and cloth carry momentum and swing past their rest (an extension of v1; 0 is the paper’s step).',
    ),
  fold: num(FRACTION)
    .default(0)
    .describe(
      'How freely filled and textured shapes fold inside, like cloth rather than card: inner edges may shorten while each triangle keeps its area (an extension of v1; 0 holds every edge).',
    ),
  material: z
    .enum([...MATERIAL_NAMES, 'custom'])
    .default('custom')
    .describe(
      'The layer’s material (an extension of v1): smoke, water and fire make filled strokes flow as outlines; the others make them meshes that keep their form.',
    ),
  motion: MotionSchema.nullable().default(null),
  strokes: z
    .array(StrokeSchema)
    .max(L.maxStrokesPerLayer)
    .default(() => []),
  brushes: z
    .array(BrushSchema)
    .max(L.maxBrushesPerLayer)
    .default(() => []),
  forces: z
    .array(ForceSchema)
    .max(L.maxForcesPerLayer)
    .default(() => [])
    .describe('Static forces (gravity, steady wind, attractors, repellers): an extension of v1.'),
});

export const KeyframeSchema = z.looseObject({
  lifetime: num({ min: L.minLifetime, max: L.maxLifetime, int: true }).default(1),
  field: fieldValues.schema,
});

export const ParticleSchema = z.looseObject({
  id: idSchema().describe(`Unique among the custom particles; not ${BUILTIN_LIST}.`),
  name: text().optional().describe('Defaults to the id.'),
  color: color().default('#000000'),
  resolution: num({ min: L.minResolution, max: L.maxResolution, int: true }),
  keyframes: z.array(KeyframeSchema).min(L.minKeyframes).max(L.maxKeyframes),
  tint: TintSchema.nullable()
    .default(null)
    .describe('Colour and opacity influence of brushes without their own: an extension of v1.'),
});

export const SceneSchema = z.looseObject({
  // A JSON Schema's URL or path, for text editors (VS Code validates against it):
  // kept as it is, first in the saved file, and otherwise ignored.
  $schema: z
    .string()
    .max(L.maxSchemaReference)
    .meta({
      description:
        "The scene format's JSON Schema, for editors that validate (e.g. ./node_modules/energy-brushes/schema/scene.schema.json). Kept on save, otherwise ignored.",
    })
    .optional(),
  format: z.literal(SCENE_FORMAT),
  version: z.literal(SCENE_VERSION),
  width: num({ min: L.minCanvasSize, max: L.maxCanvasSize, int: true }).default(1280),
  height: num({ min: L.minCanvasSize, max: L.maxCanvasSize, int: true }).default(720),
  background: color().default('#ffffff'),
  fps: num({ min: L.minFps, max: L.maxFps }).default(60),
  seed: num({ min: 0, max: L.maxSeed, int: true }).default(1),
  particles: z
    .array(ParticleSchema)
    .max(L.maxParticles)
    .default(() => []),
  layers: z
    .array(LayerSchema)
    .max(L.maxLayers)
    .default(() => []),
});

/** A scene as the schema leaves it: before ids and names are generated. */
export type ParsedScene = z.output<typeof SceneSchema>;
