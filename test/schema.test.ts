import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { NUMBER_LISTS } from '../src/core/format/sceneSchema.ts';
import { sceneJsonSchema } from '../src/core/format/sceneJsonSchema.ts';
import {
  numberProblem,
  numberSchema,
  zodIssueMessage,
  type NumberRule,
} from '../src/core/format/numberRule.ts';
import { isCssColor } from '../src/core/format/isCssColor.ts';
import { estimateSamples } from '../src/core/load/checkSceneConsistency.ts';
import { loadScene, formatSceneError, SCENE_LIMITS } from '../src/core/load/loadScene.ts';
import { sampleStroke, SAMPLE_SPACING } from '../src/core/strokes/sampleStroke.ts';
import type { Point } from '../src/core/format/scene.ts';

const root = new URL('../', import.meta.url);
const committed = JSON.parse(readFileSync(new URL('schema/scene.schema.json', root), 'utf8'));

describe('the published JSON Schema', () => {
  it('is what the validator generates (else run `npm run schema`)', () => {
    expect(committed).toEqual(sceneJsonSchema());
  });

  it('allows additional properties on every object, since unknown fields are kept', () => {
    const objects: unknown[] = [];
    const walk = (node: unknown): void => {
      if (Array.isArray(node)) node.forEach(walk);
      else if (node && typeof node === 'object') {
        const o = node as Record<string, unknown>;
        if (o.type === 'object') objects.push(o);
        Object.values(o).forEach(walk);
      }
    };
    walk(committed);
    // scene, particle, keyframe, layer, motion, stroke, texture, brush, randomness, fades, fade
    expect(objects.length).toBeGreaterThanOrEqual(11);
    for (const o of objects)
      expect((o as { additionalProperties?: unknown }).additionalProperties).toEqual({});
  });

  it('describes the number lists as arrays of tuples, not as anything', () => {
    const stroke = committed.properties.layers.items.properties.strokes.items.properties;
    expect(stroke.points.items.prefixItems).toHaveLength(3);
    expect(stroke.points.maxItems).toBe(SCENE_LIMITS.maxPointsPerStroke);
    expect(stroke.width).toMatchObject({ exclusiveMinimum: 0, maximum: 1000, default: 3 });
  });

  it('every bundled example loads (there may be none yet)', () => {
    const dir = new URL('examples/', root);
    let files: string[];
    try {
      files = readdirSync(dir).filter((f) => f.endsWith('.json'));
    } catch {
      files = []; // no examples folder yet
    }
    const failures: string[] = [];
    for (const f of files) {
      const r = loadScene(JSON.parse(readFileSync(new URL(f, dir), 'utf8')));
      if (!r.ok) failures.push(`${f}: ${r.errors.map(formatSceneError).join('; ')}`);
    }
    expect(failures).toEqual([]);
  });
});

describe('the fast number lists agree with their plain zod schemas', () => {
  const num = fc.oneof(
    fc.double(),
    fc.integer({ min: -3, max: 3 }),
    fc.constantFrom(0, -0, 0.5, 1, 1.0001, 1e6, -1e6, 1e6 + 1, 8e4, NaN, Infinity, -Infinity),
    fc.constantFrom('1', null, undefined, true, [1], {}),
  );
  const element = fc.oneof(
    { weight: 4, arbitrary: fc.array(num, { minLength: 1, maxLength: 4 }) },
    { weight: 2, arbitrary: num },
  );
  const list = fc.oneof(
    fc.array(element, { maxLength: 12 }),
    fc.array(num, { minLength: 6, maxLength: 12 }),
    fc.constantFrom(null, 'points', {}, undefined),
  );
  for (const l of NUMBER_LISTS) {
    const name = l.spec.description ?? l.spec.shape;
    it(`accept the same values: ${name}`, () => {
      fc.assert(
        fc.property(list, (v) => {
          // Zod lets an optional tuple element be an explicit `undefined`; the fast check
          // refuses it, as saving would write null there. JSON cannot hold it anyway.
          fc.pre(!(Array.isArray(v) && v.some((p) => Array.isArray(p) && p.includes(undefined))));
          const fast = l.schema.safeParse(v);
          const ref = l.reference.safeParse(v);
          expect(fast.success).toBe(ref.success);
          if (fast.success && ref.success) expect(fast.data).toEqual(ref.data);
        }),
        { numRuns: 400 },
      );
    });
  }

  it('word number problems as the zod error map does', () => {
    const rule = fc.record({
      min: fc.constantFrom(-1000, -1, 0, 1, 2),
      max: fc.constantFrom(1, 64, 1000, 1e6),
      gt: fc.boolean(),
      int: fc.boolean(),
    });
    fc.assert(
      fc.property(rule, num, (r: NumberRule, v) => {
        const res = numberSchema(r).safeParse(v, { error: zodIssueMessage });
        const mine = numberProblem(v, r);
        expect(res.success).toBe(mine === null);
        if (!res.success) expect(res.error.issues[0].message).toBe(mine);
      }),
      { numRuns: 500 },
    );
  });
});

describe('colours', () => {
  const good = [
    '#fff',
    '#FFFA',
    '#1d4ed8',
    '#1d4ed880',
    'rgb(29, 78, 216)',
    'rgba(29, 78, 216, 0.5)',
    'rgb(29 78 216)',
    'rgb(29 78 216 / 50%)',
    'rgb(10%, 20%, 30%)',
    'hsl(220, 80%, 50%)',
    'hsla(220deg 80% 50% / 0.3)',
    'hsl(0.5turn 50% 50%)',
    'navy',
    'RebeccaPurple',
    'transparent',
    ' red ',
  ];
  const bad = [
    '',
    '#12',
    '#12345',
    '#ggg',
    'bluish',
    'rgb(1, 2)',
    'rgb(1 2 3 4)',
    'rgb(a, b, c)',
    'url(x)',
    'red;',
    'hsl(1 2 3) x',
    'rgb(1,2,3',
    'color(srgb 1 0 0)',
  ];

  it.each(good)('accepts %j', (c) => expect(isCssColor(c)).toBe(true));
  it.each(bad)('refuses %j', (c) => expect(isCssColor(c)).toBe(false));

  it('the JSON Schema pattern is never stricter than the loader', () => {
    const pattern = new RegExp(committed.properties.background.pattern);
    for (const c of good) expect(c).toMatch(pattern);
    fc.assert(
      fc.property(fc.string({ maxLength: 30 }), (s) => {
        if (isCssColor(s)) expect(s).toMatch(pattern);
      }),
    );
  });
});

describe('the sample budget', () => {
  it('uses the spacing the simulation samples at', () => {
    expect(SCENE_LIMITS.sampleSpacing).toBe(SAMPLE_SPACING);
  });

  it('estimates the initial samples of a stroke within one of what sampling makes', () => {
    const coord = fc.double({ min: -2000, max: 2000, noNaN: true });
    const points = fc.array(fc.tuple(coord, coord), { minLength: 1, maxLength: 30 });
    fc.assert(
      fc.property(points, fc.boolean(), (pts, closed) => {
        const actual = sampleStroke(pts as Point[], closed).u.length;
        expect(Math.abs(estimateSamples(pts, closed) - actual)).toBeLessThanOrEqual(1);
      }),
      { numRuns: 300 },
    );
  });
});

describe('a scene file naming its JSON Schema in `$schema` (issue 28)', () => {
  const scene = {
    $schema: './node_modules/energy-brushes/schema/scene.schema.json',
    format: 'energy-brushes-scene',
    version: 2,
    layers: [],
  };

  it('is allowed by the published schema, as a string', () => {
    expect(committed.properties.$schema.type).toBe('string');
    expect(committed.required ?? []).not.toContain('$schema');
  });

  it('loads, keeps it, and saves it first, as editors expect', async () => {
    const { saveScene } = await import('../src/core/load/loadScene.ts');
    const r = loadScene(scene);
    if (!r.ok) throw new Error(r.errors.map(formatSceneError).join('\n'));
    expect(r.warnings).toEqual([]);
    expect(r.scene.$schema).toBe(scene.$schema);
    expect(Object.keys(JSON.parse(saveScene(r.scene)))[0]).toBe('$schema');
  });

  it('loads a version 1 file with it through the migration, keeping it', () => {
    const r = loadScene({ ...scene, version: 1 });
    expect(r.ok && r.scene.$schema).toBe(scene.$schema);
  });

  it('plays the same with or without it', async () => {
    const { compile, step, frameOf } = await import('../src/core/index.ts');
    const example = JSON.parse(readFileSync(new URL('examples/smoke.json', root), 'utf8'));
    const positions = (doc: unknown) => {
      const r = loadScene(doc);
      if (!r.ok) throw new Error('does not load');
      const world = compile(r.scene);
      for (let i = 0; i < 30; i++) step(world);
      return frameOf(world).layers.flatMap((l) =>
        l.strokes.map((s) => Array.from(s.xy.subarray(0, 2 * s.count))),
      );
    };
    expect(positions({ $schema: scene.$schema, ...example })).toEqual(positions(example));
  });

  it('refuses one that is not a string, at its path', () => {
    const r = loadScene({ ...scene, $schema: 42 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].path).toBe('$schema');
  });
});
