import { useEffect, useRef } from 'react';
import type { LiveSimulation } from '../live/LiveSimulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { CanvasController } from './CanvasController.ts';

interface Props {
  store: EditorStore;
  sim: LiveSimulation;
}

/**
 * The main canvas: fills its parent (which must have a definite size), shows the
 * live animation and takes the pointer for the active tool. The work is done by
 * `CanvasController`; React only mounts and unmounts it.
 */
export function EditorCanvas({ store, sim }: Props) {
  const ref = useRef<HTMLCanvasElement>(null);

  useEffect(() => {
    const canvas = ref.current;
    if (!canvas) return;
    const controller = new CanvasController(canvas, store, sim);
    // Browser tests read the document and the frame through these (`page.evaluate`).
    const w = window as unknown as Record<string, unknown>;
    w.__ebStore = store;
    w.__ebSim = sim;
    return () => controller.dispose();
  }, [store, sim]);

  return (
    <canvas
      ref={ref}
      className="editor-canvas"
      // Focusable (a press moves focus off the last button) but not a tab stop: it has no keys.
      tabIndex={-1}
      role="application"
      aria-label="Drawing canvas"
      aria-roledescription="drawing canvas"
      style={{
        display: 'block',
        width: '100%',
        height: '100%',
        // Pens and fingers draw; the browser must not scroll or zoom the page with them.
        touchAction: 'none',
        outline: 'none',
        userSelect: 'none',
      }}
    />
  );
}
