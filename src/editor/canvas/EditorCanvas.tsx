import { useEffect, useRef, useState } from 'react';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { CanvasController } from './CanvasController.ts';
import { ViewControls } from './ViewControls.tsx';
import { importSvgPicked, isSvgFile } from '../persistence/index.ts';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

const FILL = {
  position: 'absolute',
  inset: 0,
  display: 'block',
  width: '100%',
  height: '100%',
} as const;

/**
 * The main canvas: fills its parent (which must have a definite size), shows the
 * live animation and takes the pointer for the active tool. It is two canvases,
 * the scene below and the tools' overlay on top (see CanvasController); React
 * only mounts and unmounts them.
 */
export function EditorCanvas({ store, sim }: Props) {
  const stage = useRef<HTMLDivElement>(null);
  const ref = useRef<HTMLCanvasElement>(null);
  const [controller, setController] = useState<CanvasController | null>(null);

  useEffect(() => {
    const canvas = ref.current;
    const parent = stage.current;
    if (!canvas || !parent) return;
    // A canvas handed to a worker cannot be taken back, so each mount makes its own.
    const scene = document.createElement('canvas');
    scene.className = 'editor-scene';
    scene.setAttribute('aria-hidden', 'true');
    Object.assign(scene.style, FILL);
    parent.prepend(scene);
    const controller = new CanvasController(canvas, scene, store, sim);
    setController(controller);
    // Browser tests read the document and the frame through these (`page.evaluate`).
    const w = window as unknown as Record<string, unknown>;
    w.__ebStore = store;
    w.__ebSim = sim;
    return () => {
      setController(null);
      // The controller's element: a restarted painter may have replaced the first.
      controller.sceneElement.remove();
      controller.dispose();
    };
  }, [store, sim]);

  // An .svg dropped on the canvas is imported, as with the top bar's Import.
  const svgOf = (e: React.DragEvent) =>
    [...e.dataTransfer.items].some((i) => i.kind === 'file' && i.type === 'image/svg+xml') ||
    [...e.dataTransfer.files].some(isSvgFile);
  const onDragOver = (e: React.DragEvent) => {
    if (!svgOf(e)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
  };
  const onDrop = (e: React.DragEvent) => {
    const file = [...e.dataTransfer.files].find(isSvgFile);
    if (!file) return;
    e.preventDefault();
    importSvgPicked(store, file).catch((err: unknown) =>
      store
        .getState()
        .notify('error', `Import failed: ${err instanceof Error ? err.message : String(err)}`),
    );
  };

  return (
    <div
      ref={stage}
      style={{ position: 'relative', width: '100%', height: '100%' }}
      onDragOver={onDragOver}
      onDrop={onDrop}
    >
      <canvas
        ref={ref}
        className="editor-canvas"
        // Focusable (a press moves focus off the last button) but not a tab stop: it has no keys.
        tabIndex={-1}
        role="application"
        aria-label="Drawing canvas"
        aria-roledescription="drawing canvas"
        style={{
          ...FILL,
          // Pens and fingers draw; the browser must not scroll or zoom the page with them.
          touchAction: 'none',
          outline: 'none',
          userSelect: 'none',
        }}
      />
      {controller && <ViewControls controller={controller} />}
    </div>
  );
}
