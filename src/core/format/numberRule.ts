import * as z from 'zod';
import { describeValue } from './sceneError.ts';

/**
 * The allowed values of one numeric field: finite, within [min, max] (or (min, max]
 * with `gt`), optionally an integer. One rule makes both the zod schema (and so the
 * published JSON Schema) and the hand-written check of the big number lists, so
 * the two agree; `numberProblem` words the same messages as `zodIssueMessage`.
 */
export interface NumberRule {
  min: number;
  max: number;
  /** The minimum itself is excluded: `> min`. */
  gt?: boolean;
  int?: boolean;
}

/** The zod schema of a rule; checks in the order `numberProblem` reports them. */
export function numberSchema(r: NumberRule): z.ZodNumber {
  let s = z.number();
  s = r.gt ? s.gt(r.min) : s.min(r.min);
  s = s.max(r.max);
  return r.int ? s.int() : s;
}

/** Why `v` breaks the rule, or null when it does not. */
export function numberProblem(v: unknown, r: NumberRule): string | null {
  if (typeof v !== 'number') return v === undefined ? 'is missing' : notA('a number', v);
  if (!Number.isFinite(v)) return 'must be a finite number';
  if (r.gt ? v <= r.min : v < r.min) return tooSmall(r.min, !r.gt);
  if (v > r.max) return `must be at most ${r.max}`;
  if (r.int && !Number.isInteger(v)) return 'must be an integer';
  return null;
}

function tooSmall(min: number, inclusive: boolean): string {
  if (inclusive) return `must be at least ${min}`;
  return min === 0 ? 'must be a positive number' : `must be greater than ${min}`;
}

function notA(what: string, v: unknown): string {
  return `must be ${what}, not ${describeValue(v)}`;
}

const EXPECTED: Record<string, string> = {
  number: 'a number',
  int: 'an integer',
  string: 'a string',
  boolean: 'true or false',
  object: 'an object',
  array: 'an array',
  tuple: 'an array',
  null: 'null',
};

/** Minimal view of zod's raw issue: the fields the messages use. */
interface RawIssue {
  code: string;
  input?: unknown;
  expected?: string;
  origin?: string;
  minimum?: number | bigint;
  maximum?: number | bigint;
  inclusive?: boolean;
  values?: readonly unknown[];
  message?: string;
}

/**
 * The loader's words for a zod issue ("must be a positive number"), passed to
 * `safeParse` as its error map so no global zod configuration is touched.
 */
export function zodIssueMessage(iss: RawIssue): string {
  const input = iss.input;
  switch (iss.code) {
    case 'invalid_type':
      if (input === undefined) return 'is missing';
      if (iss.expected === 'int') return 'must be an integer';
      if (iss.expected === 'number' && typeof input === 'number') return 'must be a finite number';
      return notA(EXPECTED[iss.expected ?? ''] ?? String(iss.expected), input);
    case 'too_small': {
      const min = Number(iss.minimum);
      if (iss.origin === 'number') return tooSmall(min, iss.inclusive !== false);
      if (iss.origin === 'string')
        return min === 1 ? 'must not be empty' : `must have at least ${min} characters`;
      return `must have at least ${min} item${min === 1 ? '' : 's'}`;
    }
    case 'too_big': {
      const max = Number(iss.maximum);
      if (iss.origin === 'number') return `must be at most ${max}`;
      if (iss.origin === 'string') {
        const n = typeof input === 'string' ? ` (has ${input.length})` : '';
        return `must have at most ${max} characters${n}`;
      }
      const n = Array.isArray(input) ? ` (has ${input.length})` : '';
      return `must have at most ${max} items${n}`;
    }
    case 'invalid_value': {
      const values = (iss.values ?? []).map((v) => JSON.stringify(v)).join(' or ');
      return `must be ${values}`;
    }
    default:
      return iss.message ?? 'is not valid';
  }
}
