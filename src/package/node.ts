/**
 * `energy-brushes/node`: what needs Node — scene files read and written, textures
 * decoded and frames drawn with @napi-rs/canvas, and the encoders (PNG, GIF, MP4,
 * WebM) the command line uses.
 *
 * ```ts
 * import { readSceneFile, renderPng } from 'energy-brushes/node';
 * import { writeFile } from 'node:fs/promises';
 *
 * const loaded = await readSceneFile('smoke.json');
 * if (loaded.ok) await writeFile('frame.png', await renderPng(loaded.scene, { frame: 60 }));
 * ```
 *
 * @module energy-brushes/node
 */
import { readFile, writeFile } from 'node:fs/promises';
import { createCanvas, loadImage, type Image } from '@napi-rs/canvas';
import {
  compile,
  frameOf,
  parseSceneText,
  saveScene,
  step,
  type LoadResult,
  type Scene,
  type SceneError,
} from '../core/index.ts';
import { draw } from '../render/index.ts';
import { encodePng } from '../export/node/encodePng.ts';

export { createGifEncoder, encodeGif, createVideoEncoder, encodeVideo } from '../export/index.ts';
export type {
  GifEncoder,
  GifOptions,
  RGBAPixels,
  VideoContainer,
  VideoEncoder,
  VideoOptions,
} from '../export/index.ts';
export { encodePng };
export { installWebCodecs } from '../export/node/installWebCodecs.ts';
export { writePngSequence, pngSequenceName } from '../export/node/writePngSequence.ts';

/**
 * Reads a scene file and loads it (`parseSceneText`: JSON syntax errors with line
 * and column, then the loader's checks and migrations). A file that cannot be read
 * is an error at the empty path; this never throws.
 */
export async function readSceneFile(path: string): Promise<LoadResult> {
  let text: string;
  try {
    text = await readFile(path, 'utf8');
  } catch (e) {
    return { ok: false, errors: [{ path: '', message: `cannot read ${path}: ${errorText(e)}` }] };
  }
  return parseSceneText(text);
}

/** Writes a scene as the editor saves it (`saveScene`: JSON, unknown fields kept). */
export async function writeSceneFile(path: string, scene: Scene): Promise<void> {
  await writeFile(path, saveScene(scene));
}

/** The scene's texture images, decoded once each and keyed by data URL as `draw` takes them. */
export interface DecodedTextures {
  images: Map<string, Image>;
  /** A texture that does not decode, at its JSON path. */
  errors: SceneError[];
}

/** Decodes every texture of a scene with @napi-rs/canvas (several strokes may share one). */
export async function decodeTextures(scene: Scene): Promise<DecodedTextures> {
  const images = new Map<string, Image>();
  const errors: SceneError[] = [];
  for (const [l, layer] of scene.layers.entries()) {
    for (const [s, stroke] of layer.strokes.entries()) {
      const url = stroke.texture?.image;
      if (!url || images.has(url)) continue;
      try {
        const image = await loadImage(url);
        if (!(image.width > 0 && image.height > 0)) throw new Error('empty image');
        images.set(url, image);
      } catch (e) {
        const path = `layers[${l}].strokes[${s}].texture.image`;
        errors.push({ path, message: `cannot decode the image (${errorText(e)})` });
      }
    }
  }
  return { images, errors };
}

export interface RenderPngOptions {
  /** The frame to draw: the document's shapes are frame 0, then one step per frame. Default 0. */
  frame?: number;
  /** Output px per scene px; default 1. */
  scale?: number;
}

/**
 * One frame of a scene as a PNG file: compiled, stepped to `frame`, drawn at `scale`
 * with its textures, as `energy-brushes render scene.json --out frame.png` does.
 * Throws a RangeError for a texture that does not decode.
 */
export async function renderPng(scene: Scene, options: RenderPngOptions = {}): Promise<Buffer> {
  const { frame = 0, scale = 1 } = options;
  const { images, errors } = await decodeTextures(scene);
  if (errors.length > 0) throw new RangeError(`${errors[0].path}: ${errors[0].message}`);
  const world = compile(scene);
  for (let i = 0; i < frame; i++) step(world);
  const width = Math.max(1, Math.round(scene.width * scale));
  const height = Math.max(1, Math.round(scene.height * scale));
  const canvas = createCanvas(width, height);
  draw(canvas.getContext('2d'), frameOf(world), { scale, images });
  return canvas.encode('png');
}

function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}
