import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  loadParticleFile,
  parseParticleFileText,
  saveParticleFile,
  PARTICLE_FILE_FORMAT,
} from '../src/core/load/particleFile.ts';
import { PARTICLE_PRESETS, presetParticle } from '../src/core/particles/particlePresets.ts';
import { loadScene } from '../src/core/load/loadScene.ts';
import type { CustomParticle } from '../src/core/format/scene.ts';

const HEAD = { format: PARTICLE_FILE_FORMAT, version: 1 };
const small = (over: Partial<CustomParticle> = {}): CustomParticle => ({
  id: 'up',
  name: 'Up',
  color: '#ff00aa',
  resolution: 2,
  keyframes: [{ lifetime: 3, field: [0, 1, 0, 1, 0, 1, 0, 1] }],
  ...over,
});

function errorsOf(input: unknown) {
  const r = loadParticleFile(input);
  expect(r.ok).toBe(false);
  return r.ok ? [] : r.errors;
}

describe('particle files', () => {
  it('round-trip the presets exactly, unknown fields included', () => {
    const particles = PARTICLE_PRESETS.map(presetParticle);
    particles[0] = { ...particles[0], author: { name: 'me' } };
    const text = saveParticleFile(particles);
    expect(text.startsWith('{\n  "format": "energy-brushes-particle",\n  "version": 1,')).toBe(
      true,
    );
    const back = parseParticleFileText(text);
    expect(back.ok).toBe(true);
    if (back.ok) expect(back.particles).toEqual(particles);
  });

  it('fill defaults as the scene loader does (name from the id, colour black, lifetime 1)', () => {
    const r = loadParticleFile({
      ...HEAD,
      particles: [{ id: 'x', resolution: 2, keyframes: [{ field: [0, 0, 0, 0, 0, 0, 0, 0] }] }],
    });
    expect(r.ok).toBe(true);
    if (r.ok) {
      expect(r.particles[0].name).toBe('x');
      expect(r.particles[0].color).toBe('#000000');
      expect(r.particles[0].keyframes[0].lifetime).toBe(1);
    }
  });

  it('a particle that loads from a file also loads in a scene', () => {
    const r = loadParticleFile({ ...HEAD, particles: [small()] });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const sc = loadScene({ format: 'energy-brushes-scene', version: 1, particles: r.particles });
    expect(sc.ok).toBe(true);
  });

  it.each([
    [null, '', /must be a JSON object, not null/],
    [[1, 2], '', /not an array/],
    ['text', '', /not a string/],
    [{ version: 1, particles: [] }, 'format', /is missing/],
    [{ format: 'energy-brushes-scene', version: 1 }, 'format', /scene file; open it with Open/],
    [{ format: 'x', version: 1 }, 'format', /not an Energy Brushes particle file/],
    [{ format: PARTICLE_FILE_FORMAT }, 'version', /whole number, not undefined/],
    [{ ...HEAD, version: 1.5 }, 'version', /whole number/],
    [{ ...HEAD, version: 2 }, 'version', /newer version of Energy Brushes \(version 2\)/],
    [{ ...HEAD, version: 0 }, 'version', /at least 1/],
    [{ ...HEAD }, 'particles', /must be an array of particles, not undefined/],
    [{ ...HEAD, particles: {} }, 'particles', /not an object/],
    [{ ...HEAD, particles: [] }, 'particles', /holds no particle/],
  ])('refuses a bad head: %j → %s', (input, path, message) => {
    const errors = errorsOf(input);
    expect(errors).toHaveLength(1);
    expect(errors[0].path).toBe(path);
    expect(errors[0].message).toMatch(message);
  });

  it.each([
    ['particles[0].resolution', small({ resolution: 1 }), /at least 2/],
    ['particles[0].resolution', small({ resolution: 65 }), /at most 64/],
    ['particles[0].keyframes[0].field', small({ resolution: 3 }), /2·n·n = 18 numbers/],
    [
      'particles[0].keyframes[0].lifetime',
      small({ keyframes: [{ lifetime: 0, field: [0, 0, 0, 0, 0, 0, 0, 0] }] }),
      /at least 1/,
    ],
    [
      'particles[0].keyframes[0].field[3]',
      small({ keyframes: [{ lifetime: 1, field: [0, 0, 0, 'x', 0, 0, 0, 0] as never }] }),
      /must be a number/,
    ],
    ['particles[0].keyframes', small({ keyframes: [] }), /at least 1/],
    ['particles[0].id', small({ id: 'smoke' }), /built-in particle/],
    ['particles[0].color', small({ color: 'not a colour' }), /colour/],
  ])('names the JSON path of a bad value: %s', (path, particle, message) => {
    const errors = errorsOf({ ...HEAD, particles: [particle] });
    const e = errors.find((x) => x.path === path);
    expect(e, JSON.stringify(errors)).toBeDefined();
    expect(e!.message).toMatch(message);
  });

  it('refuses duplicate ids and non-finite numbers (JSON overflow) with their paths', () => {
    const dup = errorsOf({ ...HEAD, particles: [small(), small()] });
    expect(dup.map((e) => e.path)).toContain('particles[1].id');
    const r = parseParticleFileText(
      `{"format":"${PARTICLE_FILE_FORMAT}","version":1,"particles":[{"id":"a","resolution":2,` +
        `"keyframes":[{"lifetime":1,"field":[0,1e999,0,0,0,0,0,0]}]}]}`,
    );
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].path).toBe('particles[0].keyframes[0].field[1]');
  });

  it('refuses what would take unbounded memory, without building it', () => {
    const many = Array.from({ length: 65 }, (_, i) => small({ id: `p${i}` }));
    expect(errorsOf({ ...HEAD, particles: many })[0].message).toMatch(/64/);
    const n = 64;
    const big = new Array(2 * n * n).fill(0);
    const heavy = Array.from({ length: 64 }, (_, i) =>
      small({ id: `p${i}`, resolution: n, keyframes: [{ lifetime: 1, field: big }] }),
    );
    // 64 × 8192 values is within the 2,000,000 budget; 64 key-frames each is not.
    const over = heavy.map((p) => ({
      ...p,
      keyframes: Array.from({ length: 64 }, () => p.keyframes[0]),
    }));
    expect(loadParticleFile({ ...HEAD, particles: heavy }).ok).toBe(true);
    expect(errorsOf({ ...HEAD, particles: over }).length).toBeGreaterThan(0);
  });

  it('text that is not JSON, or not text, is an error at path ""', () => {
    for (const t of ['', '{', 'null', '\uFEFF{"format": 3}']) {
      const r = parseParticleFileText(t);
      expect(r.ok).toBe(false);
    }
    const r = parseParticleFileText(42 as unknown as string);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0].message).toMatch(/text of a file/);
  });

  it('hostile objects: throwing getters and proxies are errors, not exceptions', () => {
    const getter = { ...HEAD };
    Object.defineProperty(getter, 'particles', {
      enumerable: true,
      get() {
        throw new Error('boom');
      },
    });
    expect(errorsOf(getter)[0].message).toMatch(/could not be read: boom|boom/);
    const proxy = new Proxy(
      {},
      {
        get() {
          throw new Error('trap');
        },
        ownKeys() {
          throw new Error('trap');
        },
      },
    );
    expect(errorsOf(proxy).length).toBe(1);
    const protoKey = JSON.parse(
      `{"format":"${PARTICLE_FILE_FORMAT}","version":1,"__proto__":{"polluted":1},"particles":[${JSON.stringify(small())}]}`,
    );
    expect(loadParticleFile(protoKey).ok).toBe(true);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('never throws on arbitrary JSON values, and what loads is a valid particle', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.jsonValue(),
          fc.record({
            format: fc.constant(PARTICLE_FILE_FORMAT),
            version: fc.constant(1),
            particles: fc.array(fc.jsonValue(), { maxLength: 3 }),
          }),
        ),
        (v) => {
          const r = loadParticleFile(v);
          if (r.ok)
            for (const p of r.particles)
              expect(p.keyframes[0].field.length).toBe(2 * p.resolution ** 2);
          else expect(r.errors.length).toBeGreaterThan(0);
        },
      ),
      { numRuns: 300 },
    );
  });
});
