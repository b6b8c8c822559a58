/**
 * The paint worker: started by the scene worker, it holds the scene canvas and
 * paints the frame copies it is sent. Painting a large scene (rasterizing, in
 * software where there is no GPU) takes longer than a step; with the painting here,
 * the scene worker steps frame N+1 while this thread paints frame N, on another core.
 */
import { drawableFrame, frameBuffers } from './copyFrame.ts';
import { ScenePainter } from './ScenePainter.ts';
import { sampledVelocityAt } from './sampledField.ts';
import type { FromPainter, ToPainter } from './workerMessages.ts';

/** What this file uses of a dedicated worker's global scope (the DOM typings lack it). */
interface WorkerScope {
  onmessage: ((e: MessageEvent<ToPainter>) => void) | null;
  postMessage(message: FromPainter, transfer?: Transferable[]): void;
}

const scope = self as unknown as WorkerScope;
const painter = new ScenePainter(() => scope.postMessage({ type: 'decoded' }));

scope.onmessage = (e: MessageEvent<ToPainter>) => {
  const m = e.data;
  try {
    switch (m.type) {
      case 'canvas':
        painter.attach(m.canvas);
        break;
      case 'detach':
        painter.detach();
        break;
      case 'images':
        painter.forgetUnused(m.used);
        break;
      case 'paint': {
        const frame = { ...drawableFrame(m.frame), velocityAt: sampledVelocityAt(m.field) };
        const paintMs = painter.paint(frame, m.paint, m.width, m.height);
        // The canvas commits when this task ends; the copy goes back for the tools.
        scope.postMessage(
          { type: 'painted', paintMs, frame: m.frame },
          frameBuffers(m.frame) as Transferable[],
        );
        break;
      }
    }
  } catch (error) {
    scope.postMessage({
      type: 'error',
      message: error instanceof Error ? error.message : String(error),
    });
  }
};
