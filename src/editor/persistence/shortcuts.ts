/**
 * Keyboard shortcuts, after drawing tools' habits: Ctrl/Cmd+Z undo, Ctrl/Cmd+Shift+Z
 * and Ctrl+Y redo, Ctrl/Cmd+S save (Shift: save as), Ctrl/Cmd+O open, Ctrl/Cmd+Alt+N
 * new scene (Ctrl+N alone is the browser's new window, which a page cannot take), Space
 * play/pause, B draw, E energy brush, Delete/Backspace delete the selected brush, Esc
 * deselect, R reset.
 *
 * While the user types in a text field, the field keeps its keys (Ctrl+Z undoes the
 * typing, not the document); only Save and Open, which a text field has no use for,
 * still work there. Space is left to a control it presses (a button, a checkbox)
 * when the user moved there with the keyboard.
 */
import type { EditorStore } from '../state/editorStore.ts';
import { removeBrush, removeForce, removeStroke } from '../state/commands.ts';
import { panState } from '../canvas/panState.ts';
import { modalOpen } from '../ui/modalOpen.ts';
import { openSceneFile } from './openSceneFile.ts';
import { saveSceneFile } from './saveSceneFile.ts';
import { startNewScene } from './startNewScene.ts';

/** What the shortcuts need of the live simulation. */
export interface ResettableSimulation {
  reset(): void;
  stepOnce(): void;
}

/** Inputs that take no text: letters typed on them are shortcuts. */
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

/** Controls that Space presses or toggles by itself. */
const SPACE_CONTROLS =
  'button, select, textarea, summary, a[href], input:not([type=range]), [contenteditable]:not([contenteditable=false]), ' +
  '[role=button], [role=checkbox], [role=switch], [role=radio], [role=menuitem], [role=tab], [role=option]';

export function isTextEntry(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  return target instanceof HTMLInputElement && !NON_TEXT_INPUTS.has(target.type);
}

/**
 * Space belongs to a control a keyboard user moved to (it presses or toggles it). A
 * button merely left focused by a mouse click does not keep it: Space then plays or
 * pauses, as in drawing tools, instead of pressing "Add layer" again. (`:focus-visible`
 * cannot tell: Chromium turns it on for any key pressed on the focused element.)
 */
function spaceIsControls(target: EventTarget | null, pointerFocused: Element | null): boolean {
  if (!(target instanceof Element)) return false;
  const control = target.closest(SPACE_CONTROLS);
  if (control === null) return false;
  return isTextEntry(target) || (control !== pointerFocused && target !== pointerFocused);
}

/** A focus this soon after a pointer press came from the pointer (ms). */
const POINTER_FOCUS_WINDOW = 500;

/** The letter of a key whatever the layout: the character if Latin, else the key's position. */
function letter(e: KeyboardEvent): string | null {
  if (/^[a-z]$/i.test(e.key)) return e.key.toLowerCase();
  if (/^Key[A-Z]$/.test(e.code)) return e.code.slice(3).toLowerCase();
  return null;
}

export function installShortcuts(store: EditorStore, sim: ResettableSimulation): () => void {
  /** Space went down here (not in a field): its keyup may toggle playback. */
  let spaceDown = false;
  let lastPointerDown = -Infinity;
  /** The element focus went to by a pointer press, until focus moves again. */
  let pointerFocused: Element | null = null;
  const onPointerDown = (): void => {
    lastPointerDown = performance.now();
  };
  const onFocusIn = (e: FocusEvent): void => {
    const byPointer = performance.now() - lastPointerDown < POINTER_FOCUS_WINDOW;
    pointerFocused = byPointer && e.target instanceof Element ? e.target : null;
  };

  // Focus that moves after a key (Tab) moves by keyboard. Capture: a field that
  // stops its keys' propagation must not hide them from this.
  const onAnyKey = (): void => {
    lastPointerDown = -Infinity;
  };

  const onKeyDown = (e: KeyboardEvent): void => {
    if (e.defaultPrevented || e.isComposing) return;
    const typing = isTextEntry(e.target);
    const mod = e.ctrlKey || e.metaKey;
    const key = letter(e);
    const s = store.getState();
    if (modalOpen()) {
      // Nor may the browser's own Save page / Open file take Ctrl+S, Ctrl+O there.
      if (mod && (key === 's' || key === 'o')) e.preventDefault();
      return;
    }

    // AltGr reports as Ctrl+Alt: AltGr+N types a letter on some layouts, not a shortcut.
    if (mod && e.altKey && !e.shiftKey && key === 'n' && !e.getModifierState('AltGraph')) {
      if (typing) return;
      e.preventDefault();
      if (!e.repeat) startNewScene(store);
      return;
    }
    if (mod && !e.altKey) {
      if (key === 's') {
        e.preventDefault();
        if (!e.repeat) void saveSceneFile(store, { saveAs: e.shiftKey });
        return;
      }
      if (key === 'o' && !e.shiftKey) {
        e.preventDefault();
        if (!e.repeat) void openSceneFile(store);
        return;
      }
      if (typing) return;
      // Holding the keys repeats undo, as drawing tools do.
      if (key === 'z') {
        e.preventDefault();
        if (e.shiftKey) s.redo();
        else s.undo();
        return;
      }
      if (key === 'y' && e.ctrlKey && !e.shiftKey) {
        e.preventDefault();
        s.redo();
      }
      return;
    }
    if (typing || e.altKey || mod) return;

    if (e.code === 'Space' || e.key === ' ') {
      if (spaceIsControls(e.target, pointerFocused)) return;
      // No page scroll; whether it was a click or a pan is known at keyup.
      e.preventDefault();
      if (!e.repeat) {
        spaceDown = true;
        panState.spaceDragged = false;
      }
      return;
    }
    if (e.repeat) return;

    if (e.key === 'Delete' || e.key === 'Backspace') {
      if (s.tool === 'draw' && s.drawMode === 'select' && s.selectedStrokeId !== null) {
        e.preventDefault();
        s.edit('Delete stroke', removeStroke(s.selectedStrokeId));
      } else if (s.tool === 'energy' && s.selectedForceId !== null) {
        e.preventDefault();
        s.edit('Delete force', removeForce(s.selectedForceId));
      } else if (s.selectedBrushId !== null) {
        e.preventDefault();
        s.edit('Delete brush', removeBrush(s.selectedBrushId));
      }
      return;
    }
    if (e.key === 'Escape') {
      if (s.selectedStrokeId !== null) s.set({ selectedStrokeId: null });
      else if (s.selectedForceId !== null) s.set({ selectedForceId: null });
      else if (s.selectedBrushId !== null || s.drawMode !== 'brush') {
        s.set({ selectedBrushId: null, drawMode: 'brush' });
      }
      return;
    }
    switch (key) {
      case 'b':
        s.set({ tool: 'draw', drawMode: 'brush' });
        break;
      case 'v':
        s.set({ tool: 'draw', drawMode: 'select' });
        break;
      case 'e':
        s.set({ tool: 'energy' });
        break;
      case 'r':
        sim.reset();
        break;
    }
    // One frame on while paused, as the Next frame button.
    if (e.key === '.' && !s.playing) {
      e.preventDefault();
      sim.stepOnce();
    }
  };

  const onKeyUp = (e: KeyboardEvent): void => {
    if (!(e.code === 'Space' || e.key === ' ') || !spaceDown) return;
    spaceDown = false;
    // A focused button clicks on Space's keyup: not this time, the key was ours.
    e.preventDefault();
    // Held Space and dragged: that was a pan, not a play/pause.
    if (!panState.spaceDragged) {
      store.getState().set({ playing: !store.getState().playing });
    }
    panState.spaceDragged = false;
  };

  // Keys released in another window never reach us.
  const onBlur = (): void => {
    spaceDown = false;
  };

  window.addEventListener('keydown', onKeyDown);
  // Capture: read spaceDragged before the canvas's own keyup handler can clear it.
  window.addEventListener('keyup', onKeyUp, true);
  window.addEventListener('blur', onBlur);
  window.addEventListener('pointerdown', onPointerDown, true);
  window.addEventListener('keydown', onAnyKey, true);
  window.addEventListener('focusin', onFocusIn, true);
  return () => {
    window.removeEventListener('pointerdown', onPointerDown, true);
    window.removeEventListener('keydown', onAnyKey, true);
    window.removeEventListener('focusin', onFocusIn, true);
    window.removeEventListener('keydown', onKeyDown);
    window.removeEventListener('keyup', onKeyUp, true);
    window.removeEventListener('blur', onBlur);
  };
}
