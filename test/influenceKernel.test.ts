import { afterEach, describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { compile, step, type LayerState, type World } from '../src/core/sim/world.ts';
import { addVelocities } from '../src/core/particles/influence.ts';
import {
  decodeBase64,
  influenceKernel,
  useInfluenceKernel,
} from '../src/core/particles/influenceKernel.ts';
import type { Scene } from '../src/core/format/scene.ts';
import { PARTICLE_KINDS, type ParticleKindEntry } from '../src/core/format/particleKinds.ts';
import { sceneArb } from './support/sceneArb.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

afterEach(() => useInfluenceKernel(true));

/** Every stroke's positions, as bits (so −0 and NaN payloads count). */
function bits(w: World): string[] {
  return w.layers.flatMap((l) =>
    l.strokes.map((st) =>
      Array.from(new BigUint64Array(st.s.xy.slice(0, st.vertexCount * 2).buffer), (b) =>
        b.toString(16),
      ).join(','),
    ),
  );
}

/** The kernel's and the JS loop's velocities for one layer's strokes as they are now. */
function bothVelocities(l: LayerState): { wasm: Float64Array; js: Float64Array } {
  const kernel = influenceKernel();
  if (!kernel) throw new Error('no kernel');
  const wasm = kernel.layerVelocities(l.brushes, l.particles, l.grid, l.strokes)!.slice();
  const parts: number[] = [];
  for (const st of l.strokes) {
    if (!st.dynamic) continue;
    const vel = new Float64Array(st.vertexCount * 2);
    addVelocities(l.brushes, l.particles, l.grid, st.s.xy, st.s.anchored, st.vertexCount, vel);
    parts.push(...vel);
  }
  return { wasm, js: Float64Array.from(parts) };
}

function expectSameBits(a: Float64Array, b: Float64Array): void {
  expect(a.length).toBe(b.length);
  const ua = new BigUint64Array(a.buffer, a.byteOffset, a.length);
  const ub = new BigUint64Array(b.buffer, b.byteOffset, b.length);
  for (let i = 0; i < a.length; i++) {
    if (ua[i] !== ub[i]) expect(`${i}: ${a[i]}`).toBe(`${i}: ${b[i]}`);
  }
}

/** One particle of `particle` sitting at (300, 200) with a stroke of `points` around it. */
function oneParticleScene(particle: string, points: [number, number][], clockwise = true): Scene {
  return scene({
    particles: [
      {
        id: 'grid',
        name: 'Grid',
        color: '#f0f',
        resolution: 5,
        keyframes: [
          { lifetime: 50, field: Array.from({ length: 50 }, (_, k) => Math.sin(k * 1.7)) },
        ],
      },
    ],
    layers: [
      layer({
        stretch: 0,
        rigidity: 0,
        strokes: [stroke({ id: 's', points })],
        brushes: [
          brush({
            particle,
            clockwise,
            path: [
              [300, 200],
              [300.001, 200.0003],
            ],
            interval: 100_000,
            speed: 0.0001,
            size: 50,
            strength: 1,
          }),
        ],
      }),
    ],
  });
}

describe('the WebAssembly influence kernel', () => {
  it('runs here (Node has WebAssembly SIMD), so the tests below compare two paths', () => {
    expect(influenceKernel()).not.toBeNull();
    useInfluenceKernel(false);
    expect(influenceKernel()).toBeNull();
  });

  it('steps random documents to the same bits as the JS loop, custom particles too', () => {
    fc.assert(
      fc.property(sceneArb, (sc) => {
        useInfluenceKernel(true);
        const a = compile(sc);
        useInfluenceKernel(false);
        const b = compile(structuredClone(sc));
        for (let f = 0; f < 120; f++) {
          useInfluenceKernel(true);
          step(a);
          useInfluenceKernel(false);
          step(b);
        }
        expect(bits(a)).toEqual(bits(b));
      }),
      { numRuns: 24, endOnFailure: true },
    );
  }, 300_000);

  // Every field of the table (a kind that turns, both ways) and a custom grid.
  const cases = [
    ...PARTICLE_KINDS.flatMap((k: ParticleKindEntry) =>
      k.clockwise ? [`${k.id} clockwise`, `${k.id} anticlockwise`] : [k.id],
    ),
    'grid',
  ];
  for (const name of cases) {
    const [particle, sense] = name.split(' ');
    it(`gives the JS loop's bits for ${name} at every distance, exp's branch points included`, () => {
      // Samples on rings around the particle: r² = |s − q|²/size² across (0, 1.2), dense
      // near fdlibm's branch points (0.5·ln 2 and 2⁻²⁸), at many angles.
      const points: [number, number][] = [];
      const radii = [1e-9, 2 ** -14, 0.05, 0.3465, 0.34657, 0.3466, 0.5, 0.9, 0.99999, 1.1];
      for (const r2 of radii) {
        for (let k = 0; k < 64; k++) {
          const d = 50 * Math.sqrt(r2 * (1 + (k - 32) * 1e-5));
          const a = k * 2.399;
          points.push([300 + d * Math.cos(a), 200 + d * Math.sin(a)]);
        }
      }
      const w = compile(oneParticleScene(particle, points, sense !== 'anticlockwise'));
      step(w);
      const l = w.layers[0];
      expect(l.particles.count).toBe(1);
      // The same positions for both (step moved them): compare on this frame's.
      const { wasm, js } = bothVelocities(l);
      expect(js.some((v) => v !== 0)).toBe(true);
      expectSameBits(wasm, js);
    });
  }

  it('adds nothing at samples that are NaN, infinite or far outside the grid, as the JS loop', () => {
    const w = compile(oneParticleScene('smoke', line(250, 350, 200, 5)));
    step(w);
    const l = w.layers[0];
    const xy = l.strokes[0].s.xy;
    xy[0] = NaN;
    xy[3] = Infinity;
    xy[4] = -1e300;
    xy[7] = 1e300;
    const { wasm, js } = bothVelocities(l);
    expectSameBits(wasm, js);
    expect([wasm[0], wasm[1], wasm[2], wasm[3], wasm[4], wasm[5]]).toEqual([0, 0, 0, 0, 0, 0]);
  });

  it('decodes base64 with and without padding', () => {
    const bytes = Uint8Array.from({ length: 300 }, (_, i) => (i * 37) & 255);
    for (const n of [0, 1, 2, 3, 298, 300]) {
      const text = Buffer.from(bytes.subarray(0, n)).toString('base64');
      expect(Array.from(decodeBase64(text))).toEqual(Array.from(bytes.subarray(0, n)));
      expect(Array.from(decodeBase64(text.replace(/=+$/, '')))).toEqual(
        Array.from(bytes.subarray(0, n)),
      );
    }
    expect(() => decodeBase64('ab$d')).toThrow(/base64/);
  });
});
