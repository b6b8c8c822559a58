/**
 * A modal dialog (Export, Keyboard shortcuts) has the keys: the editor under it must
 * not switch tools, play or undo while it is open.
 */
export function modalOpen(): boolean {
  return document.querySelector('dialog:modal') !== null;
}
