/**
 * `Export → PNG of this frame`: the frame on screen, drawn at the scene's own size
 * (one scene px per image px, whatever the zoom), without the editing overlays.
 */
import { draw } from '../../render/index.ts';
import { decodeTexture, textureUrls } from '../../player/textures.ts';
import { drawableFrame } from '../live/copyFrame.ts';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';

export async function exportFramePng(store: EditorStore, sim: Simulation): Promise<void> {
  const { doc, view } = store.getState();
  const images = new Map<string, HTMLImageElement>();
  // A texture that fails to decode costs its texture only, as on screen.
  await Promise.all(
    textureUrls(doc).map((url) =>
      decodeTexture(url).then(
        (image) => void images.set(url, image),
        () => undefined,
      ),
    ),
  );
  // A copy of the frame on screen; the export shows no velocity field, so the copy's
  // lack of one (it stays with the live world) costs nothing.
  const frame = drawableFrame(await sim.snapshot());
  const canvas = document.createElement('canvas');
  canvas.width = doc.width;
  canvas.height = doc.height;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('the browser gave no 2D canvas to draw the image on');
  draw(ctx, frame, { scale: 1, showFill: view.showFill, images });
  const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
  if (!blob) throw new Error('the browser could not encode the PNG');
  download(blob, `energy-brushes-frame-${String(frame.frame).padStart(4, '0')}.png`);
}

function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  // The download has started from the URL by now; keep it a moment for slow browsers.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
