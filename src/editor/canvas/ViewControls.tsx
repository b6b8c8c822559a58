import { useCallback, useSyncExternalStore } from 'react';
import type { CanvasController } from './CanvasController.ts';

/**
 * The canvas's zoom, in its bottom-left corner as drawing tools have it: Zoom out,
 * the zoom as a percentage (a press shows the scene at 100 %), Zoom in, and Fit.
 * The wheel, a pinch and the keys (+, −, Shift+0, Shift+1) do the same.
 */
export function ViewControls({ controller }: { controller: CanvasController }) {
  const subscribe = useCallback((l: () => void) => controller.subscribeView(l), [controller]);
  const zoom = useSyncExternalStore(subscribe, () => controller.currentView.zoom);
  const percent = Math.round(zoom * 100);
  return (
    <div className="view-controls" role="toolbar" aria-label="Zoom">
      <button
        type="button"
        aria-label="Zoom out"
        title="Zoom out (−)"
        onClick={() => controller.zoomStep(-1)}
      >
        −
      </button>
      <button
        type="button"
        className="zoom-readout"
        aria-label={`Zoom ${percent} %, show at 100 %`}
        title="Show the scene at 100 % (Shift+0)"
        onClick={() => controller.actualSize()}
      >
        {percent} %
      </button>
      <button
        type="button"
        aria-label="Zoom in"
        title="Zoom in (+)"
        onClick={() => controller.zoomStep(1)}
      >
        +
      </button>
      <button
        type="button"
        title="Fit the whole scene in the window (Shift+1)"
        onClick={() => controller.fit()}
      >
        Fit
      </button>
    </div>
  );
}
