/**
 * Inputs that take no text: a key pressed on them is a shortcut. The union of the
 * two lists the editor had: `image` and `reset` (the canvas's list lacked them) take
 * no text either, and none of the nine is typed into, so on all of them B is a tool,
 * not a letter. What Space presses on such a control is the play binding's concern.
 */
const NON_TEXT_INPUTS = new Set([
  'button',
  'checkbox',
  'color',
  'file',
  'image',
  'radio',
  'range',
  'reset',
  'submit',
]);

/**
 * Whether a key pressed on `target` goes into a text field (a text input, a
 * textarea, a select's type-ahead, editable content): the field keeps it.
 * By tag name rather than `instanceof`, so the keymap's tests need no DOM.
 */
export function isTyping(target: EventTarget | null): boolean {
  const el = target as { tagName?: unknown; isContentEditable?: boolean; type?: string } | null;
  if (el === null || typeof el.tagName !== 'string') return false;
  if (el.isContentEditable === true) return true;
  const tag = el.tagName.toUpperCase();
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  return tag === 'INPUT' && !NON_TEXT_INPUTS.has(el.type ?? 'text');
}
