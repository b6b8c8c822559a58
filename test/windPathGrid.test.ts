import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  addForceVelocity,
  addWindScan,
  compileForces,
  type CompiledForce,
} from '../src/core/sim/staticForces.ts';
import { defaultForce } from '../src/core/format/sceneDefaults.ts';
import type { Vec } from '../src/core/math/fields.ts';

/*
 * Issue 15 item 3: a steady wind's path is indexed by a grid of segments, so a sample's
 * cost does not grow with the path's length; the grid must give what a scan of the
 * whole path gives (addWindScan, the former implementation, kept as the reference).
 */
function wind(path: [number, number][], size: number): CompiledForce {
  const [f] = compileForces([{ ...defaultForce('w', 'wind'), path, size, strength: 7 }]);
  return f;
}

function viaGrid(f: CompiledForce, x: number, y: number): Vec {
  const v = { x: 0, y: 0 };
  addForceVelocity([f], x, y, 0, 0, v);
  return v;
}

function viaScan(f: CompiledForce, x: number, y: number): Vec {
  const v = { x: 0, y: 0 };
  if (x >= f.minX && x <= f.maxX && y >= f.minY && y <= f.maxY) addWindScan(f, x, y, v);
  return v;
}

function expectSame(f: CompiledForce, x: number, y: number): void {
  const a = viaGrid(f, x, y);
  const b = viaScan(f, x, y);
  expect(Math.abs(a.x - b.x), `at (${x}, ${y})`).toBeLessThanOrEqual(1e-9);
  expect(Math.abs(a.y - b.y), `at (${x}, ${y})`).toBeLessThanOrEqual(1e-9);
}

const coord = fc.double({ min: -2000, max: 2000, noNaN: true });
const point = fc.tuple(coord, coord);

describe('the wind path grid', () => {
  it('gives the scan’s velocity at any point, for any path and reach (property)', () => {
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 2, maxLength: 60 }),
        fc.double({ min: 0.5, max: 3000, noNaN: true }),
        fc.array(point, { minLength: 1, maxLength: 40 }),
        (path, size, probes) => {
          const f = wind(path, size);
          for (const [x, y] of probes) expectSame(f, x / 2, y / 2);
          // And on the path's own points and midpoints, where ties between segments are.
          for (let i = 0; i + 1 < path.length; i++) {
            expectSame(f, path[i][0], path[i][1]);
            expectSame(f, (path[i][0] + path[i + 1][0]) / 2, (path[i][1] + path[i + 1][1]) / 2);
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('same with repeated points, a path that doubles back, and integer lattice points', () => {
    const path: [number, number][] = [];
    for (let i = 0; i < 400; i++) {
      const a = i * 0.37;
      path.push([Math.round(300 + Math.cos(a) * i), Math.round(300 + Math.sin(a) * i)]);
      if (i % 7 === 0) path.push(path[path.length - 1]); // a zero-length segment
    }
    path.push(...path.slice().reverse()); // back along itself: ties everywhere
    for (const size of [1, 6, 40, 900]) {
      const f = wind(path, size);
      for (let x = -200; x <= 800; x += 7)
        for (let y = -200; y <= 800; y += 11) expectSame(f, x, y);
    }
  });

  it('a long path’s cells hold few segments, and the grid stays proportional to the path', () => {
    // 10,000 points of a meandering path across a 4000 px canvas, reach 60.
    const path: [number, number][] = [];
    for (let i = 0; i < 10_000; i++) path.push([(i * 0.4) % 4000, 2000 + 1500 * Math.sin(i / 300)]);
    const f = wind(path, 60);
    const g = f.grid!;
    const cells = g.cols * g.rows;
    expect(g.items.length).toBeLessThanOrEqual(32 * 9_999 + cells);
    let worst = 0;
    for (let c = 0; c < cells; c++) worst = Math.max(worst, g.start[c + 1] - g.start[c]);
    // A scan compares every sample with 9,999 segments; a cell lists a few hundred at most.
    expect(worst).toBeLessThan(1_000);
    for (let k = 0; k < 2000; k++) expectSame(f, (k * 37.3) % 4000, (k * 91.7) % 4000);
  });

  it('at the same spacing, a path 10× longer gives cells of as many segments', () => {
    // A meander drawn at 6 px, 800 px wide, its rows 50 px apart: a longer path reaches
    // further down, as densely (a path that crosses itself more costs more where it does).
    const meander = (n: number): [number, number][] =>
      Array.from({ length: n }, (_, i) => {
        const along = i * 6;
        const row = Math.floor(along / 800);
        const x = row % 2 === 0 ? along % 800 : 800 - (along % 800);
        return [x, 20 + row * 50];
      });
    const meanListed = (f: CompiledForce) => {
      const g = f.grid!;
      let cells = 0;
      for (let c = 0; c < g.cols * g.rows; c++) if (g.start[c + 1] > g.start[c]) cells++;
      return g.items.length / cells;
    };
    const short = meanListed(wind(meander(1_000), 40));
    const long = meanListed(wind(meander(10_000), 40));
    expect(long).toBeLessThan(short * 2);
  });
});
