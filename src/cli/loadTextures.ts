import { loadImage, type Image } from '@napi-rs/canvas';
import type { Scene } from '../core/index.ts';
import { UserError } from './UserError.ts';

/**
 * Decodes every texture of the scene once (several strokes may share one image),
 * keyed by data URL as `draw` looks them up. A texture that does not decode is a
 * mistake in the file, reported at its JSON path.
 */
export async function loadTextures(scene: Scene, file: string): Promise<Map<string, Image>> {
  const images = new Map<string, Image>();
  const errors: string[] = [];
  for (const [l, layer] of scene.layers.entries()) {
    for (const [s, stroke] of layer.strokes.entries()) {
      const url = stroke.texture?.image;
      if (!url || images.has(url)) continue;
      try {
        const image = await loadImage(url);
        if (!(image.width > 0 && image.height > 0)) throw new Error('empty image');
        images.set(url, image);
      } catch (e) {
        errors.push(
          `${file}: layers[${l}].strokes[${s}].texture.image: cannot decode the image (${(e as Error).message})`,
        );
      }
    }
  }
  if (errors.length > 0) throw new UserError(errors);
  return images;
}
