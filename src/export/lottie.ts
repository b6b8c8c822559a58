import { colord, extend } from 'colord';
import namesPlugin from 'colord/plugins/names';
import { TINT_STRIDE, type Frame, type StrokeView } from '../core/index.ts';
import type { DrawableImage, ImageLookup } from '../render/Canvas2D.ts';

extend([namesPlugin]);

/**
 * Lottie export: the animation baked into a Lottie (bodymovin 5) JSON file. Each
 * stroke is a shape layer whose path is key-framed on every exported frame; its
 * line is a Lottie stroke, its fill a Lottie fill; the scene's background is a solid
 * layer at the bottom. Lottie interpolates a path only between key-frames of the
 * same vertex count, and our strokes are resampled as they move, so each stroke's
 * polyline is re-sampled on every frame to one count by arc length, a vertex every
 * three samples, with curves through them.
 *
 * A texture becomes an image layer when its mesh moves as one rigid piece: Lottie
 * moves an image only by its layer's transform, not by a mesh. On every frame the
 * similarity (rotation, uniform scale, translation) that best takes the texture's
 * pixels to the mesh's samples is fitted by least squares; if the worst sample of
 * all frames is within TEXTURE_TOLERANCE of it, the image is exported with that
 * transform key-framed on every frame, masked to the stroke's outline, in the
 * renderer's order within a layer: over the fills, under the lines (a filled stroke
 * whose line comes near a texture is split in two layers for it). See fitSimilarity.
 *
 * What Lottie cannot say is left out, with a warning: a line's varying width (pen
 * pressure) becomes its mean width; a texture whose mesh bends further than the
 * tolerance, or whose image was not decoded, is left out (the stroke's line and
 * fill stay); colour that particles change along a stroke becomes one colour and
 * opacity a frame, the mean of its samples'.
 */
export interface LottieOptions {
  fps: number;
  /** Output px per scene px. */
  scale: number;
  name?: string;
  /** Paint the scene's background colour (a solid layer); false leaves it transparent. */
  background?: boolean;
  /**
   * Decoded textures by data URL, for their pixel size (the asset's w and h, which
   * the texture coordinates are fractions of); as `draw` takes them. Textures not in
   * it are left out, with a warning.
   */
  images?: ImageLookup<DrawableImage> | null;
}

export interface LottieResult {
  json: LottieAnimation;
  warnings: string[];
}

/** The subset of the Lottie format written here. */
export interface LottieAnimation {
  v: string;
  fr: number;
  ip: number;
  op: number;
  w: number;
  h: number;
  nm: string;
  ddd: 0;
  assets: LottieAsset[];
  layers: LottieLayer[];
}

/** An embedded image: `e: 1` says `p` is the image itself (a data URL). */
export interface LottieAsset {
  id: string;
  w: number;
  h: number;
  u: '';
  p: string;
  e: 1;
}

type LottieLayer = Record<string, unknown>;

/** Vertices per stroke at most: enough for a smooth outline, a bounded file. */
const MAX_VERTICES = 240;
/** Samples (6 px apart) per path vertex. */
const SAMPLES_PER_VERTEX = 3;
/** A turn sharper than this (cosine) keeps its corner: no curve through it. */
const CORNER_COS = 0.5;
/**
 * How far (output px) any sample of a textured mesh may be, on any frame, from where
 * the fitted rigid motion puts it, for the texture to be exported as an image layer:
 * a pixel is about what anti-aliasing blurs anyway.
 */
export const TEXTURE_TOLERANCE = 1;

interface Track {
  layer: string;
  id: string;
  closed: boolean;
  color: string;
  fill: string | null;
  opacity: number;
  width: number;
  /** Per frame, the polyline [x0, y0, …] in output px. */
  polylines: Float64Array[];
  maxCount: number;
  /** Per frame, the bounds in output px, the line's half width included: [x0, y0, x1, y1]. */
  boxes: Float64Array[];
  texture: TextureTrack | null;
  /**
   * Per frame, once particles tint the stroke: its colour state averaged over the
   * samples (q·r, q·g, q·b, mix, opacity factor; see the core's tint).
   */
  tints: (Float64Array | undefined)[];
}

interface TextureTrack {
  image: string;
  /** The image's size in px: texture coordinates are fractions of it. */
  width: number;
  height: number;
  /** The outline in image px, from the first frame (a rigid mesh keeps it). */
  outline: Float64Array;
  /** Per frame, the fitted similarity [a, b, tx, ty]: p = [a −b; b a]·q + t. */
  fits: Float64Array[];
  /** The worst residual so far (output px) and its frame. */
  worst: number;
  worstFrame: number;
}

/** Collects frames one by one (each valid only until the next step), then writes the file. */
export function createLottieBuilder(options: LottieOptions) {
  const tracks = new Map<string, Track>();
  const order: string[] = [];
  const warnings = new Set<string>();
  let frames = 0;
  let size = { width: 0, height: 0, background: '#ffffff' };

  return {
    add(frame: Frame): void {
      size = { width: frame.width, height: frame.height, background: frame.background };
      for (const layer of frame.layers) {
        if (!layer.visible) continue;
        for (const s of layer.strokes) {
          const key = `${layer.id}/${s.id}`;
          let t = tracks.get(key);
          if (!t) {
            let w = 0;
            let varying = false;
            for (let i = 0; i < s.count; i++) {
              w += s.width[i];
              varying ||= s.width[i] !== s.width[0];
            }
            if (varying) warnings.add(`stroke ${s.id}: its varying width is drawn at its mean`);
            t = {
              layer: layer.id,
              id: s.id,
              closed: s.closed,
              color: s.color,
              fill: s.fill,
              opacity: s.opacity,
              width: (s.count > 0 ? w / s.count : 1) * options.scale,
              polylines: [],
              boxes: [],
              maxCount: 0,
              texture: startTexture(s, options.images, warnings),
              tints: [],
            };
            tracks.set(key, t);
            order.push(key);
          }
          const p = new Float64Array(2 * s.count);
          for (let i = 0; i < 2 * s.count; i++) p[i] = s.xy[i] * options.scale;
          t.polylines[frames] = p;
          t.boxes[frames] = bounds(p, t.width / 2);
          t.maxCount = Math.max(t.maxCount, s.count);
          if (t.texture) fitTexture(t.texture, s, p, frames);
          if (s.tint && s.count > 0) {
            warnings.add(
              `stroke ${s.id}: its colour change is drawn in one colour a frame, its mean along the stroke`,
            );
            const mean = new Float64Array(TINT_STRIDE);
            for (let i = 0; i < s.count; i++) {
              for (let c = 0; c < TINT_STRIDE; c++) {
                mean[c] += s.tint[i * TINT_STRIDE + c] / s.count;
              }
            }
            t.tints[frames] = mean;
          }
        }
      }
      frames++;
    },

    finish(): LottieResult {
      const w = Math.round(size.width * options.scale);
      const h = Math.round(size.height * options.scale);
      const assets: LottieAsset[] = [];
      const assetIds = new Map<string, string>();
      // Bottom to top, as drawn; each entry makes its layer given its index.
      const stack: ((index: number) => LottieLayer)[] = [];
      if (options.background !== false) {
        stack.push((i) => solidLayer(i, w, h, size.background, frames));
      }
      const rigid = (t: Track): t is Track & { texture: TextureTrack } =>
        t.texture !== null && t.texture.worst <= TEXTURE_TOLERANCE;
      for (const t of tracks.values()) {
        if (t.texture && !rigid(t)) {
          warnings.add(
            `stroke ${t.id}: its texture is left out: its mesh bends ${round(t.texture.worst, 1)} px ` +
              `from a rigid motion (frame ${t.texture.worstFrame}), and a Lottie image moves only ` +
              `as a whole (within ${TEXTURE_TOLERANCE} px)`,
          );
        }
      }
      // Scene layers in order, each with its strokes in order.
      const byLayer = new Map<string, Track[]>();
      for (const key of order) {
        const t = tracks.get(key)!;
        byLayer.set(t.layer, [...(byLayer.get(t.layer) ?? []), t]);
      }
      for (const group of byLayer.values()) {
        const textured = group.filter(rigid);
        if (textured.length === 0) {
          // A shape layer per stroke, its fill under its line.
          for (const t of group) stack.push((i) => strokeLayer(t, i, frames, ALL));
          continue;
        }
        // The renderer's order within a layer: every fill, then the textures, then every
        // line. A filled stroke whose line may cross a texture becomes two shape layers,
        // its fill under the textures and its line over them; one that never comes near
        // a texture stays one layer, under them (its path is then written once).
        const near = (t: Track) =>
          textured.some((u) => u !== t && t.boxes.some((b, f) => overlaps(b, u.boxes[f])));
        const split = new Set(group.filter((t) => t.fill && (rigid(t) || near(t))));
        for (const t of group) {
          if (t.fill) stack.push((i) => strokeLayer(t, i, frames, split.has(t) ? FILL : ALL));
        }
        for (const t of textured) {
          let id = assetIds.get(t.texture.image);
          if (id === undefined) {
            id = `image_${assets.length}`;
            assetIds.set(t.texture.image, id);
            assets.push({
              id,
              w: t.texture.width,
              h: t.texture.height,
              u: '',
              p: t.texture.image,
              e: 1,
            });
          }
          const refId = id;
          stack.push((i) => imageLayer(t, t.texture, refId, i, frames));
        }
        for (const t of group) {
          if (!t.fill || split.has(t)) stack.push((i) => strokeLayer(t, i, frames, LINE));
        }
      }
      // Lottie draws its first layer on top: the last thing drawn comes first.
      const layers = stack.reverse().map((make, i) => make(i + 1));
      return {
        json: {
          v: '5.7.4',
          fr: options.fps,
          ip: 0,
          op: frames,
          w,
          h,
          nm: options.name ?? 'Energy Brushes',
          ddd: 0,
          assets,
          layers,
        },
        warnings: [...warnings],
      };
    },
  };
}

function bounds(p: Float64Array, margin: number): Float64Array {
  const b = Float64Array.of(Infinity, Infinity, -Infinity, -Infinity);
  for (let i = 0; i < p.length; i += 2) {
    b[0] = Math.min(b[0], p[i] - margin);
    b[1] = Math.min(b[1], p[i + 1] - margin);
    b[2] = Math.max(b[2], p[i] + margin);
    b[3] = Math.max(b[3], p[i + 1] + margin);
  }
  return b;
}

/** Whether two bounds meet; a frame where either is missing does not. */
function overlaps(a: Float64Array | undefined, b: Float64Array | undefined): boolean {
  return !!a && !!b && a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
}

const ALL = { line: true, fill: true };
const FILL = { line: false, fill: true };
const LINE = { line: true, fill: false };

function strokeLayer(
  t: Track,
  index: number,
  frames: number,
  parts: { line: boolean; fill: boolean },
): LottieLayer {
  // A vertex every few samples, joined by curves through them (Catmull-Rom), is the
  // same line at a third of the file.
  const n = Math.max(2, Math.min(MAX_VERTICES, Math.ceil(t.maxCount / SAMPLES_PER_VERTEX) + 1));
  const keys: Record<string, unknown>[] = [];
  for (let f = 0; f < frames; f++) {
    const poly = t.polylines[f];
    if (!poly) continue;
    const v = resample(poly, n, t.closed);
    const shape = { ...smoothTangents(v, t.closed), v, c: t.closed };
    // Linear in-between, so a player at another rate moves the line evenly.
    keys.push(
      f < frames - 1
        ? { t: f, s: [shape], i: { x: [1], y: [1] }, o: { x: [0], y: [0] } }
        : { t: f, s: [shape] },
    );
  }
  const items: Record<string, unknown>[] = [{ ty: 'sh', nm: 'path', ks: { a: 1, k: keys } }];
  if (parts.line) {
    items.push({
      ty: 'st',
      nm: 'line',
      ...tintedPaint(t, t.color, frames),
      w: { a: 0, k: round(t.width) },
      lc: 2,
      lj: 2,
      ml: 4,
    });
  }
  if (t.fill && parts.fill) {
    items.push({
      ty: 'fl',
      nm: 'fill',
      ...tintedPaint(t, t.fill, frames),
      r: 1,
    });
  }
  items.push(groupTransform());
  return {
    ddd: 0,
    ind: index,
    ty: 4,
    nm: `${t.layer}/${t.id}${parts.line ? '' : '/fill'}`,
    sr: 1,
    ks: layerTransform(),
    ao: 0,
    ip: 0,
    op: frames,
    st: 0,
    bm: 0,
    shapes: [{ ty: 'gr', nm: t.id, it: items }],
  };
}

/**
 * Starts following a stroke's texture, or says why it cannot be: its image must be
 * decoded (for its size) and its mesh must have triangles.
 */
function startTexture(
  s: StrokeView,
  images: ImageLookup<DrawableImage> | null | undefined,
  warnings: Set<string>,
): TextureTrack | null {
  if (!s.texture) return null;
  const image = images?.get(s.texture.image);
  if (!image || !(image.width > 0) || !(image.height > 0)) {
    warnings.add(`stroke ${s.id}: its texture is left out: its image was not decoded`);
    return null;
  }
  if (!s.triangles || s.triangles.length < 3) return null;
  const outline = new Float64Array(2 * s.count);
  for (let i = 0; i < s.count; i++) {
    outline[2 * i] = s.texture.uv[2 * i] * image.width;
    outline[2 * i + 1] = s.texture.uv[2 * i + 1] * image.height;
  }
  return {
    image: s.texture.image,
    width: image.width,
    height: image.height,
    outline,
    fits: [],
    worst: 0,
    worstFrame: 0,
  };
}

/** Fits this frame's rigid motion of the texture and keeps the worst residual. */
function fitTexture(tex: TextureTrack, s: StrokeView, xy: Float64Array, frame: number): void {
  if (!s.texture) return;
  const fit = new Float64Array(4);
  const residual = fitSimilarity(s.texture.uv, tex.width, tex.height, xy, s.count, fit);
  tex.fits[frame] = fit;
  if (!(residual <= tex.worst)) {
    tex.worst = Number.isFinite(residual) ? residual : Infinity;
    tex.worstFrame = frame;
  }
}

/**
 * The least-squares similarity from the texture's pixels qᵢ = (uᵢ·w, vᵢ·h) to the
 * samples pᵢ: p ≈ M·q + t, M = [a −b; b a] (rotation by atan2(b, a), scale |(a, b)|).
 * With q̄, p̄ the centroids and q′, p′ the points about them, minimizing Σ‖M·q′ − p′‖²
 * gives a = Σ q′·p′ / Σ|q′|², b = Σ q′×p′ / Σ|q′|², and t = p̄ − M·q̄ (Umeyama's fit
 * without reflection). Writes [a, b, tx, ty] to out; returns the largest ‖M·q + t − p‖.
 */
export function fitSimilarity(
  uv: ArrayLike<number>,
  w: number,
  h: number,
  xy: ArrayLike<number>,
  count: number,
  out: Float64Array,
): number {
  if (count === 0) {
    out.fill(0);
    return 0;
  }
  let qx = 0;
  let qy = 0;
  let px = 0;
  let py = 0;
  for (let i = 0; i < count; i++) {
    qx += uv[2 * i] * w;
    qy += uv[2 * i + 1] * h;
    px += xy[2 * i];
    py += xy[2 * i + 1];
  }
  qx /= count;
  qy /= count;
  px /= count;
  py /= count;
  let dot = 0;
  let cross = 0;
  let norm = 0;
  for (let i = 0; i < count; i++) {
    const ux = uv[2 * i] * w - qx;
    const uy = uv[2 * i + 1] * h - qy;
    const vx = xy[2 * i] - px;
    const vy = xy[2 * i + 1] - py;
    dot += ux * vx + uy * vy;
    cross += ux * vy - uy * vx;
    norm += ux * ux + uy * uy;
  }
  // All samples on one texture pixel: no rotation or scale to tell; keep the image's size.
  const a = norm > 1e-12 ? dot / norm : 1;
  const b = norm > 1e-12 ? cross / norm : 0;
  const tx = px - (a * qx - b * qy);
  const ty = py - (b * qx + a * qy);
  out[0] = a;
  out[1] = b;
  out[2] = tx;
  out[3] = ty;
  let worst = 0;
  for (let i = 0; i < count; i++) {
    const ux = uv[2 * i] * w;
    const uy = uv[2 * i + 1] * h;
    const d = Math.hypot(a * ux - b * uy + tx - xy[2 * i], b * ux + a * uy + ty - xy[2 * i + 1]);
    if (!(d <= worst)) worst = d;
  }
  return worst;
}

/**
 * The texture as an image layer: the asset drawn in its own pixels, moved by the
 * fitted similarity of each frame (anchor at the image's origin, so position is the
 * translation, rotation and scale the rest), masked to the stroke's outline in image
 * pixels. The mask need not be key-framed: it moves with the layer, and the mesh is
 * rigid enough that its outline keeps its place on the image.
 */
function imageLayer(
  t: Track,
  tex: TextureTrack,
  refId: string,
  index: number,
  frames: number,
): LottieLayer {
  const position: [number, number][] = [];
  const rotation: number[] = [];
  const scale: number[] = [];
  let angle = 0;
  for (let f = 0; f < frames; f++) {
    const fit = tex.fits[f] ?? tex.fits.find(Boolean);
    if (!fit) continue;
    // Unwrapped, so the player's in-between turns the short way.
    const raw = (Math.atan2(fit[1], fit[0]) * 180) / Math.PI;
    angle = f === 0 ? raw : angle + ((((raw - angle + 180) % 360) + 360) % 360) - 180;
    position.push([round(fit[2], 2), round(fit[3], 2)]);
    rotation.push(round(angle, 3));
    scale.push(round(100 * Math.hypot(fit[0], fit[1]), 3));
  }
  const n = tex.outline.length >> 1;
  const v: [number, number][] = [];
  for (let i = 0; i < n; i++)
    v.push([round(tex.outline[2 * i], 3), round(tex.outline[2 * i + 1], 3)]);
  const zeros = v.map((): [number, number] => [0, 0]);
  return {
    ddd: 0,
    ind: index,
    ty: 2,
    nm: `${t.layer}/${t.id}/texture`,
    refId,
    sr: 1,
    ks: {
      o: still(opacityPercent('#000', t.opacity)),
      r: track(rotation, (r) => r),
      p: track(position, (p) => [...p, 0]),
      a: still([0, 0, 0]),
      s: track(scale, (k) => [k, k, 100]),
    },
    ao: 0,
    hasMask: true,
    masksProperties: [
      {
        inv: false,
        mode: 'a',
        nm: 'outline',
        pt: still({ i: zeros, o: zeros, v, c: true }),
        o: still(100),
        x: still(0),
      },
    ],
    ip: 0,
    op: frames,
    st: 0,
    bm: 0,
  };
}

/**
 * Colour and opacity of a line or fill of colour `own`: still, or once particles tint
 * the stroke, key-framed every frame at the mean of its samples' shown colours.
 */
function tintedPaint(t: Track, own: string, frames: number): { c: unknown; o: unknown } {
  const base = rgba(own);
  const opacity = opacityPercent(own, t.opacity);
  if (t.tints.length === 0) return { c: { a: 0, k: base }, o: { a: 0, k: opacity } };
  const states = Array.from({ length: frames }, (_, f) => t.tints[f] ?? NEUTRAL_TINT);
  return {
    c: track(states, (m) => [
      round(base[0] * (1 - m[3]) + m[0], 4),
      round(base[1] * (1 - m[3]) + m[1], 4),
      round(base[2] * (1 - m[3]) + m[2], 4),
      1,
    ]),
    o: track(states, (m) => round(opacity * m[4], 2)),
  };
}

/** Untinted: mix 0, opacity factor 1. */
const NEUTRAL_TINT = Float64Array.of(0, 0, 0, 0, 1);

/** A property key-framed on every frame (linear in-between), or still when it never changes. */
function track<T>(values: T[], toLottie: (v: T) => unknown) {
  const first = JSON.stringify(values[0]);
  if (values.every((v) => JSON.stringify(v) === first)) return still(toLottie(values[0]));
  return {
    a: 1,
    k: values.map((v, f) =>
      f < values.length - 1
        ? { t: f, s: wrap(toLottie(v)), i: { x: [1], y: [1] }, o: { x: [0], y: [0] } }
        : { t: f, s: wrap(toLottie(v)) },
    ),
  };
}

/** Key-frame values are arrays, a scalar's too. */
function wrap(v: unknown): unknown[] {
  return Array.isArray(v) ? v : [v];
}

function solidLayer(index: number, w: number, h: number, color: string, frames: number) {
  return {
    ddd: 0,
    ind: index,
    ty: 1,
    nm: 'background',
    sr: 1,
    ks: layerTransform(),
    ao: 0,
    sw: w,
    sh: h,
    sc: colord(color).toHex().slice(0, 7),
    ip: 0,
    op: frames,
    st: 0,
    bm: 0,
  };
}

const still = (k: unknown) => ({ a: 0, k });

function layerTransform() {
  return {
    o: still(100),
    r: still(0),
    p: still([0, 0, 0]),
    a: still([0, 0, 0]),
    s: still([100, 100, 100]),
  };
}

function groupTransform() {
  return {
    ty: 'tr',
    p: still([0, 0]),
    a: still([0, 0]),
    s: still([100, 100]),
    r: still(0),
    o: still(100),
    sk: still(0),
    sa: still(0),
  };
}

/**
 * n points spaced evenly by arc length along the polyline (the closing segment
 * included when closed), first on the first sample, so every frame's path has
 * the same vertex count.
 */
export function resample(poly: Float64Array, n: number, closed: boolean): [number, number][] {
  const count = poly.length >> 1;
  if (count === 0) return Array.from({ length: n }, () => [0, 0]);
  const segments = closed && count > 2 ? count : count - 1;
  const cum = new Float64Array(segments + 1);
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % count;
    cum[i + 1] = cum[i] + Math.hypot(poly[2 * j] - poly[2 * i], poly[2 * j + 1] - poly[2 * i + 1]);
  }
  const total = cum[segments];
  const out: [number, number][] = [];
  // A closed path returns to its start by itself: its n points leave the last gap open.
  const steps = closed ? n : n - 1;
  let seg = 0;
  for (let k = 0; k < n; k++) {
    const d = total === 0 ? 0 : (total * k) / steps;
    while (seg < segments - 1 && cum[seg + 1] < d) seg++;
    const j = (seg + 1) % count;
    const len = cum[seg + 1] - cum[seg];
    const u = len > 0 ? (d - cum[seg]) / len : 0;
    const x = poly[2 * seg] + u * (poly[2 * j] - poly[2 * seg]);
    const y = poly[2 * seg + 1] + u * (poly[2 * j + 1] - poly[2 * seg + 1]);
    out.push([round(x, 1), round(y, 1)]);
  }
  return out;
}

/**
 * Bézier handles (relative to their vertex, as Lottie has them) for a curve through
 * the vertices: ±(next − previous)/6, Catmull-Rom's; none at an open line's ends
 * and at sharp corners.
 */
function smoothTangents(
  v: [number, number][],
  closed: boolean,
): { i: [number, number][]; o: [number, number][] } {
  const n = v.length;
  const i: [number, number][] = [];
  const o: [number, number][] = [];
  for (let k = 0; k < n; k++) {
    const a = closed ? v[(k - 1 + n) % n] : v[k - 1];
    const c = closed ? v[(k + 1) % n] : v[k + 1];
    const b = v[k];
    if (!a || !c) {
      i.push([0, 0]);
      o.push([0, 0]);
      continue;
    }
    const ux = b[0] - a[0];
    const uy = b[1] - a[1];
    const wx = c[0] - b[0];
    const wy = c[1] - b[1];
    const cos = (ux * wx + uy * wy) / (Math.hypot(ux, uy) * Math.hypot(wx, wy) || 1);
    if (cos < CORNER_COS) {
      i.push([0, 0]);
      o.push([0, 0]);
      continue;
    }
    const tx = (c[0] - a[0]) / 6;
    const ty = (c[1] - a[1]) / 6;
    o.push([round(tx, 1), round(ty, 1)]);
    i.push([round(-tx, 1), round(-ty, 1)]);
  }
  return { i, o };
}

/** A CSS colour as Lottie's [r, g, b, 1], 0..1. */
function rgba(css: string): [number, number, number, number] {
  const { r, g, b } = colord(css).toRgb();
  return [round(r / 255, 4), round(g / 255, 4), round(b / 255, 4), 1];
}

/** Opacity in percent: the stroke's, times the colour's own alpha. */
function opacityPercent(css: string, opacity: number): number {
  return round(100 * Math.max(0, Math.min(1, opacity)) * colord(css).alpha(), 2);
}

function round(v: number, digits = 2): number {
  const f = 10 ** digits;
  return Math.round(v * f) / f;
}
