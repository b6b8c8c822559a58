import { describe, expect, it } from 'vitest';
import { depositStroke, eraseSegment } from '../src/core/particles/sketchField.ts';
import { gridField } from '../src/core/math/fields.ts';
import { divergenceNorm, projectDivergenceFree } from '../src/core/math/projectDivergenceFree.ts';
import {
  PARTICLE_PRESETS,
  presetParticle,
  presetSketch,
} from '../src/core/particles/particlePresets.ts';

const n = 16;
const at = (f: ArrayLike<number>, x: number, y: number) => {
  const v = { x: 0, y: 0 };
  gridField(f, n, x, y, v);
  return v;
};

describe('sketching a velocity field', () => {
  it('a stroke deposits its direction near it, softly, and nothing far from it or outside the disk', () => {
    const f = new Float64Array(2 * n * n);
    depositStroke(
      f,
      n,
      [
        [0, -0.6],
        [0, 0],
        [0, 0.6],
      ],
      0.3,
    );
    const centre = at(f, 0, 0);
    expect(centre.y).toBeGreaterThan(0.8);
    expect(Math.abs(centre.x)).toBeLessThan(1e-9);
    expect(at(f, 0.8, 0).y).toBe(0); // beyond the radius
    for (let k = 0; k < f.length; k += 2) expect(Math.hypot(f[k], f[k + 1])).toBeLessThanOrEqual(1);
    // Corner nodes lie outside the unit disk: never sketched.
    expect([f[0], f[1], f[2 * n * n - 2], f[2 * n * n - 1]]).toEqual([0, 0, 0, 0]);
  });

  it('sketching over a place sets its direction anew instead of adding up', () => {
    const f = new Float64Array(2 * n * n);
    const right: [number, number][] = [
      [-0.5, 0],
      [0.5, 0],
    ];
    for (let k = 0; k < 5; k++) depositStroke(f, n, right, 0.3);
    const left: [number, number][] = [
      [0.5, 0],
      [-0.5, 0],
    ];
    for (let k = 0; k < 5; k++) depositStroke(f, n, left, 0.3);
    expect(at(f, 0, 0).x).toBeLessThan(-0.9);
  });

  it('the eraser fades the field to zero under it', () => {
    const f = new Float64Array(2 * n * n);
    depositStroke(
      f,
      n,
      [
        [0, -0.6],
        [0, 0.6],
      ],
      0.4,
    );
    const before = at(f, 0, 0).y;
    eraseSegment(f, n, -0.2, 0, 0.2, 0, 0.5, 1);
    // Soft: the nodes beside the centre keep a little; one more pass takes that too.
    expect(at(f, 0, 0).y).toBeLessThan(0.1 * before);
    eraseSegment(f, n, -0.2, 0, 0.2, 0, 0.5, 1);
    expect(at(f, 0, 0).y).toBeLessThan(0.01 * before);
    expect(at(f, 0, 0.5).y).toBeGreaterThan(0.3); // beyond the eraser
  });
});

describe('presets', () => {
  it('ship three, including the paper’s explosion of three key-frames', () => {
    expect(PARTICLE_PRESETS.map((p) => p.id)).toEqual(['explosion', 'flicker', 'ripple']);
    expect(PARTICLE_PRESETS[0].keyframes).toHaveLength(3);
  });

  it.each(PARTICLE_PRESETS.map((p) => [p.id, p] as const))(
    '%s: its sketch is projected below 1e-3 of its divergence, and still flows',
    (_id, preset) => {
      const raw = presetSketch(preset);
      const done = presetParticle(preset);
      raw.keyframes.forEach((k, i) => {
        const before = divergenceNorm(k.field, preset.resolution);
        const after = divergenceNorm(done.keyframes[i].field, preset.resolution);
        expect(before).toBeGreaterThan(1);
        expect(after).toBeLessThan(1e-3 * before);
        // The projection keeps the divergence-free part: a field, not nothing.
        const peak = Math.max(
          ...done.keyframes[i].field.map((v, j, a) => (j % 2 ? 0 : Math.hypot(v, a[j + 1]))),
        );
        expect(peak).toBeGreaterThan(0.3);
      });
    },
  );

  it('the explosion’s key-frames emit in different directions', () => {
    const p = presetParticle(PARTICLE_PRESETS[0]);
    const dirs = p.keyframes.map((k) => {
      const v = { x: 0, y: 0 };
      gridField(k.field, p.resolution, 0, 0.1, v);
      return Math.atan2(v.y, v.x);
    });
    for (let i = 0; i < dirs.length; i++)
      for (let j = i + 1; j < dirs.length; j++) {
        const d = Math.abs(dirs[i] - dirs[j]);
        expect(Math.min(d, 2 * Math.PI - d)).toBeGreaterThan(Math.PI / 4);
      }
  });

  it('projecting an arbitrary sketch stroke drives its divergence below 1e-3', () => {
    const m = 32;
    const f = new Float64Array(2 * m * m);
    depositStroke(
      f,
      m,
      [
        [-0.7, -0.5],
        [-0.1, 0.2],
        [0.4, -0.3],
        [0.6, 0.6],
      ],
      0.25,
    );
    const before = divergenceNorm(f, m);
    expect(divergenceNorm(projectDivergenceFree(f, m), m)).toBeLessThan(1e-3 * before);
  });
});
