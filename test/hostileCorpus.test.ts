import { describe, expect, it } from 'vitest';
import { hostileCorpus, type HostileFile } from './support/hostileCorpus.ts';
import { tryHostileFile } from './support/tryHostileFile.ts';

/*
 * Issue 15 item 8: the hostile corpus (generated, test/support/hostileCorpus.ts)
 * through the loader, one step and one drawn frame. Nothing throws; every refusal
 * names where (a JSON path, or a line and column for text that is not JSON); what is
 * accepted steps and draws within the cost model's memory bound. The light files all,
 * and the first heavy file of each class (scripts/hostile-corpus.ts runs them all).
 * Bounded by memory, not time: the machine may be busy.
 */
const ONE_GB = 1024 ** 3;

/** C0 and C1 controls, DEL and U+202E (right-to-left override): what must not reach a terminal raw. */
function hasControls(s: string): boolean {
  return [...s].some((c) => {
    const n = c.codePointAt(0)!;
    return n < 0x20 || (n >= 0x7f && n <= 0x9f) || n === 0x202e;
  });
}

function selection(): HostileFile[] {
  const heavySeen = new Set<string>();
  const out: HostileFile[] = [];
  for (const f of hostileCorpus()) {
    if (f.heavy) {
      if (heavySeen.has(f.kind)) continue;
      heavySeen.add(f.kind);
    }
    out.push(f);
  }
  return out;
}

const files = selection();
const kinds = [...new Set(files.map((f) => f.kind))];

describe('the hostile corpus', () => {
  it('has every class of issue 15', () => {
    expect(kinds.length).toBeGreaterThanOrEqual(16);
    expect(files.length).toBeGreaterThan(300);
  });

  for (const kind of kinds) {
    it(`${kind}: refused with a path, or loaded, stepped and drawn within bounds`, async () => {
      for (const f of files.filter((x) => x.kind === kind)) {
        const o = await tryHostileFile(f, 1);
        const label = `${f.kind} / ${f.name}`;
        if (!o.accepted) {
          expect(o.located, `${label}: ${o.messages.join(' | ')}`).toBe(true);
          expect(o.messages.length, label).toBeGreaterThan(0);
          // One line per message, no raw control characters (issue 15 item 7).
          for (const m of o.messages) expect(hasControls(m), `${label}: ${m}`).toBe(false);
        }
        expect(o.memoryBytes, label).toBeLessThan(ONE_GB);
      }
    }, 300_000);
  }

  it('the bombs, the parked brushes, the long winds and the worst custom particles are refused; the typo warns', async () => {
    const byName = new Map(files.map((f) => [f.name, f]));
    for (const name of [
      'PNG 30000×30000',
      'PNG 100000×2000',
      '64 layers × 1000 brushes, speed 0.001',
      '100 winds × 10,000 points',
      '4 particles, 61 key-frames of 64×64 each',
      '10,000 short strokes',
    ]) {
      const f = byName.get(name) ?? [...hostileCorpus()].find((x) => x.name === name)!;
      const o = await tryHostileFile(f, 1);
      expect(o.accepted, name).toBe(false);
      expect(o.located, name).toBe(true);
    }
    const typo = await tryHostileFile(byName.get('water, one y ×1000')!, 1);
    expect(typo.accepted).toBe(true);
    expect(typo.warnings.join('\n')).toMatch(/stroke "water3" reaches/);
  }, 300_000);
});
