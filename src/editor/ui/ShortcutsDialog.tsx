import { useEffect, useId, useState } from 'react';
import { BINDINGS, editorKeymap, withKeys } from '../keys/bindings.ts';
import type { Binding } from '../keys/keymap.ts';
import { useModalDialog } from '../controls/useModalDialog.ts';

/** The help's sections, in the keymap's order: what each key and gesture is for. */
export function helpGroups(bindings: readonly Binding[]): { group: string; rows: Binding[] }[] {
  const groups: { group: string; rows: Binding[] }[] = [];
  for (const b of bindings) {
    if (b.unlisted) continue;
    let g = groups.find((g) => g.group === b.group);
    if (!g) groups.push((g = { group: b.group, rows: [] }));
    g.rows.push(b);
  }
  return groups;
}

/**
 * `Keyboard shortcuts` in the top bar (and the ? key): a dialog listing what the
 * keys and gestures do, so that none of them has to be guessed.
 */
export function ShortcutsButton() {
  const [open, setOpen] = useState(false);
  useEffect(() => editorKeymap.register('help', () => (setOpen(true), true)), []);
  return (
    <>
      <button
        type="button"
        className="shortcuts-button"
        aria-haspopup="dialog"
        aria-label="Keyboard shortcuts"
        title={withKeys('Keyboard shortcuts', 'help')}
        onClick={() => setOpen(true)}
      >
        ?
      </button>
      {open && <ShortcutsDialog onClose={() => setOpen(false)} />}
    </>
  );
}

/** The dialog itself, listing `BINDINGS`. */
export function ShortcutsDialog({ onClose }: { onClose(): void }) {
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
          {helpGroups(BINDINGS).map(({ group, rows }) => (
            <section key={group} aria-label={group}>
              <h3>{group}</h3>
              <dl>
                {rows.map((b) => (
                  <div key={b.keys}>
                    <dt>{b.keys}</dt>
                    <dd>{b.description}</dd>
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
