import { UserError } from './UserError.ts';

/** A whole number flag: `--frames 120`. */
export function parseIntegerFlag(name: string, value: string, min: number, max = 1e7): number {
  const n = Number(value);
  if (value.trim() === '' || !Number.isInteger(n) || n < min) {
    throw new UserError(`--${name} must be a whole number of at least ${min}, got '${value}'`);
  }
  if (n > max) throw new UserError(`--${name} must be at most ${max}, got '${value}'`);
  return n;
}

/** A positive number flag: `--scale 1.5`. */
export function parsePositiveFlag(name: string, value: string, max: number): number {
  const n = Number(value);
  if (value.trim() === '' || !Number.isFinite(n) || n <= 0 || n > max) {
    throw new UserError(`--${name} must be a number above 0 and at most ${max}, got '${value}'`);
  }
  return n;
}

/** A number flag within [min, max]: `--fps 12.5`. */
export function parseRangeFlag(name: string, value: string, min: number, max: number): number {
  const n = Number(value);
  if (value.trim() === '' || !Number.isFinite(n) || n < min || n > max) {
    throw new UserError(`--${name} must be a number from ${min} to ${max}, got '${value}'`);
  }
  return n;
}

/**
 * util.parseArgs refuses `--frames -3` as "ambiguous" (is -3 a flag?). Joining a
 * value-taking flag with a following negative number lets the flag's own check
 * say what is wrong with it.
 */
export function joinNegativeValues(
  args: readonly string[],
  valueFlags: ReadonlySet<string>,
): string[] {
  const out: string[] = [];
  for (let i = 0; i < args.length; i++) {
    const a = args[i];
    const next = args[i + 1];
    if (valueFlags.has(a) && next !== undefined && /^-(\d|\.\d)/.test(next)) {
      out.push(`${a}=${next}`);
      i++;
    } else {
      out.push(a);
    }
  }
  return out;
}
