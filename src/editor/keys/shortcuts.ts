/**
 * The keys of the document and the selection (the keymap, `keys/bindings.ts`, says
 * which keys and when): undo, redo, save, open, new scene, Delete and Esc on the
 * selection, Space to play or pause, R to reset.
 *
 * Space is left to a control it presses (a button, a checkbox) when the user moved
 * there with the keyboard; telling that needs where focus came from, tracked here.
 */
import type { EditorStore } from '../state/editorStore.ts';
import { removeBrush, removeForce, removeStroke } from '../state/commands.ts';
import { panState } from './panState.ts';
import { editorKeymap } from './bindings.ts';
import { isTyping } from './isTyping.ts';
import type { KeyLike } from './keymap.ts';
import { openSceneFile } from '../persistence/openSceneFile.ts';
import { saveSceneFile } from '../persistence/saveSceneFile.ts';
import { startNewScene } from '../persistence/startNewScene.ts';

/** What the shortcuts need of the live simulation. */
export interface ResettableSimulation {
  reset(): void;
}

/** Controls that Space presses or toggles by itself. */
const SPACE_CONTROLS =
  'button, select, textarea, summary, a[href], input:not([type=range]), [contenteditable]:not([contenteditable=false]), ' +
  '[role=button], [role=checkbox], [role=switch], [role=radio], [role=menuitem], [role=tab], [role=option]';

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
  return isTyping(target) || (control !== pointerFocused && target !== pointerFocused);
}

/** A focus this soon after a pointer press came from the pointer (ms). */
const POINTER_FOCUS_WINDOW = 500;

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
  // stops its keys' propagation must not hide them from this. It binds no key: the
  // keymap's listener is the one that does.
  const onAnyKey = (): void => {
    lastPointerDown = -Infinity;
  };

  // The selection's keys: Delete removes what is selected, Esc drops it a level at a time.
  const onDelete = (): boolean => {
    const s = store.getState();
    if (s.tool === 'draw' && s.drawMode === 'select' && s.selectedStrokeId !== null) {
      s.edit('Delete stroke', removeStroke(s.selectedStrokeId));
    } else if (s.tool === 'energy' && s.selectedForceId !== null) {
      s.edit('Delete force', removeForce(s.selectedForceId));
    } else if (s.selectedBrushId !== null) {
      s.edit('Delete brush', removeBrush(s.selectedBrushId));
    } else return false;
    return true;
  };
  const onEscape = (): void => {
    const s = store.getState();
    if (s.selectedStrokeId !== null) s.set({ selectedStrokeId: null });
    else if (s.selectedForceId !== null) s.set({ selectedForceId: null });
    else if (s.selectedBrushId !== null || s.drawMode !== 'brush') {
      s.set({ selectedBrushId: null, drawMode: 'brush' });
    }
  };

  const onSpaceDown = (e: KeyLike): boolean => {
    if (spaceIsControls(e.target, pointerFocused)) return false;
    // No page scroll; whether it was a click or a pan is known at keyup.
    if (!e.repeat) {
      spaceDown = true;
      panState.spaceDragged = false;
    }
    return true;
  };
  const onSpaceUp = (e: KeyLike): void => {
    if (!spaceDown) return;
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

  const keys = editorKeymap;
  const unregister = [
    keys.register('undo', () => (store.getState().undo(), true)),
    keys.register('redo', () => (store.getState().redo(), true)),
    keys.register('save', (e) => {
      if (!e.repeat) void saveSceneFile(store, { saveAs: e.shiftKey });
      return true;
    }),
    keys.register('open', (e) => {
      if (!e.repeat) void openSceneFile(store);
      return true;
    }),
    keys.register('newScene', (e) => {
      if (!e.repeat) startNewScene(store);
      return true;
    }),
    keys.register('delete', onDelete),
    keys.register('escape', onEscape),
    keys.register('play', { down: onSpaceDown, up: onSpaceUp }),
    keys.register('reset', () => sim.reset()),
  ];

  window.addEventListener('blur', onBlur);
  window.addEventListener('pointerdown', onPointerDown, true);
  window.addEventListener('keydown', onAnyKey, true);
  window.addEventListener('focusin', onFocusIn, true);
  return () => {
    for (const u of unregister) u();
    window.removeEventListener('pointerdown', onPointerDown, true);
    window.removeEventListener('keydown', onAnyKey, true);
    window.removeEventListener('focusin', onFocusIn, true);
    window.removeEventListener('blur', onBlur);
  };
}
