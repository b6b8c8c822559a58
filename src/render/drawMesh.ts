import type { StrokeView } from '../core/index.ts';
import type { Canvas2D, DrawableImage } from './Canvas2D.ts';

/** How far each clip triangle is grown, in device pixels, to hide seams between triangles. */
const SEAM_GROWTH = 0.5;

/**
 * Draws a stroke's texture over its triangles. Each triangle gets the affine map
 * that takes its texture coordinates (in image pixels) to its current positions;
 * the triangle is filled, in image coordinates under that map, with the image as a
 * pattern. Filling each triangle separately leaves antialiased seams on shared
 * edges, so each is grown by about half a device pixel.
 *
 * Why a pattern fill: the clip and drawImage per triangle it replaced cost a clip
 * mask and a save/restore each, more than a 60 Hz frame for a textured cloth in
 * software raster.
 */
export function drawMesh<Image>(
  ctx: Canvas2D<Image>,
  stroke: StrokeView,
  image: Image & DrawableImage,
  scale: number,
  ox = 0,
  oy = 0,
): void {
  const { triangles, texture } = stroke;
  const xy = stroke.vertices ?? stroke.xy;
  if (!texture || !triangles || !(image.width > 0) || !(image.height > 0)) return;
  const uv = texture.uv;
  const iw = image.width;
  const ih = image.height;
  const grow = SEAM_GROWTH / scale;
  const clip = new Float64Array(6);
  const pattern = ctx.createPattern(image, 'no-repeat');
  if (!pattern) return;
  ctx.save();
  ctx.globalAlpha = stroke.opacity > 0 ? Math.min(1, stroke.opacity) : 0;
  ctx.fillStyle = pattern;
  for (let t = 0; t + 2 < triangles.length; t += 3) {
    const i = 2 * triangles[t];
    const j = 2 * triangles[t + 1];
    const k = 2 * triangles[t + 2];
    // Source (image pixels) and destination (scene px) of the three corners.
    const s0x = uv[i] * iw;
    const s0y = uv[i + 1] * ih;
    const s1x = uv[j] * iw - s0x;
    const s1y = uv[j + 1] * ih - s0y;
    const s2x = uv[k] * iw - s0x;
    const s2y = uv[k + 1] * ih - s0y;
    const det = s1x * s2y - s2x * s1y;
    // A triangle folded flat in texture space has no affine map; skip it.
    if (!(Math.abs(det) > 1e-9)) continue;
    const p1x = xy[j] - xy[i];
    const p1y = xy[j + 1] - xy[i + 1];
    const p2x = xy[k] - xy[i];
    const p2y = xy[k + 1] - xy[i + 1];
    // [a c; b d] = [p1 p2]·[s1 s2]⁻¹, then e, f put corner 0 in place.
    const a = (p1x * s2y - p2x * s1y) / det;
    const c = (p2x * s1x - p1x * s2x) / det;
    const b = (p1y * s2y - p2y * s1y) / det;
    const d = (p2y * s1x - p1y * s2x) / det;
    const e = xy[i] - a * s0x - c * s0y;
    const f = xy[i + 1] - b * s0x - d * s0y;
    // A triangle squashed flat on the canvas shows nothing (and has no inverse map).
    const m = a * d - b * c;
    if (!(Math.abs(m) > 1e-12)) continue;
    if (!growTriangle(xy, i, j, k, grow, clip)) continue;
    // The grown corners, taken back to image pixels by the map's inverse.
    for (let v = 0; v < 6; v += 2) {
      const x = clip[v] - e;
      const y = clip[v + 1] - f;
      clip[v] = (d * x - c * y) / m;
      clip[v + 1] = (a * y - b * x) / m;
    }
    ctx.setTransform(scale * a, scale * b, scale * c, scale * d, scale * e + ox, scale * f + oy);
    ctx.beginPath();
    ctx.moveTo(clip[0], clip[1]);
    ctx.lineTo(clip[2], clip[3]);
    ctx.lineTo(clip[4], clip[5]);
    ctx.closePath();
    ctx.fill();
  }
  ctx.restore();
}

/**
 * Offsets the triangle's edges outward by `grow` and writes the new corners to
 * out. A corner moves by grow·(nₐ + n_b)/(1 + nₐ·n_b), the miter of its two edge
 * normals, limited at very sharp corners. Returns false for a degenerate triangle.
 */
function growTriangle(
  xy: ArrayLike<number>,
  i: number,
  j: number,
  k: number,
  grow: number,
  out: Float64Array,
): boolean {
  const px = [xy[i], xy[j], xy[k]];
  const py = [xy[i + 1], xy[j + 1], xy[k + 1]];
  const area = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
  if (!(Math.abs(area) > 1e-12)) return false;
  // Outward normal of edge v→v+1 is (ey, −ex) for positive area, flipped otherwise.
  const sign = area > 0 ? 1 : -1;
  const nx = [0, 0, 0];
  const ny = [0, 0, 0];
  for (let v = 0; v < 3; v++) {
    const w = (v + 1) % 3;
    const ex = px[w] - px[v];
    const ey = py[w] - py[v];
    const len = Math.hypot(ex, ey);
    nx[v] = (sign * ey) / len;
    ny[v] = (-sign * ex) / len;
  }
  for (let v = 0; v < 3; v++) {
    const prev = (v + 2) % 3;
    const denom = Math.max(0.25, 1 + nx[v] * nx[prev] + ny[v] * ny[prev]);
    out[2 * v] = px[v] + (grow * (nx[v] + nx[prev])) / denom;
    out[2 * v + 1] = py[v] + (grow * (ny[v] + ny[prev])) / denom;
  }
  return true;
}
