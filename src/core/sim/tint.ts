import type { FlowParticles } from '../particles/flowParticles.ts';
import type { ParticleGrid } from '../particles/particleGrid.ts';
import type { StrokeState } from '../strokes/strokeState.ts';
import { TINT_STRIDE } from '../strokes/sampleTint.ts';

/*
 * Colour and opacity influence (an extension of the paper's method: "generalize the
 * influence of flow particles beyond motion to other attributes").
 *
 * A sample's colour is kept relative to its stroke's own, so that one state serves
 * the line and the fill, whatever their colours: a mix m (0 = all its own colour),
 * the colour it is mixed with, premultiplied by m (q = m·c), and an opacity factor
 * o. Shown colour = own·(1 − m) + q; shown opacity = own opacity · o.
 *
 * A particle's tint at its progress along the path is a target (q, m, o): a stop
 * with a colour c is (c, 1, o), one without is (0, 0, o), the stroke's own colour.
 * Each frame a sample moves toward the weighted mean of the targets of the tinting
 * particles over it by α = min(1, Σ amount·w), w = (1 − r²)² falling from 1 at a
 * particle's centre to 0 at its edge, and then back toward (0, 0, 1) by its
 * recovery rate times 1 − α: fully where no particle is, not at all under one at
 * full pull. Moving the shown colour by α toward a target is the same as moving
 * (q, m) by α, so the blend is exact in shown colours.
 */

const target = new Float64Array(TINT_STRIDE);

/**
 * The tint stage for one stroke: every sample, anchored ones too (colour is not
 * position), pulled toward the tinting particles over it, then recovering.
 */
export function applyTint(st: StrokeState, p: FlowParticles, g: ParticleGrid): void {
  const { xy, tint, recovery } = st.s;
  if (!tint || !recovery) return;
  const items = g.items;
  for (let i = 0; i < st.count; i++) {
    const x = xy[i * 2];
    const y = xy[i * 2 + 1];
    let sum = 0;
    let rec = 0;
    target.fill(0);
    if (g.cols > 0) {
      const col = Math.floor((x - g.minX) * g.invCell);
      const row = Math.floor((y - g.minY) * g.invCell);
      if (col >= 0 && row >= 0 && col < g.cols && row < g.rows) {
        const c = row * g.cols + col;
        const end = g.start[c + 1];
        for (let k = g.start[c]; k < end; k++) {
          const j = items[k];
          const amount = p.tintAmount[j];
          if (amount === 0) continue;
          const inv = p.invSize[j];
          const rx = (x - p.x[j]) * inv;
          const ry = (y - p.y[j]) * inv;
          const r2 = rx * rx + ry * ry;
          if (r2 >= 1) continue;
          const w = amount * (1 - r2) * (1 - r2);
          sum += w;
          rec += w * p.tintRecovery[j];
          target[0] += w * p.tintR[j];
          target[1] += w * p.tintG[j];
          target[2] += w * p.tintB[j];
          target[3] += w * p.tintMix[j];
          target[4] += w * p.tintOpacity[j];
        }
      }
    }
    const o = i * TINT_STRIDE;
    let alpha = 0;
    // A pull too small to matter (or to divide by) counts as none.
    if (sum > 1e-9) {
      alpha = Math.min(1, sum);
      const inv = 1 / sum;
      for (let ch = 0; ch < TINT_STRIDE; ch++) {
        tint[o + ch] += alpha * (target[ch] * inv - tint[o + ch]);
      }
      recovery[i] += alpha * (rec * inv - recovery[i]);
    }
    const beta = recovery[i] * (1 - alpha);
    if (beta > 0) {
      const keep = 1 - beta;
      tint[o] *= keep;
      tint[o + 1] *= keep;
      tint[o + 2] *= keep;
      tint[o + 3] *= keep;
      tint[o + 4] += beta * (1 - tint[o + 4]);
    }
  }
}
