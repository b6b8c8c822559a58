import type { Scene } from '../core/index.ts';

/** Every distinct texture image (data URL) the scene uses. */
export function textureUrls(scene: Scene): string[] {
  const urls = new Set<string>();
  for (const layer of scene.layers) {
    for (const stroke of layer.strokes) {
      if (stroke.texture?.image) urls.add(stroke.texture.image);
    }
  }
  return [...urls];
}

/**
 * Decodes one texture into an ImageBitmap, where there is no DOM (workers): the same
 * rule as below, a broken image costs its texture.
 */
export async function decodeBitmap(url: string): Promise<ImageBitmap> {
  return createImageBitmap(await (await fetch(url)).blob());
}

/**
 * Decodes one texture. Strokes whose image is not decoded yet (or never decodes)
 * are drawn without it, so a broken image costs its texture and nothing else.
 */
export async function decodeTexture(url: string): Promise<HTMLImageElement> {
  const image = new Image();
  image.src = url;
  await image.decode();
  if (!(image.naturalWidth > 0 && image.naturalHeight > 0)) throw new Error('empty image');
  return image;
}
