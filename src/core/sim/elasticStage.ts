import type { LayerState } from './layerState.ts';
import type { StrokeState } from '../strokes/strokeState.ts';
import type { Vec } from '../math/fields.ts';
import { length } from '../math/length.ts';

/**
 * The elastic stage (an extension): with `elasticity` > 0, free samples of dynamic
 * strokes are pulled back toward their drawn place (pullElastic).
 */
export function elasticStage(layer: LayerState): void {
  const elasticity = layer.doc.elasticity ?? 0;
  if (elasticity > 0) {
    for (const st of layer.strokes) if (st.dynamic) pullElastic(st, elasticity, layer.offset);
  }
}

/**
 * The elastic pull: p′ = p + e·(d(u) + o − p) for each free sample, d the drawn
 * shape, u the sample's arc-length fraction along the stroke as it is now, and o
 * the layer's motion offset.
 *
 * Why a pull: the flow and the constraints only ever move samples, so a line pushed
 * out of a brush's path stays out of it and the scene settles into a still picture.
 * With the pull each stroke is a damped system driven by the periodic emission,
 * which settles into a periodic motion instead (a contraction under a periodic force
 * has a periodic orbit): the paper's "stable and perfectly repetitive" pattern.
 * Why by arc length: resampling adds and removes samples every frame, so a sample has
 * no lasting drawn place of its own; its fraction along the stroke does not depend on
 * how the stroke is sampled, and evenly spaced samples get evenly spaced targets,
 * which agree with the stretch constraint instead of fighting it.
 */
function pullElastic(st: StrokeState, e: number, offset: Vec): void {
  if (st.meshed) return pullMeshElastic(st, e, offset);
  const { xy, anchored } = st.s;
  const { drawn, drawnArc } = st;
  const n = st.count;
  const m = drawn.length / 2;
  if (n < 2 || m < 2) return;
  const loop = st.closed;
  // Arc length of the stroke now, at each sample (and around the loop).
  const arc = arcScratch(n + 1);
  for (let i = 1; i <= n; i++) {
    const j = i === n ? 0 : i;
    if (i === n && !loop) break;
    arc[i] = arc[i - 1] + length(xy[j * 2] - xy[i * 2 - 2], xy[j * 2 + 1] - xy[i * 2 - 1]);
  }
  const total = arc[loop ? n : n - 1];
  const drawnTotal = drawnArc[drawnArc.length - 1];
  if (!(total > 1e-9)) return;
  const scale = drawnTotal / total;
  let k = 0; // drawn segment [k, k + 1] holding the target, moving forward only
  for (let i = 0; i < n; i++) {
    const s = arc[i] * scale;
    while (k < drawnArc.length - 2 && drawnArc[k + 1] < s) k++;
    const k1 = k + 1 === m ? 0 : k + 1;
    const span = drawnArc[k + 1] - drawnArc[k];
    const t = span > 0 ? Math.min(1, Math.max(0, (s - drawnArc[k]) / span)) : 0;
    if (anchored[i]) continue;
    const tx = drawn[k * 2] + (drawn[k1 * 2] - drawn[k * 2]) * t + offset.x;
    const ty = drawn[k * 2 + 1] + (drawn[k1 * 2 + 1] - drawn[k * 2 + 1]) * t + offset.y;
    xy[i * 2] += e * (tx - xy[i * 2]);
    xy[i * 2 + 1] += e * (ty - xy[i * 2 + 1]);
  }
}

/** A mesh's vertices are points of the material: each is pulled toward its own rest place. */
function pullMeshElastic(st: StrokeState, e: number, offset: Vec): void {
  const { xy, home, anchored } = st.s;
  for (let i = 0; i < st.vertexCount; i++) {
    if (anchored[i]) continue;
    xy[i * 2] += e * (home[i * 2] + offset.x - xy[i * 2]);
    xy[i * 2 + 1] += e * (home[i * 2 + 1] + offset.y - xy[i * 2 + 1]);
  }
}

let arcBuffer = new Float64Array(1024);

function arcScratch(count: number): Float64Array {
  if (arcBuffer.length < count) arcBuffer = new Float64Array(count * 2);
  arcBuffer[0] = 0;
  return arcBuffer;
}
