import type * as z from 'zod';
import { SCENE_LIMITS as L } from '../format/sceneLimits.ts';
import { formatPath, type SceneError } from '../format/sceneError.ts';
import {
  BrushSchema,
  FadeSchema,
  FadesSchema,
  ForceSchema,
  KeyframeSchema,
  LayerSchema,
  MotionSchema,
  ParticleSchema,
  RandomnessSchema,
  SceneSchema,
  StrokeSchema,
  TextureSchema,
} from '../format/sceneSchema.ts';

type Path = (string | number)[];

export interface Preflight {
  /** A copy of the input: fresh objects along the known structure, unknown fields deep-copied. */
  doc: Record<string, unknown>;
  /** Refusals: over a count or size limit, or not JSON data. Zod is not run when there are any. */
  errors: SceneError[];
  /** Errors beyond the ones kept. */
  more: number;
  warnings: SceneError[];
}

/** How the preflight walks one kind of object: its own fields, and which of them nest. */
interface Kind {
  keys: ReadonlySet<string>;
  objects?: Record<string, Kind>;
  lists?: Record<string, ListRule>;
}

interface ListRule {
  max: number;
  items: string;
  /** Elements are objects of this kind (else numbers or tuples, left to the schema). */
  of?: Kind;
  /** Added to a scene-wide total. */
  total?: 'points' | 'fieldValues';
}

const keysOf = (s: z.ZodObject) => new Set(Object.keys(s.shape));

const FADE: Kind = { keys: keysOf(FadeSchema) };
const FADES: Kind = {
  keys: keysOf(FadesSchema),
  objects: { interval: FADE, speed: FADE, strength: FADE, size: FADE },
};
const RANGES: ListRule = { max: L.maxRangesPerStroke, items: 'ranges' };
const STROKE: Kind = {
  keys: keysOf(StrokeSchema),
  objects: { texture: { keys: keysOf(TextureSchema) } },
  lists: {
    points: { max: L.maxPointsPerStroke, items: 'points', total: 'points' },
    anchors: RANGES,
    rigid: RANGES,
  },
};
const BRUSH: Kind = {
  keys: keysOf(BrushSchema),
  objects: { randomness: { keys: keysOf(RandomnessSchema) }, fade: FADES },
  lists: { path: { max: L.maxBrushPathPoints, items: 'points', total: 'points' } },
};
const FORCE: Kind = {
  keys: keysOf(ForceSchema),
  lists: { path: { max: L.maxBrushPathPoints, items: 'points', total: 'points' } },
};
const LAYER: Kind = {
  keys: keysOf(LayerSchema),
  objects: {
    motion: {
      keys: keysOf(MotionSchema),
      lists: { points: { max: L.maxMotionPoints, items: 'points', total: 'points' } },
    },
  },
  lists: {
    strokes: { max: L.maxStrokesPerLayer, items: 'strokes', of: STROKE },
    brushes: { max: L.maxBrushesPerLayer, items: 'brushes', of: BRUSH },
    forces: { max: L.maxForcesPerLayer, items: 'forces', of: FORCE },
  },
};
const PARTICLE: Kind = {
  keys: keysOf(ParticleSchema),
  lists: {
    keyframes: {
      max: L.maxKeyframes,
      items: 'keyframes',
      of: {
        keys: keysOf(KeyframeSchema),
        lists: {
          field: { max: 2 * L.maxResolution ** 2, items: 'numbers', total: 'fieldValues' },
        },
      },
    },
  },
};
const SCENE: Kind = {
  keys: keysOf(SceneSchema),
  lists: {
    layers: { max: L.maxLayers, items: 'layers', of: LAYER },
    particles: { max: L.maxParticles, items: 'particles', of: PARTICLE },
  },
};

/** Plain data as JSON.parse makes it: no class instances, no Dates, Maps or Proxies of them. */
export function isPlainObject(v: unknown): v is Record<string, unknown> {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) return false;
  const proto: unknown = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
}

/**
 * The cheap checks that must come before zod: counts of every array (zod would walk
 * a ten-million-element array before noticing it is too long), totals across the
 * scene, and that unknown fields are JSON data of bounded depth and size (they are
 * written back by `saveScene`, which must not meet a cycle, a function or NaN).
 * It also copies the input's objects and unknown fields, so the loaded scene shares
 * no object with the caller's (only the number tuples, see numberList.ts), and drops
 * `__proto__` keys, which would otherwise set an object's prototype when copied.
 */
export function preflightScene(input: Record<string, unknown>): Preflight {
  const ctx = new Walk();
  const doc = ctx.object(input, SCENE, []);
  if (ctx.points > L.maxTotalPoints) {
    ctx.error(
      [],
      `holds ${ctx.points} points in strokes, brush paths and motion scripts; at most ${L.maxTotalPoints} are allowed`,
    );
  }
  if (ctx.fieldValues > L.maxTotalFieldValues) {
    ctx.error(
      ['particles'],
      `hold ${ctx.fieldValues} field numbers in all; at most ${L.maxTotalFieldValues} are allowed`,
    );
  }
  return { doc, errors: ctx.errors, more: ctx.more, warnings: ctx.warnings };
}

class Walk {
  errors: SceneError[] = [];
  warnings: SceneError[] = [];
  more = 0;
  points = 0;
  fieldValues = 0;
  /** What unknown fields may still hold, in `maxExtraSize` units. */
  budget: number = L.maxExtraSize;
  overBudget = false;

  error(path: Path, message: string): void {
    if (this.errors.length <= L.maxErrors) this.errors.push({ path: formatPath(path), message });
    else this.more++;
  }

  warn(path: Path, message: string): void {
    if (this.warnings.length < L.maxErrors) this.warnings.push({ path: formatPath(path), message });
  }

  object(obj: Record<string, unknown>, kind: Kind, path: Path): Record<string, unknown> {
    const out: Record<string, unknown> = {};
    for (const key of Object.keys(obj)) {
      const value = obj[key];
      const at = [...path, key];
      if (key === '__proto__') {
        this.warn(at, 'dropped: this key name is not allowed');
        continue;
      }
      if (!kind.keys.has(key)) {
        // `undefined` is how a JS object says "absent"; JSON has no such value.
        if (value !== undefined) out[key] = this.extra(value, at, 0);
        continue;
      }
      const sub = kind.objects?.[key];
      const list = kind.lists?.[key];
      if (sub && isPlainObject(value)) out[key] = this.object(value, sub, at);
      else if (list && Array.isArray(value)) out[key] = this.list(value, list, at);
      else if (isForeignObject(value)) this.error(at, notJson(value));
      // Anything else of the wrong type is the schema's to report.
      else out[key] = value;
    }
    return out;
  }

  list(arr: unknown[], rule: ListRule, path: Path): unknown[] {
    const n = arr.length;
    if (n > rule.max) {
      this.error(path, `has ${n} ${rule.items}; at most ${rule.max} are allowed`);
      return [];
    }
    if (rule.total) this[rule.total] += n;
    if (!rule.of) return arr; // number lists: their schema copies and checks each element
    const out: unknown[] = new Array(n);
    for (let i = 0; i < n; i++) {
      const el: unknown = arr[i];
      if (isPlainObject(el)) out[i] = this.object(el, rule.of, [...path, i]);
      else if (isForeignObject(el)) this.error([...path, i], notJson(el));
      else out[i] = el;
    }
    return out;
  }

  /** A JSON-clean deep copy of an unknown field's value, or an error. */
  extra(v: unknown, path: Path, depth: number): unknown {
    if (this.overBudget) return null;
    switch (typeof v) {
      case 'string':
        return this.spend(v.length + 2, path) ? v : null;
      case 'number':
        if (!Number.isFinite(v)) this.error(path, 'must be a finite number');
        return this.spend(8, path) ? v : null;
      case 'boolean':
        return this.spend(4, path) ? v : null;
      case 'object':
        break;
      default:
        this.error(
          path,
          `must be JSON data, not ${v === undefined ? 'undefined' : `a ${typeof v}`}`,
        );
        return null;
    }
    if (v === null) return this.spend(4, path) ? v : null;
    if (depth >= L.maxExtraDepth) {
      this.error(path, `is nested too deeply (unknown fields may nest ${L.maxExtraDepth} levels)`);
      return null;
    }
    if (Array.isArray(v)) {
      if (!this.spend(4 + v.length * 4, path)) return null;
      const out: unknown[] = new Array(v.length);
      for (let i = 0; i < v.length && !this.overBudget; i++)
        out[i] = this.extra(v[i], [...path, i], depth + 1);
      return out;
    }
    if (!isPlainObject(v)) {
      this.error(path, notJson(v));
      return null;
    }
    const out: Record<string, unknown> = {};
    for (const key of Object.keys(v)) {
      const value = v[key];
      if (key === '__proto__') {
        this.warn([...path, key], 'dropped: this key name is not allowed');
        continue;
      }
      if (value === undefined) continue;
      if (!this.spend(key.length + 3, path)) return null;
      out[key] = this.extra(value, [...path, key], depth + 1);
      if (this.overBudget) break;
    }
    return out;
  }

  spend(cost: number, path: Path): boolean {
    this.budget -= cost;
    if (this.budget >= 0) return true;
    if (!this.overBudget) {
      this.overBudget = true;
      this.error(
        path,
        `unknown fields hold too much data (more than ${L.maxExtraSize} characters' worth in all)`,
      );
    }
    return false;
  }
}

/** An object JSON could not have made: a Date, a Map, a class instance. */
function isForeignObject(v: unknown): boolean {
  return (
    (typeof v === 'object' && v !== null && !Array.isArray(v) && !isPlainObject(v)) ||
    typeof v === 'function'
  );
}

function notJson(v: unknown): string {
  const tag = typeof v === 'function' ? 'a function' : Object.prototype.toString.call(v);
  return `must be plain JSON data, not ${tag}`;
}
