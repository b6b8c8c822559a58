/**
 * Issue 28: custom-elements.json, the manifest the package ships for editors and
 * documentation tools, says what the element has: each attribute it observes, each
 * public property and method, each event it fires and each part it exposes. The
 * element's source is read with the TypeScript compiler, so a new member or event
 * without its entry fails here.
 */
import { readFileSync } from 'node:fs';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const root = new URL('../', import.meta.url);
const SOURCE = readFileSync(
  new URL('src/player-element/EnergyBrushesPlayerElement.ts', root),
  'utf8',
);
interface Named {
  name: string;
  description?: string;
}
const manifest = JSON.parse(readFileSync(new URL('custom-elements.json', root), 'utf8'));
const element = manifest.modules[0].declarations[0] as {
  tagName: string;
  attributes: Named[];
  members: (Named & { kind: string })[];
  events: Named[];
  cssParts: Named[];
};
const names = (list: Named[]) => list.map((n) => n.name).sort();

/** The class's public members and observed attributes, from its source. */
function fromSource(): { members: string[]; observed: string[] } {
  const file = ts.createSourceFile('element.ts', SOURCE, ts.ScriptTarget.ES2022, true);
  const members = new Set<string>();
  let observed: string[] = [];
  const visit = (node: ts.Node) => {
    if (ts.isClassDeclaration(node) && node.name?.text === 'EnergyBrushesPlayerElement') {
      for (const m of node.members) {
        if (!m.name || !ts.isIdentifier(m.name)) continue; // #private
        const modifiers = ts.canHaveModifiers(m) ? (ts.getModifiers(m) ?? []) : [];
        const isStatic = modifiers.some((x) => x.kind === ts.SyntaxKind.StaticKeyword);
        const name = m.name.text;
        if (isStatic && name === 'observedAttributes' && ts.isPropertyDeclaration(m)) {
          const list = m.initializer;
          if (list && ts.isArrayLiteralExpression(list))
            observed = list.elements.filter(ts.isStringLiteral).map((e) => e.text);
        } else if (!isStatic && !name.endsWith('Callback') && !ts.isConstructorDeclaration(m)) {
          members.add(name);
        }
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(file);
  return { members: [...members].sort(), observed };
}

describe('custom-elements.json', () => {
  const source = fromSource();

  it('names the tag the entry defines', () => {
    expect(element.tagName).toBe('energy-brushes-player');
    expect(readFileSync(new URL('src/player-element/index.ts', root), 'utf8')).toContain(
      `TAG_NAME = '${element.tagName}'`,
    );
  });

  it('lists every observed attribute, and autoplay (read when a scene loads)', () => {
    expect(names(element.attributes)).toEqual([...source.observed, 'autoplay'].sort());
  });

  it("lists every public property and method of the element's class", () => {
    expect(source.members.length).toBeGreaterThan(10);
    expect(names(element.members)).toEqual(source.members);
  });

  it('lists every event the element fires', () => {
    const fired = new Set<string>();
    for (const m of SOURCE.matchAll(/new CustomEvent(?:<\w+>)?\(\s*'(\w+)'/g)) fired.add(m[1]);
    // `new CustomEvent(playing ? 'play' : 'pause')`
    for (const m of SOURCE.matchAll(/new CustomEvent\(\w+ \? '(\w+)' : '(\w+)'\)/g)) {
      fired.add(m[1]);
      fired.add(m[2]);
    }
    expect(names(element.events)).toEqual([...fired].sort());
  });

  it('lists every part of its shadow tree, each described', () => {
    const parts = new Set([...SOURCE.matchAll(/part="(\w+)"/g)].map((m) => m[1]));
    expect(names(element.cssParts)).toEqual([...parts].sort());
    for (const list of [element.attributes, element.members, element.events, element.cssParts])
      for (const entry of list) expect(entry.description, entry.name).toBeTruthy();
  });
});
