import { useEffect, useId, useState } from 'react';
import { isTextEntry } from '../persistence/shortcuts.ts';
import { modalOpen } from './modalOpen.ts';
import { useModalDialog } from './useModalDialog.ts';

/** The keys and gestures of the editor, by what they are for (⌘ on a Mac for Ctrl). */
const SHORTCUTS: { group: string; rows: [keys: string, does: string][] }[] = [
  {
    group: 'Tools',
    rows: [
      ['B', 'Draw, with the brush'],
      ['V', 'Draw, Select a stroke'],
      ['E', 'Energy brush'],
      ['Esc', 'Drop the selection (then, in Draw, back to the brush); stop a drag'],
      ['Delete, Backspace', 'Remove the selected stroke, brush or force'],
    ],
  },
  {
    group: 'Energy brush',
    rows: [
      ['Drag a handle', 'Move the brush or force (drop it off the canvas: delete it)'],
      ['Alt+drag on a handle', 'A new brush starting there (Option on a Mac)'],
    ],
  },
  {
    group: 'Animation',
    rows: [
      ['Space', 'Play / Pause'],
      ['.', 'One frame on, while paused'],
      ['R', 'Reset: every stroke back to its drawn shape'],
    ],
  },
  {
    group: 'Timeline',
    rows: [
      ['Drag on the timeline', 'Scrub to a frame (pauses): what playing to it shows'],
      ['Home', 'Frame 0'],
      ['End', 'The export range’s last frame'],
      ['←  /  →', 'A frame back / on, while paused (Shift: 10 frames)'],
      ['I  /  O', 'The export range starts / ends at the playhead'],
      ['Drag a range end', 'Set the export range (the Export dialog’s Start and Duration)'],
    ],
  },
  {
    group: 'View',
    rows: [
      ['Space + drag, middle button drag', 'Pan'],
      ['Wheel, two-finger pinch', 'Zoom around the pointer'],
      ['+  /  −', 'Zoom in / out'],
      ['Shift+0', 'Show at 100 %'],
      ['Shift+1', 'Fit the whole scene'],
    ],
  },
  {
    group: 'Document',
    rows: [
      ['Ctrl+Z', 'Undo'],
      ['Ctrl+Shift+Z (Ctrl+Y on Windows)', 'Redo'],
      ['Ctrl+S', 'Save (Ctrl+Shift+S: save as)'],
      ['Ctrl+O', 'Open'],
      ['Ctrl+Alt+N', 'New scene (Undo brings the old one back)'],
    ],
  },
  {
    group: 'Layers (on a focused layer)',
    rows: [
      ['Alt+↑  /  Alt+↓', 'Move the layer up / down'],
      ['F2, or double-click the name', 'Rename (Enter keeps the name, Esc cancels)'],
      ['Enter', 'Make it the active layer'],
    ],
  },
];

/**
 * `Keyboard shortcuts` in the top bar (and the ? key): a dialog listing what the
 * keys and gestures do, so that none of them has to be guessed.
 */
export function ShortcutsButton() {
  const [open, setOpen] = useState(false);
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      if (e.key !== '?' || e.defaultPrevented || isTextEntry(e.target) || modalOpen()) return;
      // AltGr (some layouts type ? with it) reports as Ctrl+Alt: not a shortcut.
      if ((e.ctrlKey || e.metaKey || e.altKey) && !e.getModifierState('AltGraph')) return;
      e.preventDefault();
      setOpen(true);
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
  return (
    <>
      <button
        type="button"
        className="shortcuts-button"
        aria-haspopup="dialog"
        aria-label="Keyboard shortcuts"
        title="Keyboard shortcuts (?)"
        onClick={() => setOpen(true)}
      >
        ?
      </button>
      {open && <ShortcutsDialog onClose={() => setOpen(false)} />}
    </>
  );
}

function ShortcutsDialog({ onClose }: { onClose(): void }) {
  const modal = useModalDialog(onClose);
  const id = useId();
  return (
    <dialog
      {...modal}
      className="shortcuts-dialog"
      aria-labelledby={`${id}-title`}
      // A press on the backdrop (outside the dialog's box) closes it too.
      onClick={(e) => {
        if (e.target === e.currentTarget) onClose();
      }}
    >
      <div className="shortcuts-body">
        <header className="export-head">
          <h2 id={`${id}-title`}>Keyboard shortcuts</h2>
          <span className="export-sub">⌘ for Ctrl on a Mac</span>
        </header>
        <div className="shortcuts-groups">
          {SHORTCUTS.map(({ group, rows }) => (
            <section key={group} aria-label={group}>
              <h3>{group}</h3>
              <dl>
                {rows.map(([keys, does]) => (
                  <div key={keys}>
                    <dt>{keys}</dt>
                    <dd>{does}</dd>
                  </div>
                ))}
              </dl>
            </section>
          ))}
        </div>
        <footer className="shortcuts-foot">
          <button type="button" onClick={onClose}>
            Close
          </button>
        </footer>
      </div>
    </dialog>
  );
}
