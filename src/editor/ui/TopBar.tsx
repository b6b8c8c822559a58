import { useEffect, useRef, useState, type KeyboardEvent as ReactKeyboardEvent } from 'react';
import { useStore } from 'zustand';
import { openSceneFile, saveSceneFile } from '../persistence/index.ts';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { ExportDialog } from '../export/ExportDialog.tsx';
import { ExportProgress } from '../export/ExportProgress.tsx';
import { exportFramePng } from './exportFramePng.ts';
import {
  ChevronIcon,
  ExportIcon,
  OpenIcon,
  PauseIcon,
  PlayIcon,
  RedoIcon,
  SaveIcon,
  UndoIcon,
} from './Icons.tsx';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/** How often the frame counter is read (ms): a few times a second is enough to read. */
const COUNTER_PERIOD = 200;

/** The bar that is always there: playback, history, and the document's file. */
export function TopBar({ store, sim }: Props) {
  const playing = useStore(store, (s) => s.playing);
  const undoLabel = useStore(store, (s) => s.history.past.at(-1)?.label ?? null);
  const redoLabel = useStore(store, (s) => s.history.future.at(-1)?.label ?? null);
  const size = useStore(store, (s) => `${s.doc.width} × ${s.doc.height} px · ${s.doc.fps} fps`);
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

      <div className="group" role="group" aria-label="Playback">
        <button
          type="button"
          className={playing ? 'play playing' : 'play'}
          title={playing ? 'Pause the animation (Space)' : 'Play the animation (Space)'}
          onClick={() => store.getState().set({ playing: !playing })}
        >
          {playing ? <PauseIcon /> : <PlayIcon />}
          {playing ? 'Pause' : 'Play'}
        </button>
        <FrameCounter sim={sim} />
      </div>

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
          title="Open a scene file"
          onClick={() => run('Open', () => openSceneFile(store))}
        >
          <OpenIcon />
          Open
        </button>
        <button
          type="button"
          title="Save the scene to a file"
          onClick={() => run('Save', () => saveSceneFile(store))}
        >
          <SaveIcon />
          Save
        </button>
        <ExportMenu
          onDialog={() => setExporting(true)}
          onPng={() => run('Export', () => exportFramePng(store, sim))}
          onScene={() => run('Save', () => saveSceneFile(store))}
        />
      </div>
      {exporting && <ExportDialog store={store} sim={sim} onClose={() => setExporting(false)} />}
      <ExportProgress />

      <div className="doc-size" title="Scene size and frame rate">
        {size}
      </div>
    </header>
  );
}

/**
 * The frame number, read from the world a few times a second and written straight
 * into the element: a React render per animation frame would cost the animation.
 */
function FrameCounter({ sim }: { sim: Simulation }) {
  const output = useRef<HTMLOutputElement>(null);
  useEffect(() => {
    const show = () => {
      if (output.current) output.current.value = `Frame ${sim.frameNumber}`;
    };
    show();
    const timer = setInterval(show, COUNTER_PERIOD);
    return () => clearInterval(timer);
  }, [sim]);
  return (
    <output ref={output} className="counter" aria-label="Frame counter">
      Frame 0
    </output>
  );
}

/** `Export`: the export dialog, and the two one-click exports. */
function ExportMenu({
  onDialog,
  onPng,
  onScene,
}: {
  onDialog(): void;
  onPng(): void;
  onScene(): void;
}) {
  const [open, setOpen] = useState(false);
  const root = useRef<HTMLDivElement>(null);
  const first = useRef<HTMLButtonElement>(null);

  // A click elsewhere or Esc closes the menu, as menus do.
  useEffect(() => {
    if (!open) return;
    first.current?.focus();
    const onPointer = (e: PointerEvent) => {
      if (!root.current?.contains(e.target as Node)) setOpen(false);
    };
    const onKey = (e: KeyboardEvent) => {
      if (e.key === 'Escape') {
        e.stopPropagation();
        setOpen(false);
      }
    };
    document.addEventListener('pointerdown', onPointer);
    document.addEventListener('keydown', onKey, true);
    return () => {
      document.removeEventListener('pointerdown', onPointer);
      document.removeEventListener('keydown', onKey, true);
    };
  }, [open]);

  const choose = (action: () => void) => {
    setOpen(false);
    action();
  };

  // Arrow keys move between the items, as in any menu.
  const onMenuKey = (e: ReactKeyboardEvent<HTMLDivElement>) => {
    if (e.key !== 'ArrowDown' && e.key !== 'ArrowUp') return;
    e.preventDefault();
    const items = [...e.currentTarget.querySelectorAll<HTMLButtonElement>('[role="menuitem"]')];
    const at = items.indexOf(document.activeElement as HTMLButtonElement);
    const next = (at + (e.key === 'ArrowDown' ? 1 : items.length - 1)) % items.length;
    items[next]?.focus();
  };

  return (
    <div className="menu-anchor" ref={root}>
      <button
        type="button"
        aria-haspopup="menu"
        aria-expanded={open}
        title="Export the animation"
        onClick={() => setOpen(!open)}
      >
        <ExportIcon />
        Export
        <ChevronIcon />
      </button>
      {open && (
        <div className="menu" role="menu" aria-label="Export" onKeyDown={onMenuKey}>
          <button type="button" role="menuitem" ref={first} onClick={() => choose(onDialog)}>
            Export…
            <span className="menu-hint" aria-hidden="true">
              GIF, video, PNG sequence
            </span>
          </button>
          <button type="button" role="menuitem" onClick={() => choose(onPng)}>
            PNG of this frame
            <span className="menu-hint" aria-hidden="true">
              image at scene size
            </span>
          </button>
          <button type="button" role="menuitem" onClick={() => choose(onScene)}>
            Scene file
            <span className="menu-hint" aria-hidden="true">
              same as Save
            </span>
          </button>
        </div>
      )}
    </div>
  );
}
