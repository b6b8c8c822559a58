/**
 * Which samples of a line to draw when a sub-pixel error is allowed: Douglas–Peucker
 * over the polyline, with the width as a third coordinate. A sample may be dropped
 * when, drawn without it, the line's edge moves by at most `tolerance`: its distance
 * from the chord of the two samples kept around it, plus half the difference between
 * its width and the width interpolated there (the edge lies at ±w/2 from the centre),
 * is within the tolerance.
 *
 * The first and last samples are always kept, so a closed line's closing segment and
 * an open line's caps are unchanged. Writes the kept samples' indices, in order, to
 * `keep` (at least `count` long) and returns how many there are. Allocates nothing
 * but a stack that grows once, reused from call to call.
 */
export function simplifyLine(
  xy: ArrayLike<number>,
  width: ArrayLike<number>,
  count: number,
  tolerance: number,
  keep: Int32Array,
): number {
  if (count <= 2 || !(tolerance > 0)) {
    for (let i = 0; i < count; i++) keep[i] = i;
    return count;
  }
  if (stack.length < 2 * count) stack = new Int32Array(4 * count);
  // Marks in `keep` first (1 = kept), compacted to indices at the end.
  keep.fill(0, 0, count);
  keep[0] = 1;
  keep[count - 1] = 1;
  let top = 0;
  stack[top++] = 0;
  stack[top++] = count - 1;
  while (top > 0) {
    const b = stack[--top];
    const a = stack[--top];
    const ax = xy[2 * a];
    const ay = xy[2 * a + 1];
    const dx = xy[2 * b] - ax;
    const dy = xy[2 * b + 1] - ay;
    const wa = width[a];
    const dw = width[b] - wa;
    const len2 = dx * dx + dy * dy;
    let worst = tolerance;
    let at = -1;
    for (let i = a + 1; i < b; i++) {
      const px = xy[2 * i] - ax;
      const py = xy[2 * i + 1] - ay;
      // The nearest point of the chord, and the parameter the width is read at.
      let t = len2 > 0 ? (px * dx + py * dy) / len2 : 0;
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      const ex = px - t * dx;
      const ey = py - t * dy;
      const error = Math.sqrt(ex * ex + ey * ey) + Math.abs(width[i] - (wa + t * dw)) / 2;
      // NaN compares false: a NaN sample is kept rather than silently dropped.
      if (!(error <= worst)) {
        worst = error;
        at = i;
        if (error !== error) break;
      }
    }
    if (at < 0) continue;
    keep[at] = 1;
    stack[top++] = a;
    stack[top++] = at;
    stack[top++] = at;
    stack[top++] = b;
  }
  let n = 0;
  for (let i = 0; i < count; i++) if (keep[i] === 1) keep[n++] = i;
  return n;
}

let stack = new Int32Array(256);
