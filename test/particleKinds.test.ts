import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import {
  BUILTIN_PARTICLES,
  CUSTOM_FIELD_CODE,
  PARTICLE_COLORS,
  PARTICLE_KINDS,
  kindField,
  particleKind,
  type KindField,
  type ParticleKindEntry,
} from '../src/core/format/particleKinds.ts';
import { compileBrush } from '../src/core/particles/energyBrush.ts';
import { defaultBrush, emptyScene } from '../src/core/format/sceneDefaults.ts';
import { HEX_COLOR } from '../src/core/math/parseColor.ts';
import { PARTICLE_COLORS as RENDER_COLORS } from '../src/render/index.ts';
import { PARTICLE_ICONS } from '../src/render/drawParticles.ts';
import { particleIdFor } from '../src/editor/designer/designDraft.ts';

const KINDS: readonly ParticleKindEntry[] = PARTICLE_KINDS;

/** A kind's fields, with the name its code has in the kernels: WIND; SWIRL_CCW, SWIRL_CW. */
function namedFields(k: ParticleKindEntry): [string, KindField][] {
  const name = k.id.toUpperCase();
  return k.clockwise
    ? [
        [`${name}_CCW`, k.field],
        [`${name}_CW`, k.clockwise],
      ]
    : [[name, k.field]];
}

/** `const NAME = 3;` (or `: f64 = 3`) of a kernel's source, by name. */
function codeConstants(path: string): Map<string, number> {
  const text = readFileSync(path, 'utf8');
  return new Map(
    [...text.matchAll(/^const ([A-Z_]+)(?:: f64)? = (-?\d+);/gm)].map((m) => [m[1], Number(m[2])]),
  );
}

describe('the table of particle kinds', () => {
  it('gives every kind an id, a label and a colour, none shared', () => {
    expect(new Set(KINDS.map((k) => k.id)).size).toBe(KINDS.length);
    expect(new Set(KINDS.map((k) => k.label)).size).toBe(KINDS.length);
    for (const k of KINDS) {
      expect(k.id).toMatch(/^[a-z]+$/);
      expect(k.label.length).toBeGreaterThan(0);
      expect(k.color).toMatch(HEX_COLOR);
      expect(k.id).not.toBe('custom');
    }
  });

  it('gives every field its own code, a byte apart from the custom one', () => {
    const codes = [...KINDS.flatMap(namedFields).map(([, f]) => f.code), CUSTOM_FIELD_CODE];
    expect(new Set(codes).size).toBe(codes.length);
    for (const c of codes) expect(Number.isInteger(c) && c >= 0 && c < 256).toBe(true);
  });

  it('has fields that are zero outside the unit disk and finite inside', () => {
    const v = { x: NaN, y: NaN };
    for (const [, field] of KINDS.flatMap(namedFields)) {
      for (let a = 0; a < 16; a++) {
        const t = (a / 16) * 2 * Math.PI;
        for (const r of [0, 0.3, 0.99]) {
          field.f(r * Math.cos(t), r * Math.sin(t), v);
          expect(Number.isFinite(v.x) && Number.isFinite(v.y)).toBe(true);
        }
        for (const r of [1.001, 1.5]) {
          field.f(r * Math.cos(t), r * Math.sin(t), v);
          expect(Math.abs(v.x) + Math.abs(v.y)).toBe(0);
        }
      }
    }
  });

  it("is where the kernels' field codes come from", () => {
    for (const path of ['src/core/particles/influence.ts', 'wasm/influence.ts']) {
      const consts = codeConstants(path);
      for (const [name, field] of KINDS.flatMap(namedFields)) {
        expect(consts.get(name), `${path}: ${name}`).toBe(field.code);
      }
      expect(consts.get('CUSTOM'), `${path}: CUSTOM`).toBe(CUSTOM_FIELD_CODE);
    }
  });

  it('is what the names, colours and icons derive from', () => {
    expect(BUILTIN_PARTICLES).toEqual(KINDS.map((k) => k.id));
    expect(RENDER_COLORS).toBe(PARTICLE_COLORS);
    expect(PARTICLE_COLORS).toEqual(Object.fromEntries(KINDS.map((k) => [k.id, k.color])));
    for (const k of KINDS) {
      expect(particleKind(k.id)).toBe(k);
      expect(typeof PARTICLE_ICONS[k.id as keyof typeof PARTICLE_ICONS]).toBe('function');
      // A custom particle named after a kind does not take the kind's id.
      expect(particleIdFor(k.label, new Set())).not.toBe(k.id);
    }
    expect(particleKind('custom')).toBeUndefined();
    expect(particleKind('constructor')).toBeUndefined();
  });

  it("names every kind in the schema's descriptions", () => {
    const schema = readFileSync('schema/scene.schema.json', 'utf8');
    const ids = KINDS.map((k) => k.id);
    const or = `${ids.slice(0, -1).join(', ')} or ${ids.at(-1)}`;
    expect(schema).toContain(`"${ids.join(', ')} or a custom particle id."`);
    expect(schema).toContain(`"Unique among the custom particles; not ${or}."`);
  });

  it("gives a brush its kind's colour and field, clockwise or not", () => {
    const scene = emptyScene();
    for (const k of KINDS) {
      for (const clockwise of [false, true]) {
        const doc = { ...defaultBrush('b', [[0, 0]], k.id), clockwise };
        const b = compileBrush(scene, doc, new Map());
        expect(b.kind).toBe(k.id);
        expect(b.color).toBe(k.color);
        expect(b.field).toBe(kindField(k, clockwise).code);
        expect(b.field).toBe(clockwise && k.clockwise ? k.clockwise.code : k.field.code);
      }
    }
    // A particle the scene lacks (the loader refuses it): grey, with a swirl's field.
    const lost = compileBrush(scene, defaultBrush('b', [[0, 0]], 'gone'), new Map());
    expect(lost.color).toBe('#888888');
    expect(lost.field).toBe(particleKind('swirl')!.clockwise!.code);
  });
});
