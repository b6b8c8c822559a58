import { useState } from 'react';
import { useStore } from 'zustand';
import {
  importSvgFile,
  openSceneFile,
  saveSceneFile,
  startNewScene,
} from '../persistence/index.ts';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { ExportDialog } from '../export/ExportDialog.tsx';
import { ExportProgress } from '../export/ExportProgress.tsx';
import { keysOf } from '../keys/bindings.ts';
import { RecentWorkButton } from './RecentWork.tsx';
import { ShortcutsButton } from './ShortcutsDialog.tsx';
import {
  ExportIcon,
  ImportIcon,
  NewIcon,
  OpenIcon,
  RedoIcon,
  SaveIcon,
  UndoIcon,
} from '../controls/Icons.tsx';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/** The bar that is always there: history and the document's file (playback is on the timeline). */
export function TopBar({ store, sim }: Props) {
  const undoLabel = useStore(store, (s) => s.history.past.at(-1)?.label ?? null);
  const redoLabel = useStore(store, (s) => s.history.future.at(-1)?.label ?? null);
  const size = useStore(store, (s) => `${s.doc.width} × ${s.doc.height}`);
  const fps = useStore(store, (s) => s.doc.fps);
  const [exporting, setExporting] = useState(false);

  // Failures of the file commands are shown, not lost in the console.
  const run = (what: string, task: () => Promise<void>) => {
    task().catch((e: unknown) =>
      store
        .getState()
        .notify('error', `${what} failed: ${e instanceof Error ? e.message : String(e)}`),
    );
  };

  return (
    <header className="topbar">
      <div className="brand">Energy Brushes</div>

      <div className="group" role="group" aria-label="History">
        <button
          type="button"
          disabled={undoLabel === null}
          title={undoLabel === null ? 'Nothing to undo' : `Undo ${undoLabel}`}
          onClick={() => store.getState().undo()}
        >
          <UndoIcon />
          Undo
        </button>
        <button
          type="button"
          disabled={redoLabel === null}
          title={redoLabel === null ? 'Nothing to redo' : `Redo ${redoLabel}`}
          onClick={() => store.getState().redo()}
        >
          <RedoIcon />
          Redo
        </button>
      </div>

      <div className="group" role="group" aria-label="File">
        <button
          type="button"
          title={`New scene: blank, one layer (${keysOf('newScene')}); Undo brings this one back`}
          onClick={() => startNewScene(store)}
        >
          <NewIcon />
          New
        </button>
        <button
          type="button"
          title="Open a scene file"
          onClick={() => run('Open', () => openSceneFile(store))}
        >
          <OpenIcon />
          Open
        </button>
        <RecentWorkButton />
        <button
          type="button"
          title="Import an SVG drawing into new layers (or drop an .svg on the canvas)"
          onClick={() => run('Import', () => importSvgFile(store))}
        >
          <ImportIcon />
          Import
        </button>
        <button
          type="button"
          title="Save the scene to a file"
          onClick={() => run('Save', () => saveSceneFile(store))}
        >
          <SaveIcon />
          Save
        </button>
        <ExportButton onClick={() => setExporting(true)} />
      </div>
      {exporting && <ExportDialog store={store} sim={sim} onClose={() => setExporting(false)} />}
      <ExportProgress />

      <div className="doc-size" title={`Scene size and frame rate: ${size} px · ${fps} fps`}>
        {size}
        <span className="doc-more"> px · {fps} fps</span>
      </div>
      <ShortcutsButton />
    </header>
  );
}

/** `Export` opens the Export dialog: every format, the current frame and the scene file among them. */
function ExportButton({ onClick }: { onClick(): void }) {
  return (
    <button
      type="button"
      aria-haspopup="dialog"
      title="Export the animation: GIF, MP4, WebM, PNG sequence, this frame, the scene file"
      onClick={onClick}
    >
      <ExportIcon />
      Export
    </button>
  );
}
