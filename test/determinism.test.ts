import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { compile, frameOf, parseSceneText, step, type World } from '../src/core/index.ts';

/**
 * Same document + same seed ⇒ the same frames, bit for bit. Each example runs
 * FRAMES steps twice; both runs must hash alike, and match the hash recorded in
 * test/fixtures/example-hashes.json (so a change that alters the method's numbers
 * is noticed; regenerate with UPDATE_HASHES=1 when the change is intended).
 */
const FRAMES = 300;
const HASHES = 'test/fixtures/example-hashes.json';

/** FNV-1a over the exact bits of every sample and particle position. */
function hashWorld(w: World): string {
  const f = frameOf(w);
  let h = 0x811c9dc5;
  const mix = (v: number) => {
    const bits = new Uint32Array(Float64Array.of(v).buffer);
    for (const b of bits) {
      h ^= b;
      h = Math.imul(h, 0x01000193) >>> 0;
    }
  };
  for (const l of f.layers) {
    for (const s of l.strokes) {
      mix(s.count);
      for (const v of s.xy) mix(v);
      // Colour state, once particles tint the stroke (absent, it leaves the hash as it was).
      if (s.tint) for (const v of s.tint) mix(v);
    }
    for (const p of l.particles) {
      mix(p.x);
      mix(p.y);
      mix(p.size);
      mix(p.strength);
    }
  }
  return h.toString(16).padStart(8, '0');
}

const examples = readdirSync('examples').filter((f) => f.endsWith('.json'));
const recorded: Record<string, string> = existsSync(HASHES)
  ? JSON.parse(readFileSync(HASHES, 'utf8'))
  : {};
const fresh: Record<string, string> = {};

describe('determinism', () => {
  it('has examples to check', () => expect(examples.length).toBeGreaterThanOrEqual(6));

  for (const file of examples) {
    it(`${file}: two runs of ${FRAMES} frames hash alike, as recorded`, () => {
      const text = readFileSync(`examples/${file}`, 'utf8');
      const hashes = [0, 1].map(() => {
        const r = parseSceneText(text);
        if (!r.ok) throw new Error(`${file} does not load`);
        const w = compile(r.scene);
        for (let i = 0; i < FRAMES; i++) step(w);
        return hashWorld(w);
      });
      expect(hashes[1]).toBe(hashes[0]);
      fresh[file] = hashes[0];
      if (process.env.UPDATE_HASHES)
        writeFileSync(HASHES, JSON.stringify({ ...recorded, ...fresh }, null, 2) + '\n');
      else expect(hashes[0], 'recorded hash (UPDATE_HASHES=1 to regenerate)').toBe(recorded[file]);
    });
  }
});
