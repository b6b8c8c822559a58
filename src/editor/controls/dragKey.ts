/*
 * Merge keys for slider drags. Edits with the same merge key in a row join one undo
 * step; a drag keeps one key from its first move to its release, and the next drag
 * of the same slider gets a new one, so two drags are two steps, as a person expects.
 */

let drag = 0;

/** The merge key of the drag in progress on the control `base` (e.g. `brush:b1:size`). */
export function dragKey(base: string): string {
  return `${base}#${drag}`;
}

/** The drag (or key step) is over: the next edit starts a new undo step. */
export function endDrag(): void {
  drag++;
}
