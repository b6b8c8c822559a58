import * as z from 'zod';
import { numberProblem, numberSchema, type NumberRule } from './numberRule.ts';

/** One column of a list of number tuples. Optional columns come last. */
export interface Column extends NumberRule {
  optional?: boolean;
}

/**
 * A list of numbers or of number tuples: stroke points, brush paths, motion scripts,
 * custom particle fields. These hold almost all of a scene's values, and zod's general
 * tuple parsing is slow over hundreds of thousands of points, so they are checked by
 * one plain loop instead. `reference` is the same rule as an
 * ordinary zod schema: it gives the published JSON Schema, and a test checks that both
 * accept the same values.
 */
export interface ListSpec {
  /** Each element is a number under this rule… */
  number?: NumberRule;
  /** …or a tuple of these columns. */
  columns?: readonly Column[];
  min: number;
  max: number;
  /** Said of an element of the wrong shape, e.g. `must be [x, y] or [x, y, pressure]`. */
  shape: string;
  /** Plural noun for counts: `points`, `numbers`. */
  items: string;
  /** Column 0 must not decrease (motion frames). */
  nonDecreasing?: boolean;
  description?: string;
}

/** Issues reported per list before the rest are counted into one. */
const ISSUES_PER_LIST = 20;

type Payload = z.core.ParsePayload<unknown>;

export interface NumberList<T> {
  /** The fast schema used by the loader. */
  schema: z.ZodType<T[]>;
  /** The same rule as a plain zod schema: for the JSON Schema and the equivalence test. */
  reference: z.ZodType<T[]>;
  spec: ListSpec;
}

/** Build the fast schema and its reference for one kind of number list. */
export function numberList<T>(spec: ListSpec): NumberList<T> {
  return {
    schema: z.custom<T[]>().check((ctx) => checkList(ctx as Payload, spec)),
    reference: referenceSchema(spec) as unknown as z.ZodType<T[]>,
    spec,
  };
}

function referenceSchema(spec: ListSpec): z.ZodType {
  let item: z.ZodType;
  if (spec.number) item = numberSchema(spec.number);
  else {
    const cols = (spec.columns ?? []).map((c) =>
      c.optional ? numberSchema(c).optional() : numberSchema(c),
    );
    item = z.tuple(cols as unknown as [z.ZodType, ...z.ZodType[]]);
  }
  let list: z.ZodType<unknown[]> = z.array(item).min(spec.min).max(spec.max);
  if (spec.nonDecreasing) {
    list = list.refine((a) =>
      a.every((p, i) => i === 0 || (p as number[])[0] >= (a[i - 1] as number[])[0]),
    );
  }
  return spec.description ? list.describe(spec.description) : list;
}

function checkList(ctx: Payload, spec: ListSpec): void {
  const v = ctx.value;
  if (!Array.isArray(v)) {
    push(ctx, [], v === undefined ? 'is missing' : `must be an array of ${spec.items}`, v);
    return;
  }
  if (v.length < spec.min) {
    push(
      ctx,
      [],
      spec.min === 1 ? 'must not be empty' : `must have at least ${spec.min} ${spec.items}`,
      v,
    );
  }
  if (v.length > spec.max) {
    // The preflight refuses these before zod runs; kept so the schema stands alone.
    push(ctx, [], `must have at most ${spec.max} ${spec.items} (has ${v.length})`, v);
    return;
  }
  const flat = spec.number ?? null;
  const cols = spec.columns ?? [];
  const required = cols.filter((c) => !c.optional).length;
  let bad = 0;
  const report = (path: (string | number)[], message: string, input: unknown) => {
    if (bad++ < ISSUES_PER_LIST) push(ctx, path, message, input);
  };
  let prev = -Infinity;
  for (let i = 0; i < v.length; i++) {
    const el: unknown = v[i];
    if (flat) {
      if (!fits(el, flat)) report([i], numberProblem(el, flat) ?? '', el);
      continue;
    }
    if (!Array.isArray(el) || el.length < required || el.length > cols.length) {
      report([i], el === undefined ? 'is missing' : spec.shape, el);
      continue;
    }
    let ok = true;
    for (let k = 0; k < el.length; k++) {
      const x: unknown = el[k];
      if (fits(x, cols[k])) continue;
      report([i, k], numberProblem(x, cols[k]) ?? '', x);
      ok = false;
    }
    if (ok && spec.nonDecreasing) {
      const frame = el[0] as number;
      if (frame < prev) report([i, 0], `must not be less than the previous frame (${prev})`, frame);
      prev = frame;
    }
  }
  if (bad > ISSUES_PER_LIST) {
    push(ctx, [], `…and ${bad - ISSUES_PER_LIST} more bad ${spec.items} in this list`, v);
  }
  // A fresh outer array, but the tuples are the input's own: copying them was much of
  // the load time of a large scene (allocation and GC). The scene is plain data
  // that nothing mutates in place, and its input normally comes fresh from JSON.parse.
  ctx.value = v.slice();
}

/** The common case, without building a message: a number of the rule. NaN fails every comparison. */
function fits(x: unknown, r: Column): boolean {
  return (
    typeof x === 'number' &&
    (r.gt ? x > r.min : x >= r.min) &&
    x <= r.max &&
    (!r.int || Number.isInteger(x))
  );
}

function push(ctx: Payload, path: (string | number)[], message: string, input: unknown): void {
  ctx.issues.push({ code: 'custom', message, input, path });
}
