import { describe, expect, it } from 'vitest';
import { compileStroke } from '../src/core/strokes/strokeState.ts';
import { triangulateOutline } from '../src/core/strokes/triangulate.ts';
import { stroke } from './support/makeScene.ts';

describe('triangulating fills', () => {
  // Found by the random-document property test: a coordinate of 2e-100 made
  // Constrainautor flip edges forever inside compile(); snapped to 2⁻³⁰ px it is 0.
  it('finishes on an outline with a coordinate a hair above zero', () => {
    const st = compileStroke(
      stroke({
        points: [
          [105.3, 59.6],
          [2.0330247611179022e-100, 20.9],
          [353.3, 221.6],
          [393, 170.4],
        ],
        fill: '#ff0000',
      }),
    );
    expect(st.meshed).toBe(true);
    // A fill is triangulated when a frame first asks for its triangles; do it here.
    const n = triangulateOutline(st.s.xy, st.count, st.triangles);
    expect(n).toBe(st.count - 2);
    for (let k = 0; k < n * 3; k++) expect(st.triangles[k]).toBeLessThan(st.count);
  });
});
