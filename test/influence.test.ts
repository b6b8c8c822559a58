import { describe, expect, it } from 'vitest';
import type { BrushState, CompiledParticle } from '../src/core/particles/energyBrush.ts';
import {
  createFlowParticles,
  reserveParticle,
  type FlowParticles,
} from '../src/core/particles/flowParticles.ts';
import {
  CUSTOM_FIELD_CODE,
  PARTICLE_KINDS,
  particleKind,
  type NormalizedField,
  type ParticleKindEntry,
} from '../src/core/format/particleKinds.ts';
import {
  buildParticleGrid,
  createParticleGrid,
  type ParticleGrid,
} from '../src/core/particles/particleGrid.ts';
import { addVelocities, addVelocity, packParticleItems } from '../src/core/particles/influence.ts';
import { gridField, type Vec } from '../src/core/math/fields.ts';
import { createRng, nextRandom } from '../src/core/math/rng.ts';

/** Every built-in field, by its code. */
const BUILTIN_FIELDS = new Map<number, NormalizedField>(
  PARTICLE_KINDS.flatMap((k: ParticleKindEntry) => [k.field, k.clockwise ?? k.field]).map((f) => [
    f.code,
    f.f,
  ]),
);

/**
 * The influence loop as first written: the particle arrays read through the grid's
 * items, each field evaluated by its kind's function (particleKinds.ts). addVelocity
 * reads packed copies and evaluates the fields inline; it must give these very bits.
 */
function referenceVelocity(
  brushes: BrushState[],
  p: FlowParticles,
  g: ParticleGrid,
  x: number,
  y: number,
  out: Vec,
): void {
  if (g.cols === 0) return;
  const col = Math.floor((x - g.minX) * g.invCell);
  const row = Math.floor((y - g.minY) * g.invCell);
  if (col < 0 || row < 0 || col >= g.cols || row >= g.rows) return;
  const c = row * g.cols + col;
  const f: Vec = { x: 0, y: 0 };
  for (let k = g.start[c]; k < g.start[c + 1]; k++) {
    const i = g.items[k];
    const inv = p.invSize[i];
    const rx = (x - p.x[i]) * inv;
    const ry = (y - p.y[i]) * inv;
    if (rx * rx + ry * ry >= 1) continue;
    const dx = p.dx[i];
    const dy = p.dy[i];
    const lx = rx * dy - ry * dx;
    const ly = rx * dx + ry * dy;
    const builtin = BUILTIN_FIELDS.get(p.field[i]);
    if (builtin) builtin(lx, ly, f);
    else {
      const cp = brushes[p.brush[i]].custom!;
      gridField(cp.grids[p.keyframe[i]], cp.n, lx, ly, f);
    }
    const e = p.gain[i];
    out.x += e * (f.x * dy + f.y * dx);
    out.y += e * (-f.x * dx + f.y * dy);
  }
}

/** Random particles of every field kind over a 400×300 px region; two custom key-frames. */
function randomWorld(seed: number) {
  const rng = createRng(seed);
  const u = () => nextRandom(rng);
  const n = 5;
  const custom = {
    n,
    grids: [0, 1].map(() => Float64Array.from({ length: n * n * 2 }, () => u() * 2 - 1)),
  } as unknown as CompiledParticle;
  const brushes = [{ custom: null }, { custom }] as unknown as BrushState[];
  const p = createFlowParticles(4);
  const kinds = [...[...BUILTIN_FIELDS.keys()].sort((a, b) => a - b), CUSTOM_FIELD_CODE];
  for (let k = 0; k < 150; k++) {
    const i = reserveParticle(p);
    const r = 5 + u() * 60;
    const a = u() * 2 * Math.PI;
    p.x[i] = u() * 400;
    p.y[i] = u() * 300;
    p.dx[i] = Math.cos(a);
    p.dy[i] = Math.sin(a);
    p.curSize[i] = r;
    p.invSize[i] = 1 / r;
    p.gain[i] = (u() * 2 - 1) * 3 * r;
    p.field[i] = kinds[k % kinds.length];
    p.brush[i] = p.field[i] === CUSTOM_FIELD_CODE ? 1 : 0;
    p.keyframe[i] = k % 2;
  }
  const g = createParticleGrid();
  buildParticleGrid(g, p);
  packParticleItems(g, p);
  return { brushes, p, g, u };
}

describe('influence', () => {
  it('addVelocity gives the bits of the fields.ts functions, summed in the same order', () => {
    for (let seed = 1; seed <= 20; seed++) {
      const { brushes, p, g, u } = randomWorld(seed);
      for (let s = 0; s < 2000; s++) {
        // Some samples off the particles' region, and some exactly on a particle.
        const on = s % 50 === 0 ? s % p.count : -1;
        const x = on >= 0 ? p.x[on] : u() * 500 - 50;
        const y = on >= 0 ? p.y[on] : u() * 400 - 50;
        const start = { x: u() - 0.5, y: u() - 0.5 };
        const got = { ...start };
        const want = { ...start };
        addVelocity(brushes, p, g, x, y, got);
        referenceVelocity(brushes, p, g, x, y, want);
        expect(Object.is(got.x, want.x) && Object.is(got.y, want.y)).toBe(true);
      }
    }
  });

  it('addVelocities does the same for each sample of a stroke, and leaves skipped ones', () => {
    for (let seed = 1; seed <= 10; seed++) {
      const { brushes, p, g, u } = randomWorld(seed);
      const count = 3000;
      const xy = Float64Array.from({ length: count * 2 }, (_, k) =>
        k % 2 ? u() * 400 - 50 : u() * 500 - 50,
      );
      const skip = Uint8Array.from({ length: count }, () => (u() < 0.2 ? 1 : 0));
      const vel = Float64Array.from({ length: count * 2 }, () => u() - 0.5);
      const before = vel.slice();
      addVelocities(brushes, p, g, xy, skip, count, vel);
      for (let s = 0; s < count; s++) {
        const want = { x: before[s * 2], y: before[s * 2 + 1] };
        if (!skip[s]) referenceVelocity(brushes, p, g, xy[s * 2], xy[s * 2 + 1], want);
        expect(Object.is(vel[s * 2], want.x) && Object.is(vel[s * 2 + 1], want.y)).toBe(true);
      }
    }
  });

  it('a grid rebuilt with more items than it had room for is repacked whole', () => {
    const { brushes, p, g } = randomWorld(7);
    for (let k = 0; k < 300; k++) {
      const i = reserveParticle(p);
      p.x[i] = 200 + (k % 20);
      p.y[i] = 150 + (k % 15);
      p.dx[i] = 0;
      p.dy[i] = 1;
      p.curSize[i] = 80;
      p.invSize[i] = 1 / 80;
      p.gain[i] = 80;
      p.field[i] = particleKind('smoke')!.field.code;
    }
    buildParticleGrid(g, p);
    packParticleItems(g, p);
    const got = { x: 0, y: 0 };
    const want = { x: 0, y: 0 };
    addVelocity(brushes, p, g, 210, 160, got);
    referenceVelocity(brushes, p, g, 210, 160, want);
    expect(got).toEqual(want);
    expect(got.y).not.toBe(0);
  });
});
