import { readdir, readFile } from 'node:fs/promises';
import { basename } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Io } from '../Io.ts';
import { UserError } from '../UserError.ts';

/** The bundled examples: `examples/*.json` at the package root. */
const EXAMPLES_DIR = fileURLToPath(new URL('../../../examples/', import.meta.url));

/**
 * `examples`: one line per bundled example, its name and description;
 * `examples NAME`: the example file itself, to save and edit.
 */
export async function examples(io: Io, name: string | undefined): Promise<void> {
  const names = await listExamples();
  if (name === undefined) {
    if (names.length === 0) {
      io.stderr.write('no bundled examples found\n');
      return;
    }
    const width = Math.max(...names.map((n) => n.length));
    for (const n of names) {
      io.stdout.write(`${n.padEnd(width)}  ${await describe(n)}\n`);
    }
    return;
  }
  const wanted = basename(name, '.json');
  if (!names.includes(wanted)) {
    const choices = names.length > 0 ? `; bundled: ${names.join(', ')}` : '';
    throw new UserError(`no example named '${name}'${choices}`);
  }
  io.stdout.write(await readFile(pathOf(wanted), 'utf8'));
}

async function listExamples(): Promise<string[]> {
  try {
    const files = await readdir(EXAMPLES_DIR);
    return files
      .filter((f) => f.endsWith('.json'))
      .map((f) => f.slice(0, -'.json'.length))
      .sort();
  } catch {
    return [];
  }
}

function pathOf(name: string): string {
  return `${EXAMPLES_DIR}${name}.json`;
}

/** The scene's `description`, else its `name`, else a count of what is in it. */
async function describe(name: string): Promise<string> {
  try {
    const scene = JSON.parse(await readFile(pathOf(name), 'utf8')) as Record<string, unknown>;
    for (const key of ['description', 'name', 'title']) {
      const value = scene[key];
      if (typeof value === 'string' && value.trim()) return oneLine(value);
    }
    const layers = Array.isArray(scene.layers)
      ? (scene.layers as { strokes?: unknown; brushes?: unknown }[])
      : [];
    const count = (key: 'strokes' | 'brushes') =>
      layers.reduce((n, l) => n + (Array.isArray(l?.[key]) ? (l[key] as unknown[]).length : 0), 0);
    return `${layers.length} layers, ${count('strokes')} strokes, ${count('brushes')} brushes`;
  } catch {
    return '(cannot be read)';
  }
}

function oneLine(text: string): string {
  return text.replace(/\s+/g, ' ').trim();
}
