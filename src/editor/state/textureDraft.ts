/**
 * The image the user has loaded with `Load texture` and not yet lassoed: where it
 * sits on the canvas (scene px) while they place and size it. It is not part of the
 * document until a lasso turns part of it into a textured stroke, so it lives in a
 * store of its own (the canvas's texture tool reads and moves it).
 */
import { createStore } from 'zustand/vanilla';

export interface TextureDraft {
  /** A data URL of the loaded image, or null when no image is being placed. */
  image: string | null;
  /** Placement on the canvas, scene px. */
  x: number;
  y: number;
  width: number;
  height: number;
}

export const textureDraft = createStore<TextureDraft>()(() => ({
  image: null,
  x: 0,
  y: 0,
  width: 0,
  height: 0,
}));

/** The share of the scene a freshly loaded image covers at most, so it can be seen whole. */
const FIRST_FIT = 0.6;

/**
 * Puts a loaded image in the middle of the scene, scaled down (never up) to fit
 * within 60 % of it, keeping its aspect.
 */
export function placeTexture(
  image: string,
  naturalWidth: number,
  naturalHeight: number,
  scene: { width: number; height: number },
): void {
  const fit = Math.min(
    1,
    (scene.width * FIRST_FIT) / naturalWidth,
    (scene.height * FIRST_FIT) / naturalHeight,
  );
  const width = Math.max(1, naturalWidth * fit);
  const height = Math.max(1, naturalHeight * fit);
  textureDraft.setState({
    image,
    x: (scene.width - width) / 2,
    y: (scene.height - height) / 2,
    width,
    height,
  });
}

/** Forget the image being placed (after the lasso, or when the user gives up). */
export function clearTextureDraft(): void {
  textureDraft.setState({ image: null, x: 0, y: 0, width: 0, height: 0 });
}
