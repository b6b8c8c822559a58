/**
 * A modal dialog (Export, Keyboard shortcuts) has the keys: the editor under it must
 * not switch tools, play or undo while it is open.
 */
export function modalOpen(): boolean {
  try {
    return document.querySelector('dialog:modal') !== null;
  } catch {
    // A browser without :modal (before Chrome 105, Safari 15.6): any open dialog.
    return document.querySelector('dialog[open]') !== null;
  }
}
