import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  formatSceneError,
  loadScene,
  parseSceneText,
  saveScene,
  SCENE_LIMITS,
  type LoadResult,
  type SceneError,
} from '../src/core/load/loadScene.ts';
import {
  defaultBrush,
  defaultLayer,
  defaultParticle,
  defaultStroke,
  emptyScene,
} from '../src/core/format/sceneDefaults.ts';
import { formatPath } from '../src/core/format/sceneError.ts';
import {
  BrushSchema,
  ForceSchema,
  TintSchema,
  TintStopSchema,
  FadeSchema,
  FadesSchema,
  KeyframeSchema,
  LayerSchema,
  MotionSchema,
  ParticleSchema,
  RandomnessSchema,
  SceneSchema,
  StrokeSchema,
  TextureSchema,
} from '../src/core/format/sceneSchema.ts';
import { SCENE_VERSION, type Scene } from '../src/core/format/scene.ts';
import { migrateScene } from '../src/core/format/migrations.ts';

const fixture = (name: string): Record<string, unknown> =>
  JSON.parse(readFileSync(new URL(`./fixtures/scenes/${name}`, import.meta.url), 'utf8'));

/** A version 1 document as version 2 (migrations.ts). */
function migrated(doc: Record<string, unknown>): Record<string, unknown> {
  const r = migrateScene(doc, 1);
  if (!r.ok) throw new Error('does not migrate');
  return r.doc;
}

const HEAD = { format: 'energy-brushes-scene', version: SCENE_VERSION } as const;
const PNG =
  'data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=';

function loaded(input: unknown): Scene {
  const r = loadScene(input);
  if (!r.ok) throw new Error(r.errors.map(formatSceneError).join('\n'));
  return r.scene;
}

function errorsOf(input: unknown): SceneError[] {
  const r = loadScene(input);
  expect(r.ok, 'expected the document to be refused').toBe(false);
  return r.ok ? [] : r.errors;
}

/** A copy of `doc` with the value at `path` (as in error messages) replaced. */
function withValue(doc: unknown, path: string, value: unknown): Record<string, unknown> {
  const copy = structuredClone(doc) as Record<string, unknown>;
  const keys = [...path.matchAll(/[^.[\]]+/g)].map((m) =>
    /^\d+$/.test(m[0]) ? Number(m[0]) : m[0],
  );
  let at: Record<string | number, unknown> = copy;
  for (const k of keys.slice(0, -1)) at = at[k] as Record<string | number, unknown>;
  const last = keys[keys.length - 1];
  if (value === undefined) delete at[last];
  else at[last] = value;
  return copy;
}

/** The paths and messages our errors use: `layers[0].strokes[2].width`, `["odd key"]`. */
const PATH =
  /^(?:[A-Za-z_$][\w$]*|\[\d+\]|\["(?:[^"\\]|\\.)*"\])?(?:\.[A-Za-z_$][\w$]*|\[\d+\]|\["(?:[^"\\]|\\.)*"\])*$/;

function expectWellFormed(r: LoadResult): void {
  if (r.ok) {
    expect(Array.isArray(r.warnings)).toBe(true);
    expect(r.scene.format).toBe('energy-brushes-scene');
    expect(r.scene.version).toBe(SCENE_VERSION);
    return;
  }
  expect(r.errors.length).toBeGreaterThan(0);
  expect(r.errors.length).toBeLessThanOrEqual(SCENE_LIMITS.maxErrors + 1);
  for (const e of r.errors) {
    expect(typeof e.path).toBe('string');
    expect(e.path).toMatch(PATH);
    expect(typeof e.message).toBe('string');
    expect(e.message.length).toBeGreaterThan(0);
  }
}

// First in the file: after the property tests below have fed every shape of garbage
// through the loader, V8's inline caches in it are megamorphic and it runs several
// times slower, which a real session (loading real scenes) does not see.
describe('performance', () => {
  it('loads 20 layers × 200 strokes × 100 points without quadratic work (fastest of 6 under 2 s)', () => {
    const layers = Array.from({ length: 20 }, (_, l) => ({
      id: `l${l}`,
      strokes: Array.from({ length: 200 }, (_, s) => ({
        id: `s${l}-${s}`,
        color: '#1d4ed8',
        // 2 px apart: 200 px, 34 samples a stroke, 136,000 in all (within the budget).
        points: Array.from({ length: 100 }, (_, p) => [100 + p * 2, 100 + s * 3, 0.5]),
        anchors: [[0, 0.1]],
      })),
      brushes: [
        {
          id: `b${l}`,
          particle: 'smoke',
          path: [
            [0, 0],
            [100, 100],
          ],
        },
      ],
    }));
    const text = JSON.stringify({ ...HEAD, layers });
    expect(loadScene(JSON.parse(text)).ok).toBe(true); // warm up the JIT
    // Parsed before the clock starts, so that JSON.parse's garbage is not collected on
    // loadScene's time.
    const docs = Array.from({ length: 6 }, () => JSON.parse(text));
    const times = docs.map((doc) => {
      const t = performance.now();
      const r = loadScene(doc);
      const dt = performance.now() - t;
      expect(r.ok).toBe(true);
      return dt;
    });
    // The fastest run: on a shared machine the noise only ever adds time. (35–70 ms on
    // the 2-core dev machine while other work ran.) The bound is a guard against
    // quadratic work, loose enough for a loaded CI machine; speed is for benchmarks.
    expect(Math.min(...times)).toBeLessThan(2000);
  });
});

describe('defaults', () => {
  it('a minimal document loads with every scene default', () => {
    const r = loadScene(fixture('minimal.json'));
    expect(r).toEqual({ ok: true, scene: emptyScene(), warnings: [] });
  });

  it('fills the defaults of DESIGN §2 at every level, and the editor factories agree', () => {
    const scene = loaded({
      ...HEAD,
      particles: [{ id: 'p', resolution: 2, keyframes: [{ field: [0, 0, 0, 0, 0, 0, 0, 0] }] }],
      layers: [
        {
          id: 'l1',
          strokes: [{ id: 's1', points: [[1, 2]] }],
          brushes: [
            {
              id: 'b1',
              path: [
                [0, 0],
                [1, 1],
              ],
            },
          ],
        },
      ],
    });
    expect(scene.layers[0]).toEqual({
      ...defaultLayer('l1', 'Layer 1'),
      strokes: [defaultStroke('s1', [[1, 2]])],
      brushes: [
        defaultBrush('b1', [
          [0, 0],
          [1, 1],
        ]),
      ],
    });
    expect(scene.particles[0]).toEqual(defaultParticle('p', 2));
    const s = scene.layers[0].strokes[0];
    expect(s).toMatchObject({ closed: false, fill: null, dynamic: true, color: '#000000' });
    expect(s).toMatchObject({ width: 3, opacity: 1, texture: null, anchors: [], rigid: [] });
    const b = scene.layers[0].brushes[0];
    expect(b).toMatchObject({ interval: 12, speed: 3, strength: 1, size: 60, clockwise: true });
    expect(b.randomness).toEqual({ interval: 0, speed: 0, strength: 0, size: 0 });
    expect(b.fade).toEqual({});
    expect(scene.layers[0]).toMatchObject({
      visible: true,
      running: true,
      stretch: 4,
      rigidity: 0.97,
    });
    expect(scene.layers[0].motion).toBeNull();
  });

  it('fills defaults inside nested objects: texture, motion, fade, randomness', () => {
    const scene = loaded({
      ...HEAD,
      layers: [
        {
          motion: { points: [[0, 1, 2]] },
          strokes: [{ points: [[0, 0]], texture: { image: PNG, width: 4, height: 5 } }],
          brushes: [
            {
              path: [
                [0, 0],
                [1, 1],
              ],
              randomness: { size: 0.5 },
              fade: { size: { in: 0.3 } },
            },
          ],
        },
      ],
    });
    const layer = scene.layers[0];
    expect(layer.motion).toEqual({ points: [[0, 1, 2]], speed: 1 });
    expect(layer.strokes[0].texture).toEqual({ image: PNG, x: 0, y: 0, width: 4, height: 5 });
    expect(layer.brushes[0].randomness).toEqual({ interval: 0, speed: 0, strength: 0, size: 0.5 });
    expect(layer.brushes[0].fade).toEqual({ size: { in: 0.3, out: 0 } });
  });

  it('generates missing ids deterministically, skipping ids in use, with a warning each', () => {
    const doc = {
      ...HEAD,
      layers: [
        { strokes: [{ points: [[0, 0]] }, { id: 's1', points: [[0, 0]] }], brushes: [] },
        {
          id: 'l1',
          name: 'Kept',
          strokes: [{ points: [[0, 0]] }],
          brushes: [
            {
              path: [
                [0, 0],
                [1, 1],
              ],
            },
          ],
        },
      ],
    };
    const r = loadScene(doc);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const [a, b] = r.scene.layers;
    expect([a.id, a.name, b.id, b.name]).toEqual(['l2', 'Layer 1', 'l1', 'Kept']);
    expect(a.strokes.map((s) => s.id)).toEqual(['s2', 's1']);
    expect(b.strokes[0].id).toBe('s3');
    expect(b.brushes[0].id).toBe('b1');
    expect(r.warnings).toContainEqual({ path: 'layers[0].id', message: 'was missing; given "l2"' });
    expect(r.warnings.map((w) => w.path)).toEqual([
      'layers[0].id',
      'layers[0].strokes[0].id',
      'layers[1].strokes[0].id',
      'layers[1].brushes[0].id',
    ]);
    // Same file, same ids; and a saved file keeps them.
    expect(loaded(doc)).toEqual(r.scene);
    expect(loadScene(JSON.parse(saveScene(r.scene)))).toEqual({
      ok: true,
      scene: r.scene,
      warnings: [],
    });
  });

  it('treats a field set to undefined (by a JS caller) as missing', () => {
    const scene = loaded({
      ...HEAD,
      layers: [
        {
          id: undefined,
          name: undefined,
          strokes: [{ id: undefined, points: [[0, 0]], width: undefined }],
        },
      ],
    });
    expect(scene.layers[0]).toMatchObject({ id: 'l1', name: 'Layer 1' });
    expect(scene.layers[0].strokes[0]).toMatchObject({ id: 's1', width: 3 });
    expect(Object.keys(scene.layers[0]).slice(0, 2)).toEqual(['id', 'name']);
  });

  it('names a custom particle after its id when it has no name', () => {
    const field = new Array(8).fill(0);
    const scene = loaded({
      ...HEAD,
      particles: [{ id: 'puff', resolution: 2, keyframes: [{ field }] }],
    });
    expect(scene.particles[0].name).toBe('puff');
  });
});

describe('round trips', () => {
  it('every value of the DESIGN §2 example loads unchanged (as version 2) and survives save → load', () => {
    // The example is a version 1 file: it loads as its migration, and nothing else changes.
    const doc = migrated(fixture('design-example.json'));
    expect(doc.version).toBe(2);
    const r = loadScene(fixture('design-example.json'));
    expect(r).toEqual({ ok: true, scene: doc, warnings: [] });
    if (!r.ok) return;
    expect(JSON.parse(saveScene(r.scene))).toEqual(doc);
    expect(parseSceneText(saveScene(r.scene))).toEqual(r);
  });

  it('keeps unknown fields at every level and writes them back', () => {
    const doc = fixture('unknown-fields.json');
    const scene = loaded(doc);
    const tags = [
      'scene',
      'particle',
      'keyframe',
      'layer',
      'motion',
      'stroke',
      'texture',
      'brush',
      'randomness',
      'fade',
      'fade-size',
    ];
    const text = saveScene(scene);
    for (const tag of tags) expect(text).toContain(`"x-${tag}"`);
    const l = scene.layers[0];
    expect(scene.guides).toEqual([{ x: 640 }]);
    expect(l.locked).toBe(true);
    expect(l.strokes[0].texture?.filter).toBe('linear');
    expect(l.brushes[0].fade.opacity).toEqual({ in: 0.1 });
    expect(l.brushes[0].fade['x-fade']).toEqual(doc['x-scene']);
    const again = parseSceneText(text);
    expect(again).toEqual({ ok: true, scene, warnings: [] });
  });

  it('load → save → load is the identity for documents with random unknown fields', () => {
    // Every field name of the format, at any level: extras must be none of them.
    const known = new Set(
      [
        SceneSchema,
        ParticleSchema,
        KeyframeSchema,
        LayerSchema,
        MotionSchema,
        StrokeSchema,
        TextureSchema,
        BrushSchema,
        RandomnessSchema,
        FadesSchema,
        FadeSchema,
        ForceSchema,
        TintSchema,
        TintStopSchema,
      ].flatMap((schema) => Object.keys(schema.shape)),
    );
    const extras = fc
      .dictionary(
        fc.string({ maxLength: 8 }).filter((k) => !known.has(k) && k !== '__proto__'),
        fc.jsonValue({ maxDepth: 3 }),
        { maxKeys: 3 },
      )
      // JSON is what a file can hold: -0 becomes 0, and no __proto__ key anywhere.
      .map((d) => JSON.parse(JSON.stringify(d)) as Record<string, unknown>)
      .filter((d) => !JSON.stringify(d).includes('"__proto__"'));
    fc.assert(
      fc.property(extras, extras, extras, extras, extras, (e1, e2, e3, e4, e5) => {
        const doc = migrated(fixture('design-example.json')) as unknown as Scene;
        Object.assign(doc, e1);
        Object.assign(doc.layers[0], e2);
        Object.assign(doc.layers[1].strokes[0], e3);
        Object.assign(doc.layers[1].strokes[0].texture!, e4);
        Object.assign(doc.layers[1].brushes[0].fade.size!, e5);
        Object.assign(doc.particles[0].keyframes[0], e5);
        const first = loaded(doc);
        expect(first).toEqual(doc);
        const second = loaded(JSON.parse(saveScene(first)));
        expect(second).toEqual(first);
      }),
      { numRuns: 60 },
    );
  });

  it('saves arrays of plain values on one line and is valid JSON', () => {
    const text = saveScene(loaded(fixture('design-example.json')));
    expect(text).toContain('[100, 400],\n');
    expect(text.endsWith('}\n')).toBe(true);
    expect(() => JSON.parse(text)).not.toThrow();
  });
});

describe('format and version', () => {
  it('refuses what is not a scene file', () => {
    expect(errorsOf(null)).toEqual([
      { path: '', message: 'a scene file must be a JSON object, not null' },
    ]);
    expect(errorsOf([1])[0].message).toMatch(/not an array/);
    expect(errorsOf({ version: 1 })).toEqual([
      {
        path: 'format',
        message:
          'is missing: this is not an Energy Brushes scene file (it must say "format": "energy-brushes-scene")',
      },
    ]);
    expect(errorsOf({ format: 'svg', version: 1 })[0].message).toMatch(/^is "svg": this is not/);
  });

  it('refuses a newer version with a clear message', () => {
    expect(errorsOf({ ...HEAD, version: 3, layers: 'whatever' })).toEqual([
      {
        path: 'version',
        message:
          'made by a newer version of Energy Brushes (version 3); this one reads up to version 2',
      },
    ]);
  });

  it('refuses a missing or malformed version rather than guess', () => {
    expect(errorsOf({ format: HEAD.format })).toEqual([
      { path: 'version', message: 'is missing (this tool writes version 2)' },
    ]);
    expect(errorsOf({ ...HEAD, version: '1' })[0].message).toBe('must be a whole number, not "1"');
    expect(errorsOf({ ...HEAD, version: 1.5 })[0].message).toBe('must be a whole number, not 1.5');
    expect(errorsOf({ ...HEAD, version: NaN })[0].path).toBe('version');
    expect(errorsOf({ ...HEAD, version: 0 })).toEqual([
      {
        path: 'version',
        message: 'files of version 0 cannot be read by this version of Energy Brushes',
      },
    ]);
  });
});

describe('errors name their path', () => {
  const base = fixture('design-example.json');
  const s0 = 'layers[0].strokes[0]';
  const s1 = 'layers[1].strokes[0]';
  const b0 = 'layers[0].brushes[0]';
  const long = 'x'.repeat(1001);
  const cases: [path: string, value: unknown, message: string | RegExp, at?: string][] = [
    // numbers: sign, range, finiteness, type
    [`${s0}.width`, -1, 'must be a positive number'],
    [`${s0}.width`, 0, 'must be a positive number'],
    [`${s0}.width`, NaN, 'must be a finite number'],
    [`${s0}.width`, Infinity, 'must be a finite number'],
    [`${s0}.width`, -Infinity, 'must be a finite number'],
    [`${s0}.width`, 1001, 'must be at most 1000'],
    [`${s0}.width`, '3', 'must be a number, not a string'],
    [`${s0}.width`, null, 'must be a number, not null'],
    [`${s0}.opacity`, 1.01, 'must be at most 1'],
    [`${s0}.opacity`, -0.01, 'must be at least 0'],
    [`${s0}.closed`, 'yes', 'must be true or false, not a string'],
    // points
    [`${s0}.points[1][2]`, 1.5, 'must be at most 1'],
    [`${s0}.points[1][2]`, -1, 'must be at least 0'],
    [`${s0}.points[0][0]`, 1e6 + 1, 'must be at most 1000000'],
    [`${s0}.points[0][1]`, -1e7, 'must be at least -1000000'],
    [`${s0}.points[0][0]`, NaN, 'must be a finite number'],
    [`${s0}.points[0][1]`, Infinity, 'must be a finite number'],
    [`${s0}.points[0][0]`, '1', 'must be a number, not a string'],
    [`${s0}.points[0]`, [1], 'must be [x, y] or [x, y, pressure]'],
    [`${s0}.points[0]`, [1, 2, 0.5, 4], 'must be [x, y] or [x, y, pressure]'],
    [`${s0}.points[0]`, { x: 1, y: 2 }, 'must be [x, y] or [x, y, pressure]'],
    [`${s0}.points`, [], 'must not be empty'],
    [`${s0}.points`, 'M 0 0', 'must be an array of points'],
    [`${s0}.points`, undefined, 'is missing'],
    [`${s0}.points`, new Array(20_001).fill([0, 0]), 'has 20001 points; at most 20000 are allowed'],
    // colours
    [`${s0}.color`, 'bluish', /^must be a CSS colour/],
    [`${s0}.color`, '#12', /^must be a CSS colour/],
    [`${s0}.color`, 'rgb(1, 2)', /^must be a CSS colour/],
    [`${s0}.color`, 42, 'must be a string, not a number'],
    [`${s0}.fill`, 'nope', /^must be a CSS colour/],
    [`${s0}.color`, long, 'must have at most 1000 characters (has 1001)'],
    ['background', 'url(x.png)', /^must be a CSS colour/],
    // texture
    [`${s1}.texture.image`, 'http://example.com/a.png', /^must be a data URL of a PNG/],
    [`${s1}.texture.image`, 'data:image/svg+xml;base64,AAAA', /^must be a data URL of a PNG/],
    [`${s1}.texture.image`, 'data:image/png;base64,$$$', /^must be a data URL of a PNG/],
    [`${s1}.texture.width`, undefined, 'is missing'],
    [`${s1}.texture.height`, 0, 'must be a positive number'],
    [`${s1}.texture`, 5, 'must be an object, not a number'],
    // ranges
    [`${s0}.anchors[0]`, [0.6, 0.4], 'must be [start, end] with 0 ≤ start ≤ end ≤ 1'],
    [`${s0}.anchors[0]`, [0.5], 'must be [start, end] with 0 ≤ start ≤ end ≤ 1'],
    [`${s0}.anchors[0][0]`, -0.1, 'must be at least 0'],
    [`${s0}.rigid[0][1]`, 1.1, 'must be at most 1'],
    [`${s0}.rigid`, new Array(1001).fill([0, 1]), 'has 1001 ranges; at most 1000 are allowed'],
    // brushes
    [`${b0}.interval`, 0.5, 'must be at least 1'],
    [`${b0}.speed`, 0, 'must be a positive number'],
    [`${b0}.speed`, 1001, 'must be at most 1000'],
    [`${b0}.size`, 4097, 'must be at most 4096'],
    [`${b0}.size`, -3, 'must be a positive number'],
    [`${b0}.strength`, 1001, 'must be at most 1000'],
    [`${b0}.strength`, -1001, 'must be at least -1000'],
    [`${b0}.strength`, NaN, 'must be a finite number'],
    [`${b0}.randomness.size`, 1.5, 'must be at most 1'],
    [`${b0}.randomness.speed`, -0.5, 'must be at least 0'],
    [`${b0}.fade.size.in`, 2, 'must be at most 1'],
    [`${b0}.fade.size.out`, -1, 'must be at least 0'],
    [`${b0}.path`, [[0, 0]], 'must have at least 2 points'],
    [`${b0}.path[1]`, [0, 0, 1], 'must be [x, y]'],
    [`${b0}.path`, new Array(10_001).fill([0, 0]), 'has 10001 points; at most 10000 are allowed'],
    [`${b0}.particle`, 'fire', 'unknown particle "fire"'],
    [`${b0}.particle`, '', 'must not be empty'],
    [`${b0}.clockwise`, 1, 'must be true or false, not a number'],
    // layers
    ['layers[0].stretch', 1.5, 'must be an integer'],
    ['layers[0].stretch', 101, 'must be at most 100'],
    ['layers[0].stretch', -1, 'must be at least 0'],
    ['layers[0].rigidity', 1.2, 'must be at most 1'],
    ['layers[0].visible', 'true', 'must be true or false, not a string'],
    ['layers[0].motion', [], 'must be an object, not an array'],
    ['layers[1].motion.points[2][0]', 20, 'must not be less than the previous frame (30)'],
    ['layers[1].motion.points[0][0]', -1, 'must be at least 0'],
    ['layers[1].motion.points[1]', [30, 40], 'must be [frame, dx, dy]'],
    ['layers[1].motion.speed', 0, 'must be a positive number'],
    ['layers[1].motion.points', new Array(100_001).fill([0, 0, 0]), /^has 100001 points/],
    ['layers[0].strokes', 'none', 'must be an array, not a string'],
    ['layers[0].strokes[0]', null, 'must be an object, not null'],
    [
      'layers[0].strokes',
      new Array(10_001).fill(null),
      'has 10001 strokes; at most 10000 are allowed',
    ],
    [
      'layers[0].brushes',
      new Array(1_001).fill(null),
      'has 1001 brushes; at most 1000 are allowed',
    ],
    ['layers', new Array(65).fill({}), 'has 65 layers; at most 64 are allowed'],
    ['layers[0].name', 7, 'must be a string, not a number'],
    // the scene
    ['width', 0, 'must be at least 1'],
    ['width', 8193, 'must be at most 8192'],
    ['height', 720.5, 'must be an integer'],
    ['fps', 0.5, 'must be at least 1'],
    ['fps', 241, 'must be at most 240'],
    ['seed', -1, 'must be at least 0'],
    ['seed', 2 ** 32, 'must be at most 4294967295'],
    ['seed', 0.5, 'must be an integer'],
    ['particles', {}, 'must be an array, not an object'],
    ['particles', new Array(65).fill({}), 'has 65 particles; at most 64 are allowed'],
    // custom particles
    ['particles[0].resolution', 1, 'must be at least 2'],
    ['particles[0].resolution', 65, 'must be at most 64'],
    ['particles[0].resolution', 2.5, 'must be an integer'],
    [
      'particles[0].resolution',
      16,
      'must have 2·n·n = 512 numbers for resolution 16 (has 2048)',
      'particles[0].keyframes[0].field',
    ],
    ['particles[0].keyframes', [], 'must have at least 1 item'],
    ['particles[0].keyframes', new Array(65).fill({}), 'has 65 keyframes; at most 64 are allowed'],
    ['particles[0].keyframes[0].lifetime', 0, 'must be at least 1'],
    ['particles[0].keyframes[0].lifetime', 2.5, 'must be an integer'],
    ['particles[0].keyframes[0].field[7]', NaN, 'must be a finite number'],
    ['particles[0].keyframes[0].field[7]', 'x', 'must be a number, not a string'],
    ['particles[0].keyframes[0].field', [1, 2], 'must have at least 8 numbers'],
    [
      'particles[0].id',
      'smoke',
      '"smoke" is a built-in particle; a custom particle needs another id',
    ],
    ['particles[0].id', undefined, 'is missing'],
    // ids and strings
    [`${s0}.id`, '', 'must not be empty'],
    [`${s0}.id`, long, 'must have at most 1000 characters (has 1001)'],
    [`${s0}.id`, 1, 'must be a string, not a number'],
    [`${s1}.id`, 's1', 'duplicate stroke id "s1" (also at layers[0].strokes[0])'],
    ['layers[1].brushes[0].id', 'b1', 'duplicate brush id "b1" (also at layers[0].brushes[0])'],
    ['layers[1].id', 'l1', 'duplicate layer id "l1" (also at layers[0])'],
    // non-JSON values a JS caller could pass
    [`${s0}.width`, new Date(0), 'must be plain JSON data, not [object Date]'],
    [`${s0}`, new Map(), 'must be plain JSON data, not [object Map]'],
    [`${s0}.extra`, () => 1, 'must be JSON data, not a function'],
    [`${s0}.extra`, [1, NaN], 'must be a finite number', `${s0}.extra[1]`],
    [`${s0}.extra`, 10n, 'must be JSON data, not a bigint'],
    [`${s0}.extra`, Symbol('s'), 'must be JSON data, not a symbol'],
  ];

  const label = (v: unknown): string => {
    if (Array.isArray(v) && v.length > 4) return `[${v.length} items]`;
    if (typeof v === 'string' && v.length > 20) return `"${v.slice(0, 8)}…" (${v.length})`;
    if (typeof v === 'bigint' || typeof v === 'symbol' || typeof v === 'function') return String(v);
    if (v instanceof Map || v instanceof Date) return Object.prototype.toString.call(v);
    return JSON.stringify(v) ?? String(v);
  };
  it.each(cases.map((c) => [`${c[0]} = ${label(c[1])}`, ...c] as const))(
    '%s',
    (_name, path, value, message, at) => {
      const errors = errorsOf(withValue(base, path, value));
      const e = errors.find((x) => x.path === (at ?? path));
      expect(e, JSON.stringify(errors)).toBeDefined();
      if (typeof message === 'string') expect(e?.message).toBe(message);
      else expect(e?.message).toMatch(message);
    },
  );

  it('a duplicate particle id is reported at the second one', () => {
    const doc = structuredClone(base) as unknown as Scene;
    doc.particles.push(structuredClone(doc.particles[0]));
    expect(errorsOf(doc)).toEqual([
      {
        path: 'particles[1].id',
        message: 'duplicate particle id "explosion" (also at particles[0])',
      },
    ]);
  });

  it('reports every error, not just the first, and caps them at 100', () => {
    let doc = withValue(base, `${s0}.width`, -1);
    doc = withValue(doc, 'fps', 1000);
    doc = withValue(doc, `${b0}.particle`, 'fire');
    doc = withValue(doc, 'layers[1].strokes[0].points[2][0]', NaN);
    expect(errorsOf(doc).map((e) => e.path)).toEqual([
      'fps',
      `${s0}.width`,
      'layers[1].strokes[0].points[2][0]',
      `${b0}.particle`,
    ]);
    const many = {
      ...HEAD,
      layers: [{ strokes: Array.from({ length: 150 }, () => ({ points: [[0, 0]], width: -1 })) }],
    };
    const errors = errorsOf(many);
    expect(errors).toHaveLength(101);
    expect(errors[99].path).toBe('layers[0].strokes[99].width');
    expect(errors[100]).toEqual({ path: '', message: '…and 50 more' });
  });

  it('refuses a stroke too long to sample, without sampling it', () => {
    // 400 diagonals across ±1e6: 1.1e9 px, 190 million samples at 6 px.
    const points = Array.from({ length: 400 }, (_, i) => (i % 2 ? [1e6, 1e6] : [-1e6, -1e6]));
    const t = performance.now();
    const errors = errorsOf({ ...HEAD, layers: [{ strokes: [{ points }] }] });
    // A guard against sampling it (which would take minutes), not a speed test.
    expect(performance.now() - t).toBeLessThan(5000);
    expect(errors).toHaveLength(1);
    expect(errors[0].path).toBe('layers[0].strokes[0].points');
    expect(errors[0].message).toMatch(
      /^is too long: about 188\d{6} samples at 6 px; a scene may have at most 200000$/,
    );
  });

  it('refuses strokes whose samples add up to more than the budget', () => {
    // Each stroke is 30,000 px: 5,001 samples; 40 of them are just over 200,000.
    const points = [
      [0, 0],
      [30_000, 0],
    ];
    const ok = { ...HEAD, layers: [{ strokes: Array.from({ length: 39 }, () => ({ points })) }] };
    expect(loadScene(ok).ok).toBe(true);
    const over = { ...HEAD, layers: [{ strokes: Array.from({ length: 40 }, () => ({ points })) }] };
    expect(errorsOf(over)).toEqual([
      {
        path: 'layers',
        message: 'the strokes need about 200040 samples at 6 px in all; at most 200000 are allowed',
      },
    ]);
    // A closed stroke counts its closing segment.
    const square = [
      [0, 0],
      [6000, 0],
      [6000, 6000],
      [0, 6000],
    ];
    expect(
      loaded({ ...HEAD, layers: [{ strokes: [{ points: square, closed: true }] }] }),
    ).toBeTruthy();
  });

  it('refuses more than 2 million points in all', () => {
    const points = new Array(20_000).fill([0, 0]); // one array shared: cheap to build
    const doc = { ...HEAD, layers: [{ strokes: Array.from({ length: 101 }, () => ({ points })) }] };
    expect(errorsOf(doc)).toEqual([
      {
        path: '',
        message:
          'holds 2020000 points in strokes, brush paths and motion scripts; at most 2000000 are allowed',
      },
    ]);
  });

  it('refuses too much image data, per texture and in all', () => {
    const big = 'data:image/png;base64,' + 'A'.repeat(SCENE_LIMITS.maxImageChars);
    const one = withValue(base, 'layers[1].strokes[0].texture.image', big);
    expect(errorsOf(one)).toEqual([
      {
        path: 'layers[1].strokes[0].texture.image',
        message: `must have at most 16777216 characters (has ${big.length})`,
      },
    ]);
    // A PNG header (1×1, so the decoded-size limits pass) and IEND around zeros:
    // 14 MiB of base64, what the limit on all image data together counts.
    const png = Buffer.alloc((14 * 1024 * 1024 * 3) / 4);
    Buffer.from('89504e470d0a1a0a0000000d494844520000000100000001080600000000000000', 'hex').copy(
      png,
    );
    Buffer.from('0000000049454e44ae426082', 'hex').copy(png, png.length - 12);
    const image = 'data:image/png;base64,' + png.toString('base64');
    const stroke = (id: string) => ({
      id,
      points: [[0, 0]],
      texture: { image, width: 1, height: 1 },
    });
    const five = { ...HEAD, layers: [{ strokes: ['a', 'b', 'c', 'd', 'e'].map(stroke) }] };
    const errors = errorsOf(five);
    expect(errors).toHaveLength(1);
    expect(errors[0].path).toBe('layers');
    expect(errors[0].message).toMatch(
      /^the textures hold 73400430 characters of image data in all; at most 67108864/,
    );
  });

  it('formats paths of odd keys so they can be read back', () => {
    expect(formatPath(['layers', 0, 'strokes', 2, 'width'])).toBe('layers[0].strokes[2].width');
    expect(formatPath(['my key', 0, 'a-b'])).toBe('["my key"][0]["a-b"]');
    expect(formatPath([])).toBe('');
    const errors = errorsOf({ ...HEAD, 'odd "key"': [NaN] });
    expect(errors).toEqual([{ path: '["odd \\"key\\""][0]', message: 'must be a finite number' }]);
    expect(formatSceneError(errors[0])).toBe('["odd \\"key\\""][0]: must be a finite number');
    expect(formatSceneError({ path: '', message: 'not valid JSON' })).toBe('not valid JSON');
  });

  it('refuses unknown fields that are too deep or too big to write back', () => {
    let deep: unknown = 1;
    for (let i = 0; i < 100; i++) deep = { a: deep };
    expect(errorsOf({ ...HEAD, deep })[0].message).toBe(
      'is nested too deeply (unknown fields may nest 64 levels)',
    );
    const cyclic: Record<string, unknown> = {};
    cyclic.self = cyclic;
    expect(errorsOf({ ...HEAD, layers: [{ cyclic }] })[0].message).toMatch(/nested too deeply/);
    const big = 'x'.repeat(SCENE_LIMITS.maxExtraSize);
    expect(errorsOf({ ...HEAD, notes: big })[0]).toEqual({
      path: 'notes',
      message: "unknown fields hold too much data (more than 16777216 characters' worth in all)",
    });
  });

  it('drops __proto__ keys with a warning instead of letting them set a prototype', () => {
    const text =
      '{"format":"energy-brushes-scene","version":1,"__proto__":{"width":5},' +
      '"layers":[{"x":{"__proto__":{"polluted":true}}}]}';
    const r = parseSceneText(text);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.width).toBe(1280);
    expect(Object.getPrototypeOf(r.scene)).toBe(Object.prototype);
    expect(Object.getPrototypeOf(r.scene.layers[0].x)).toBe(Object.prototype);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    expect(r.warnings.map((w) => w.path)).toEqual([
      '__proto__',
      'layers[0].x.__proto__',
      'layers[0].id',
    ]);
  });
});

describe('hostile input never throws', () => {
  it('random JSON values give a well-formed result', () => {
    fc.assert(
      fc.property(fc.jsonValue(), (v) => {
        expectWellFormed(loadScene(v));
        expectWellFormed(loadScene({ ...HEAD, ...(typeof v === 'object' && v ? v : { v }) }));
      }),
      { numRuns: 300 },
    );
  });

  it('random JS values (Maps, Dates, null prototypes, sparse arrays, NaN) give a well-formed result', () => {
    const anything = fc.anything({
      withBigInt: true,
      withDate: true,
      withMap: true,
      withSet: true,
      withNullPrototype: true,
      withSparseArray: true,
      withTypedArray: true,
      withBoxedValues: true,
      withObjectString: true,
    });
    fc.assert(
      fc.property(anything, anything, (a, b) => {
        expectWellFormed(loadScene(a));
        expectWellFormed(
          loadScene({ ...HEAD, layers: [{ strokes: [{ points: a, width: b }] }], b }),
        );
      }),
      { numRuns: 300 },
    );
  });

  it('scene-shaped documents with random values load or fail cleanly, and what loads is valid', () => {
    const value = fc.oneof(
      fc.jsonValue({ maxDepth: 2 }),
      fc.double(),
      fc.integer({ min: -5, max: 70 }),
      fc.constantFrom('#fff', 'wind', 'smoke', 'explosion', 's1', 'l1', PNG, null, true),
    );
    const point = fc.oneof(fc.tuple(fc.double(), fc.double()), fc.array(value, { maxLength: 4 }));
    const stroke = fc.record(
      {
        id: value,
        points: fc.oneof(fc.array(point, { maxLength: 5 }), value),
        width: value,
        color: value,
        anchors: value,
        texture: value,
      },
      { requiredKeys: ['points'] },
    );
    const brush = fc.record(
      {
        id: value,
        particle: value,
        path: fc.array(point, { maxLength: 4 }),
        size: value,
        randomness: value,
        fade: value,
      },
      { requiredKeys: ['path'] },
    );
    const layer = fc.record(
      {
        id: value,
        strokes: fc.array(stroke, { maxLength: 3 }),
        brushes: fc.array(brush, { maxLength: 2 }),
        motion: value,
        stretch: value,
      },
      { requiredKeys: [] },
    );
    const scene = fc.record(
      { layers: fc.array(layer, { maxLength: 3 }), width: value, seed: value, particles: value },
      { requiredKeys: [] },
    );
    fc.assert(
      fc.property(scene, (doc) => {
        const r = loadScene({ ...HEAD, ...doc });
        expectWellFormed(r);
        if (!r.ok) return;
        // What loads is a fixed point, and plain finite JSON data.
        expect(loadScene(r.scene)).toEqual({ ok: true, scene: r.scene, warnings: [] });
        const text = saveScene(r.scene);
        expect(text).not.toMatch(/NaN|Infinity/);
        // (through JSON on both sides: a file cannot tell -0 from 0)
        expect(JSON.parse(text)).toEqual(JSON.parse(JSON.stringify(r.scene)));
      }),
      { numRuns: 300 },
    );
  });

  it('objects whose getters throw, and Proxies, are refused with a message', () => {
    const throwing = { ...HEAD };
    Object.defineProperty(throwing, 'layers', {
      enumerable: true,
      get: () => {
        throw new Error('boom');
      },
    });
    expect(errorsOf(throwing)).toEqual([{ path: '', message: 'could not be read: boom' }]);
    const proxy = new Proxy(
      { ...HEAD },
      {
        ownKeys: () => {
          throw new Error('no keys');
        },
      },
    );
    expect(errorsOf(proxy)[0].message).toMatch(/could not be read/);
    class Doc {
      format = 'energy-brushes-scene';
      version = 1;
    }
    expect(errorsOf(new Doc())[0].message).toBe(
      'a scene file must be a plain JSON object, not a Doc',
    );
    // Objects without a prototype are plain data too.
    expect(loadScene(Object.assign(Object.create(null), HEAD)).ok).toBe(true);
  });

  it('100,000 nested arrays do not crash, as JSON text or as JS values', () => {
    const nested = '['.repeat(100_000) + ']'.repeat(100_000);
    for (const text of [
      nested,
      `{"format":"energy-brushes-scene","version":1,"x":${nested}}`,
      `{"format":"energy-brushes-scene","version":1,"layers":${nested}}`,
      `{"format":"energy-brushes-scene","version":1,"layers":[{"strokes":[{"points":${nested}}]}]}`,
    ]) {
      const r = parseSceneText(text);
      expectWellFormed(r);
      expect(r.ok).toBe(false);
    }
    let deep: unknown = [];
    for (let i = 0; i < 100_000; i++) deep = [deep];
    for (const doc of [
      deep,
      { ...HEAD, x: deep },
      { ...HEAD, layers: deep },
      { ...HEAD, layers: [{ motion: { points: deep } }] },
    ]) {
      const r = loadScene(doc);
      expectWellFormed(r);
      expect(r.ok).toBe(false);
    }
  });

  it('a 50 MB string is refused quickly wherever it is', () => {
    const huge = 'a'.repeat(50 * 1024 * 1024);
    const docs: [unknown, string][] = [
      [{ ...HEAD, layers: [{ id: huge }] }, 'layers[0].id'],
      [{ ...HEAD, background: huge }, 'background'],
      [
        withValue(fixture('design-example.json'), 'layers[1].strokes[0].texture.image', huge),
        'layers[1].strokes[0].texture.image',
      ],
      [{ ...HEAD, notes: huge }, 'notes'],
      [{ ...HEAD, format: huge }, 'format'],
      [{ ...HEAD, version: huge }, 'version'],
      [huge, ''],
    ];
    for (const [doc, path] of docs) {
      const t = performance.now();
      const errors = errorsOf(doc);
      // A guard against scanning the string in slow ways, loose enough for a loaded machine.
      expect(performance.now() - t, path).toBeLessThan(5000);
      expect(errors[0].path).toBe(path);
      expect(errors[0].message.length).toBeLessThan(300);
    }
    const text = `{"format":"energy-brushes-scene","version":1,"layers":[{"name":"${huge}"}]}`;
    const r = parseSceneText(text);
    expect(r.ok ? [] : r.errors).toEqual([
      { path: 'layers[0].name', message: `must have at most 1000 characters (has ${huge.length})` },
    ]);
  });
});

describe('parseSceneText', () => {
  it('turns corrupt JSON into a message, never a throw', () => {
    for (const text of [
      '',
      '{',
      '{"format": "energy-brushes-scene",}',
      'NaN',
      '\u0000',
      '{"a":1}}',
    ]) {
      const r = parseSceneText(text);
      expect(r.ok).toBe(false);
      if (!r.ok) {
        expect(r.errors).toHaveLength(1);
        expect(r.errors[0].path).toBe('');
        expect(r.errors[0].message).toMatch(/^not valid JSON at line 1, column \d+: /);
      }
    }
    expect(parseSceneText(42 as unknown as string)).toEqual({
      ok: false,
      errors: [{ path: '', message: 'expected the text of a file, not a number' }],
    });
  });

  it('reads numbers too big for a double as Infinity, and refuses them', () => {
    const r = parseSceneText('{"format":"energy-brushes-scene","version":1,"width":1e999}');
    expect(r).toEqual({
      ok: false,
      errors: [{ path: 'width', message: 'must be a finite number' }],
    });
  });

  it('ignores a byte-order mark', () => {
    expect(parseSceneText('\ufeff{"format":"energy-brushes-scene","version":1}').ok).toBe(true);
  });

  it('random text never throws', () => {
    fc.assert(
      fc.property(fc.string(), (text) => expectWellFormed(parseSceneText(text))),
      { numRuns: 200 },
    );
  });
});
