import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

/**
 * Import cycles inside src/ that are known today, each as its files (relative to src/,
 * sorted, joined by spaces). A new cycle, or a known one that takes in another file,
 * fails the test; a known one that is gone fails it too, so that this list stays true.
 */
const KNOWN_CYCLES: string[] = [];

const src = resolve(dirname(fileURLToPath(import.meta.url)), '../src');

function sourceFiles(dir: string, out: string[] = []): string[] {
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) sourceFiles(path, out);
    else if (/\.tsx?$/.test(entry.name) && !entry.name.endsWith('.d.ts')) out.push(path);
  }
  return out;
}

// Static imports and re-exports (type-only ones too: they tie the files together as
// much for a reader) and dynamic import('…'), of relative specifiers.
const IMPORT =
  /(?:^|[\s;])(?:import|export)\s+(?:type\s+)?(?:[\w*{}\s,$]*?\s+from\s+)?['"](\.[^'"]+)['"]/g;
const DYNAMIC = /import\(\s*['"](\.[^'"]+)['"]\s*\)/g;

/** Each file's imports of other files in src/ (a specifier with or without `.ts`). */
function importGraph(files: string[]): Map<string, string[]> {
  const known = new Set(files);
  const graph = new Map<string, string[]>();
  for (const file of files) {
    const text = readFileSync(file, 'utf8');
    const deps = new Set<string>();
    for (const pattern of [IMPORT, DYNAMIC]) {
      for (const match of text.matchAll(pattern)) {
        const base = resolve(dirname(file), match[1]);
        const target = [base, `${base}.ts`, `${base}.tsx`, join(base, 'index.ts')].find(
          (p) => known.has(p) && existsSync(p) && statSync(p).isFile(),
        );
        if (target) deps.add(target);
      }
    }
    graph.set(file, [...deps]);
  }
  return graph;
}

/** The strongly connected components with a cycle (Tarjan), each as sorted relative paths. */
function importCycles(graph: Map<string, string[]>): string[] {
  let next = 0;
  const index = new Map<string, number>();
  const low = new Map<string, number>();
  const stack: string[] = [];
  const onStack = new Set<string>();
  const cycles: string[] = [];
  const visit = (v: string): void => {
    index.set(v, next);
    low.set(v, next);
    next++;
    stack.push(v);
    onStack.add(v);
    for (const w of graph.get(v)!) {
      if (!index.has(w)) {
        visit(w);
        low.set(v, Math.min(low.get(v)!, low.get(w)!));
      } else if (onStack.has(w)) low.set(v, Math.min(low.get(v)!, index.get(w)!));
    }
    if (low.get(v) !== index.get(v)) return;
    const component: string[] = [];
    let w: string;
    do {
      w = stack.pop()!;
      onStack.delete(w);
      component.push(relative(src, w));
    } while (w !== v);
    if (component.length > 1 || graph.get(v)!.includes(v)) cycles.push(component.sort().join(' '));
  };
  for (const v of graph.keys()) if (!index.has(v)) visit(v);
  return cycles.sort();
}

describe('imports inside src/', () => {
  const files = sourceFiles(src);
  const cycles = importCycles(importGraph(files));

  it('reads the source files and their imports', () => {
    expect(files.length).toBeGreaterThan(100);
    const world = importGraph(files).get(join(src, 'core/sim/world.ts'))!;
    expect(world.map((p) => relative(src, p))).toContain('core/strokes/strokeState.ts');
  });

  it('form no cycle beyond the known ones', () => {
    expect(cycles.filter((c) => !KNOWN_CYCLES.includes(c))).toEqual([]);
  });

  it('still have every known cycle (else strike it from KNOWN_CYCLES)', () => {
    expect(KNOWN_CYCLES.filter((c) => !cycles.includes(c))).toEqual([]);
  });

  it('finds a cycle where there is one', () => {
    const a = join(src, 'a.ts');
    const b = join(src, 'b.ts');
    const c = join(src, 'c.ts');
    const graph = new Map([
      [a, [b]],
      [b, [c]],
      [c, [a]],
    ]);
    expect(importCycles(graph)).toEqual(['a.ts b.ts c.ts']);
  });
});
