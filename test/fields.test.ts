import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  gridField,
  smokeField,
  smokeFieldUnwindowed,
  swirlField,
  windField,
  type Vec,
} from '../src/core/math/fields.ts';
import {
  divergenceNorm,
  gridDivergence,
  projectDivergenceFree,
} from '../src/core/math/projectDivergenceFree.ts';

type Field = (x: number, y: number, out: Vec) => void;

/** Central-difference divergence of a field at (x, y). */
function divergence(f: Field, x: number, y: number, h = 1e-5): number {
  const a: Vec = { x: 0, y: 0 };
  const b: Vec = { x: 0, y: 0 };
  f(x + h, y, a);
  f(x - h, y, b);
  const dudx = (a.x - b.x) / (2 * h);
  f(x, y + h, a);
  f(x, y - h, b);
  const dvdy = (a.y - b.y) / (2 * h);
  return dudx + dvdy;
}

const inDisk = fc
  .tuple(
    fc.double({ min: -0.97, max: 0.97, noNaN: true }),
    fc.double({ min: -0.97, max: 0.97, noNaN: true }),
  )
  .filter(([x, y]) => {
    const r = Math.hypot(x, y);
    return r < 0.97 && r > 0.02;
  });

describe('flow particle fields', () => {
  it('wind blows along +y, strongest at the centre, zero at the rim', () => {
    const v: Vec = { x: 0, y: 0 };
    windField(0, 0, v);
    expect(v).toEqual({ x: 0, y: 1 });
    windField(0.5, 0, v);
    expect(v.y).toBeCloseTo(0.5);
    windField(0, 1, v);
    expect(v.y).toBe(0);
  });

  it('swirl turns clockwise on screen (y down) when clockwise, and the other way when not', () => {
    const v: Vec = { x: 0, y: 0 };
    // A point to the right of the centre: clockwise on a y-down screen means moving down (+y).
    swirlField(0.5, 0, true, v);
    expect(v.y).toBeGreaterThan(0);
    swirlField(0.5, 0, false, v);
    expect(v.y).toBeLessThan(0);
    swirlField(0, 0, true, v);
    expect(v).toEqual({ x: 0, y: 0 });
  });

  it('swirl and smoke are divergence-free inside the disk', () => {
    fc.assert(
      fc.property(inDisk, ([x, y]) => {
        expect(Math.abs(divergence((a, b, o) => swirlField(a, b, true, o), x, y))).toBeLessThan(
          1e-4,
        );
        expect(Math.abs(divergence(smokeField, x, y))).toBeLessThan(1e-4);
        expect(Math.abs(divergence(smokeFieldUnwindowed, x, y))).toBeLessThan(1e-4);
      }),
    );
  });

  it('smoke matches the paper at the centre and fades to zero at the rim', () => {
    const v: Vec = { x: 0, y: 0 };
    smokeField(0, 0, v);
    expect(v.x).toBeCloseTo(0);
    expect(v.y).toBeCloseTo(2);
    smokeField(0.999, 0, v);
    expect(Math.hypot(v.x, v.y)).toBeLessThan(0.01);
    smokeField(0, -0.999, v);
    expect(Math.hypot(v.x, v.y)).toBeLessThan(0.01);
    // Near the centre the window changes little.
    const w: Vec = { x: 0, y: 0 };
    smokeField(0.1, 0.1, v);
    smokeFieldUnwindowed(0.1, 0.1, w);
    expect(Math.abs(v.y - w.y) / w.y).toBeLessThan(0.1);
  });

  it('gridField interpolates bilinearly and is zero outside the disk', () => {
    const n = 3;
    // vx = x, vy = y at every node (x, y ∈ {−1, 0, 1}).
    const grid: number[] = [];
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) grid.push(-1 + i, -1 + j);
    const v: Vec = { x: 0, y: 0 };
    gridField(grid, n, 0.25, -0.5, v);
    expect(v.x).toBeCloseTo(0.25);
    expect(v.y).toBeCloseTo(-0.5);
    gridField(grid, n, 0.9, 0.9, v);
    expect(v).toEqual({ x: 0, y: 0 });
  });
});

describe('pressure projection', () => {
  const n = 16;
  const randomGrid = fc.array(fc.double({ min: -1, max: 1, noNaN: true }), {
    minLength: 2 * n * n,
    maxLength: 2 * n * n,
  });

  it('drives the divergence below 1e-3 of its initial norm', () => {
    fc.assert(
      fc.property(randomGrid, (field) => {
        const before = divergenceNorm(field, n);
        fc.pre(before > 1e-6);
        const projected = projectDivergenceFree(field, n);
        expect(divergenceNorm(projected, n)).toBeLessThan(1e-3 * before);
      }),
      { numRuns: 20 },
    );
  });

  it('leaves a divergence-free field as it is and does not change its input', () => {
    // A rotation sampled on the grid: vx = y, vy = −x has zero central-difference divergence.
    const field: number[] = [];
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const x = -1 + (2 * i) / (n - 1);
        const y = -1 + (2 * j) / (n - 1);
        field.push(y, -x);
      }
    }
    const copy = field.slice();
    const out = projectDivergenceFree(field, n);
    expect(field).toEqual(copy);
    // Interior nodes keep their value (the boundary sees the zero velocity beyond the grid).
    const mid = (8 * n + 8) * 2;
    expect(out[mid]).toBeCloseTo(field[mid], 1);
    expect(Math.max(...gridDivergence(out, n).map(Math.abs))).toBeLessThan(1e-6);
  });

  it('keeps the part of an upward sketch that is divergence-free: the centre still flows up', () => {
    const field = new Array(2 * n * n).fill(0);
    for (let j = 4; j < 12; j++) for (let i = 6; i < 10; i++) field[(j * n + i) * 2 + 1] = 1;
    const out = projectDivergenceFree(field, n);
    expect(out[(8 * n + 8) * 2 + 1]).toBeGreaterThan(0.3);
  });
});
