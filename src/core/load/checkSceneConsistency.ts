import { readImageHeader } from './imageHeader.ts';
import { printable } from '../format/printable.ts';
import { DATA_URL } from '../format/sceneSchema.ts';
import { BUILTIN_PARTICLES } from '../format/scene.ts';
import { SCENE_LIMITS as L } from '../format/sceneLimits.ts';
import { formatPath, type SceneError } from '../format/sceneError.ts';

type Path = (string | number)[];

/**
 * The rules that span objects, which a per-object schema cannot state: ids unique
 * within their kind (strokes and brushes across all layers), custom particle ids
 * distinct from the built-in ones, brushes naming a particle that exists, fields of
 * 2·n·n numbers, the budget of initial samples and of texture data.
 *
 * It reads the document before the schema has vouched for it (so that these errors
 * are reported together with the schema's), so every value is looked at defensively
 * and whatever has the wrong type is skipped: the schema reports that.
 */
export function checkSceneConsistency(doc: Record<string, unknown>): SceneError[] {
  const errors: SceneError[] = [];
  const error = (path: Path, message: string) => errors.push({ path: formatPath(path), message });

  const ids = {
    layer: new Map<string, Path>(),
    stroke: new Map<string, Path>(),
    brush: new Map<string, Path>(),
    force: new Map<string, Path>(),
    particle: new Map<string, Path>(),
  };
  const unique = (kind: keyof typeof ids, obj: Record<string, unknown>, path: Path) => {
    const id = obj.id;
    if (typeof id !== 'string') return;
    const first = ids[kind].get(id);
    if (first)
      error([...path, 'id'], `duplicate ${kind} id ${quote(id)} (also at ${formatPath(first)})`);
    else ids[kind].set(id, path);
  };

  each(doc.particles, ['particles'], (p, path) => {
    unique('particle', p, path);
    if (typeof p.id === 'string' && (BUILTIN_PARTICLES as readonly string[]).includes(p.id)) {
      error(
        [...path, 'id'],
        `${quote(p.id)} is a built-in particle; a custom particle needs another id`,
      );
    }
    const n = p.resolution;
    if (typeof n !== 'number' || !Number.isInteger(n) || n < L.minResolution || n > L.maxResolution)
      return;
    each(p.keyframes, [...path, 'keyframes'], (k, kpath) => {
      if (Array.isArray(k.field) && k.field.length !== 2 * n * n) {
        error(
          [...kpath, 'field'],
          `must have 2·n·n = ${2 * n * n} numbers for resolution ${n} (has ${k.field.length})`,
        );
      }
    });
  });

  let samples = 0;
  let imageChars = 0;
  /** Pixels of the distinct images (strokes sharing an image share its decoding). */
  let imagePixels = 0;
  const imagesSeen = new Set<string>();
  /** The header of a texture's image: refused if it is not one, or too large to decode. */
  const checkImage = (url: string, path: Path) => {
    // A malformed data URL is the schema's to report.
    if (url.length > L.maxImageChars || !DATA_URL.test(url) || imagesSeen.has(url)) return;
    imagesSeen.add(url);
    const checked = checkTextureImage(url);
    if (!checked.ok) error(path, checked.message);
    else imagePixels += checked.pixels;
  };
  let overSamples = false;
  each(doc.layers, ['layers'], (layer, lpath) => {
    unique('layer', layer, lpath);
    each(layer.strokes, [...lpath, 'strokes'], (s, spath) => {
      unique('stroke', s, spath);
      const n = estimateSamples(s.points, s.closed === true);
      if (n > L.maxSamples) {
        error(
          [...spath, 'points'],
          `is too long: about ${n} samples at ${L.sampleSpacing} px; a scene may have at most ${L.maxSamples}`,
        );
        overSamples = true;
      }
      samples += n;
      const t = s.texture;
      if (isRecord(t) && typeof t.image === 'string') {
        imageChars += t.image.length;
        checkImage(t.image, [...spath, 'texture', 'image']);
      }
    });
    each(layer.forces, [...lpath, 'forces'], (f, fpath) => {
      unique('force', f, fpath);
      const n = Array.isArray(f.path) ? f.path.length : 0;
      if (f.kind === 'wind' && n < 2) {
        error([...fpath, 'path'], `a steady wind needs a path of 2 points or more (has ${n})`);
      } else if ((f.kind === 'attractor' || f.kind === 'repeller') && n < 1) {
        error([...fpath, 'path'], `an ${f.kind} needs its point, as [[x, y]]`);
      }
    });
    each(layer.brushes, [...lpath, 'brushes'], (b, bpath) => {
      unique('brush', b, bpath);
      const p = b.particle;
      if (
        typeof p === 'string' &&
        !(BUILTIN_PARTICLES as readonly string[]).includes(p) &&
        !ids.particle.has(p)
      ) {
        error([...bpath, 'particle'], `unknown particle ${quote(p)}`);
      }
    });
  });
  if (samples > L.maxSamples && !overSamples) {
    error(
      ['layers'],
      `the strokes need about ${samples} samples at ${L.sampleSpacing} px in all; at most ${L.maxSamples} are allowed`,
    );
  }
  if (imagePixels > L.maxTotalImagePixels) {
    error(
      ['layers'],
      `the textures' images hold ${megapixels(imagePixels)} Mpx in all, decoded; at most ${megapixels(L.maxTotalImagePixels)} Mpx are allowed`,
    );
  }
  if (imageChars > L.maxTotalImageChars) {
    error(
      ['layers'],
      `the textures hold ${imageChars} characters of image data in all; at most ${L.maxTotalImageChars} are allowed`,
    );
  }
  return errors;
}

/**
 * Initial samples of a stroke, as sampling every 6 px of the drawn polyline gives:
 * round(length / 6) + 1. Only finite coordinate pairs count; the schema rejects the rest.
 */
export function estimateSamples(points: unknown, closed: boolean): number {
  if (!Array.isArray(points) || points.length === 0) return 0;
  let length = 0;
  let started = false;
  let x0 = 0;
  let y0 = 0;
  let px = 0;
  let py = 0;
  for (let i = 0; i < points.length; i++) {
    const p: unknown = points[i];
    if (!Array.isArray(p)) continue;
    const x: unknown = p[0];
    const y: unknown = p[1];
    if (typeof x !== 'number' || typeof y !== 'number') continue;
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    if (started) length += Math.sqrt((x - px) * (x - px) + (y - py) * (y - py));
    else {
      started = true;
      x0 = x;
      y0 = y;
    }
    px = x;
    py = y;
  }
  if (closed && started) length += Math.sqrt((x0 - px) * (x0 - px) + (y0 - py) * (y0 - py));
  return Math.round(length / L.sampleSpacing) + 1;
}

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** Call `fn` for each object element of `list`, if it is an array. */
function each(
  list: unknown,
  path: Path,
  fn: (obj: Record<string, unknown>, path: Path) => void,
): void {
  if (!Array.isArray(list)) return;
  for (let i = 0; i < list.length; i++) {
    const el: unknown = list[i];
    if (isRecord(el)) fn(el, [...path, i]);
  }
}

/**
 * Whether a texture's image (a data URL) can be decoded within the limits, by its
 * header alone: not an image, cut short, or too many pixels is a message saying so
 * (`is a 30000×30000 PNG (900 Mpx decoded); …`); otherwise its decoded pixel count.
 */
export function checkTextureImage(
  url: string,
): { ok: true; pixels: number } | { ok: false; message: string } {
  const header = readImageHeader(url);
  if (!header.ok) return header;
  const { kind, width, height } = header;
  const pixels = width * height;
  if (width > L.maxImageSide || height > L.maxImageSide || pixels > L.maxImagePixels) {
    return {
      ok: false,
      message: `is a ${width}×${height} ${kind} (${megapixels(pixels)} Mpx decoded); an image may have at most ${megapixels(L.maxImagePixels)} Mpx and ${L.maxImageSide} px on a side`,
    };
  }
  return { ok: true, pixels };
}

function megapixels(pixels: number): string {
  return String(Math.round(pixels / 1e5) / 10);
}

/** An id in a message, cut short if a hostile one is long. */
function quote(id: string): string {
  return printable(JSON.stringify(id.length > 80 ? id.slice(0, 80) + '…' : id));
}
