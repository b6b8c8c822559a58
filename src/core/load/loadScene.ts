/**
 * Reading and writing scene files (docs/ARCHITECTURE.md §3). Loading is tolerant and honest: the
 * input is `unknown`; missing fields get their defaults; unknown fields are kept and
 * written back; what cannot be repaired is reported, every error with its JSON path;
 * nothing throws, whatever the input.
 *
 * The stages, in order (each stops the load if it finds errors):
 *  1. the input is a JSON object whose `format` says it is ours, else nothing more is
 *     said (a file of some other kind would only give noise);
 *  2. `version`: missing or not an integer → error (the version decides how the rest
 *     is read, so it is not guessed); newer than this tool reads → refused; older →
 *     migrated through the numbered steps of `migrations.ts`;
 *  3. `preflightScene`: counts and sizes within `SCENE_LIMITS`, unknown fields plain
 *     JSON data; the input's objects are copied, so the scene does not share them;
 *  4. the zod schema (types, ranges, defaults) and `checkSceneConsistency` (unique ids,
 *     particle references, the sample budget), reported together;
 *  5. missing layer, stroke and brush ids are generated, with a warning each: the
 *     first free `l1, l2, …`, `s1, …`, `b1, …` in document order, so the same file
 *     always gets the same ids. Custom particles must have ids (brushes refer to them);
 *  6. warnings for what loads but is likely a mistake (strokes far outside the canvas),
 *     and the cost model (sceneCost.ts): a scene too heavy to step is refused, a heavy
 *     one warned of.
 */
import { SCENE_FORMAT, SCENE_VERSION, type Scene } from '../format/scene.ts';
import { SCENE_LIMITS } from '../format/sceneLimits.ts';
import { capErrors, describeValue, formatPath, type SceneError } from '../format/sceneError.ts';
import { MIGRATIONS, migrateScene, type Migration } from '../format/migrations.ts';
import { isPlainObject, preflightScene } from './preflightScene.ts';
import { SceneSchema, type ParsedScene } from '../format/sceneSchema.ts';
import { zodIssueMessage } from '../format/numberRule.ts';
import { checkSceneConsistency } from './checkSceneConsistency.ts';
import { describeJsonError } from './jsonSyntaxError.ts';
import { printable } from '../format/printable.ts';
import { strokesFarOutside } from './strokesFarOutside.ts';
import { costMessages, sceneCost } from './sceneCost.ts';

export type { SceneError } from '../format/sceneError.ts';

export type LoadResult =
  { ok: true; scene: Scene; warnings: SceneError[] } | { ok: false; errors: SceneError[] };

/** Validate and normalise an unknown value into a Scene; never throws. */
export function loadScene(input: unknown): LoadResult {
  return loadSceneWith(input, MIGRATIONS);
}

/** `loadScene` with another list of migration steps: for testing the mechanism. */
export function loadSceneWith(input: unknown, migrations: readonly Migration[]): LoadResult {
  try {
    return load(input, migrations);
  } catch (e) {
    // Only hostile JS objects get here (a getter or Proxy that throws); JSON cannot.
    return refuse([{ path: '', message: `could not be read: ${errorText(e)}` }]);
  }
}

/** JSON text → loadScene; a syntax error becomes a SceneError at path ''. */
export function parseSceneText(text: string): LoadResult {
  if (typeof text !== 'string') {
    return refuse([
      { path: '', message: `expected the text of a file, not ${describeValue(text)}` },
    ]);
  }
  let value: unknown;
  try {
    // Editors on Windows may save a byte-order mark, which JSON.parse rejects.
    value = JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  } catch (e) {
    return refuse([{ path: '', message: describeJsonError(text, e) }]);
  }
  return loadScene(value);
}

/**
 * The scene as JSON text, unknown fields included. Indented, except that arrays of
 * plain values stay on one line (`[100, 400]`), so a stroke is a point per line
 * instead of three lines per number.
 */
export function saveScene(scene: Scene): string {
  return (toJson(scene, '') ?? 'null') + '\n';
}

/** `layers[0].width: must be a positive number` */
export function formatSceneError(e: SceneError): string {
  return e.path ? `${e.path}: ${e.message}` : e.message;
}

function load(input: unknown, migrations: readonly Migration[]): LoadResult {
  if (!isPlainObject(input)) {
    const kind = typeof input === 'object' && input !== null && !Array.isArray(input);
    const name: unknown = kind ? input.constructor?.name : undefined;
    const message =
      typeof name === 'string' && name
        ? `a scene file must be a plain JSON object, not a ${name.slice(0, 80)}`
        : `a scene file must be a JSON object, not ${describeValue(input)}`;
    return refuse([{ path: '', message }]);
  }
  const format = input.format;
  if (format !== SCENE_FORMAT) {
    const found = format === undefined ? 'is missing' : `is ${show(format)}`;
    return refuse([
      {
        path: 'format',
        message: `${found}: this is not an Energy Brushes scene file (it must say "format": "${SCENE_FORMAT}")`,
      },
    ]);
  }
  const version = input.version;
  if (version === undefined) {
    return refuse([
      { path: 'version', message: `is missing (this tool writes version ${SCENE_VERSION})` },
    ]);
  }
  if (typeof version !== 'number' || !Number.isInteger(version)) {
    return refuse([{ path: 'version', message: `must be a whole number, not ${show(version)}` }]);
  }
  if (version > SCENE_VERSION) {
    return refuse([
      {
        path: 'version',
        message: `made by a newer version of Energy Brushes (version ${version}); this one reads up to version ${SCENE_VERSION}`,
      },
    ]);
  }
  let doc: Record<string, unknown> = input;
  if (version < SCENE_VERSION) {
    const migrated = migrateScene(input, version, migrations);
    if (!migrated.ok) return refuse(capErrors(migrated.errors));
    doc = migrated.doc;
  }

  const pre = preflightScene(doc);
  if (pre.errors.length > 0) return refuse(capErrors(pre.errors, pre.more));

  const parsed = SceneSchema.safeParse(pre.doc, { error: zodIssueMessage });
  const errors: SceneError[] = parsed.success
    ? []
    : parsed.error.issues.map((i) => ({ path: formatPath(i.path), message: i.message }));
  errors.push(...checkSceneConsistency(pre.doc));
  if (!parsed.success || errors.length > 0) return refuse(capErrors(errors));

  const warnings = [...pre.warnings];
  const scene = fillIds(parsed.data, warnings);
  warnings.push(...strokesFarOutside(scene));
  const cost = costMessages(sceneCost(scene));
  if (cost.errors.length > 0) return refuse(cost.errors);
  warnings.push(...cost.warnings);
  return { ok: true, scene, warnings: capErrors(warnings) };
}

/** Give missing ids and names, in document order (see the file comment). */
function fillIds(parsed: ParsedScene, warnings: SceneError[]): Scene {
  const used = new Set<string>();
  for (const layer of parsed.layers) {
    if (layer.id !== undefined) used.add(`l:${layer.id}`);
    for (const s of layer.strokes) if (s.id !== undefined) used.add(`s:${s.id}`);
    for (const b of layer.brushes) if (b.id !== undefined) used.add(`b:${b.id}`);
    for (const f of layer.forces) if (f.id !== undefined) used.add(`f:${f.id}`);
  }
  const counters: Record<string, number> = { l: 1, s: 1, b: 1, f: 1 };
  const fresh = (prefix: 'l' | 's' | 'b' | 'f'): string => {
    let n = counters[prefix];
    while (used.has(`${prefix}:${prefix}${n}`)) n++;
    counters[prefix] = n + 1;
    used.add(`${prefix}:${prefix}${n}`);
    return `${prefix}${n}`;
  };
  // Rebuilt with the id (and name) first, where a file written by the editor has them.
  const withId = <T extends { id?: string }>(
    obj: T,
    prefix: 'l' | 's' | 'b' | 'f',
    path: string,
  ) => {
    const { id, ...rest } = obj;
    if (id !== undefined) return { id, ...rest };
    const given = fresh(prefix);
    warnings.push({ path: `${path}.id`, message: `was missing; given ${JSON.stringify(given)}` });
    return { id: given, ...rest };
  };
  const layers = parsed.layers.map((layer, i) => {
    const path = `layers[${i}]`;
    const { id, name, ...rest } = withId(layer, 'l', path);
    return {
      id,
      name: name ?? `Layer ${i + 1}`,
      ...rest,
      strokes: layer.strokes.map((s, j) => withId(s, 's', `${path}.strokes[${j}]`)),
      brushes: layer.brushes.map((b, j) => withId(b, 'b', `${path}.brushes[${j}]`)),
      forces: layer.forces.map((f, j) => withId(f, 'f', `${path}.forces[${j}]`)),
    };
  });
  const particles = parsed.particles.map(({ id, name, ...rest }) => ({
    id,
    name: name ?? id,
    ...rest,
  }));
  return { ...parsed, particles, layers } as Scene;
}

function refuse(errors: SceneError[]): LoadResult {
  return { ok: false, errors };
}

/** A found value for a message: a string quoted and cut short, else its kind. */
function show(v: unknown): string {
  // JSON.stringify escapes C0 controls but not DEL, C1 or bidi controls.
  if (typeof v === 'string')
    return printable(JSON.stringify(v.length > 80 ? v.slice(0, 80) + '…' : v));
  if (typeof v === 'number') return String(v);
  return describeValue(v);
}

function errorText(e: unknown): string {
  try {
    return e instanceof Error ? e.message : String(e);
  } catch {
    return 'unknown error';
  }
}

/** JSON.stringify's rules (undefined fields dropped, in arrays null), with the layout above. */
function toJson(v: unknown, indent: string): string | undefined {
  if (v === null || typeof v !== 'object') return JSON.stringify(v);
  const inner = indent + '  ';
  if (Array.isArray(v)) {
    if (v.length === 0) return '[]';
    if (v.every((x) => x === null || typeof x !== 'object')) {
      return `[${v.map((x) => JSON.stringify(x) ?? 'null').join(', ')}]`;
    }
    const items = v.map((x) => inner + (toJson(x, inner) ?? 'null'));
    return `[\n${items.join(',\n')}\n${indent}]`;
  }
  const entries: string[] = [];
  for (const [key, value] of Object.entries(v)) {
    const s = toJson(value, inner);
    if (s !== undefined) entries.push(`${inner}${JSON.stringify(key)}: ${s}`);
  }
  return entries.length === 0 ? '{}' : `{\n${entries.join(',\n')}\n${indent}}`;
}

/** The limits, re-exported beside the loader that enforces them. */
export { SCENE_LIMITS };
