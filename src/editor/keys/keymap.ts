import { isTyping } from './isTyping.ts';

/** What the keymap reads of a key event: a `KeyboardEvent`, or a plain object in tests. */
export interface KeyLike {
  key: string;
  code: string;
  ctrlKey: boolean;
  metaKey: boolean;
  altKey: boolean;
  shiftKey: boolean;
  repeat: boolean;
  isComposing: boolean;
  defaultPrevented: boolean;
  target: EventTarget | null;
  getModifierState(key: string): boolean;
  preventDefault(): void;
}

/** One key with its modifiers. Exactly one of `letter`, `key`, `code` is set. */
export interface Chord {
  /** A letter a–z on any layout: the character where it is Latin, else the key's place. */
  letter?: string;
  /** The character or named key (`e.key`; one character is compared without case). */
  key?: string;
  /** The key's place (`e.code`), for keys whose character Shift changes (Shift+1). */
  code?: string;
  /** Ctrl or Cmd; `'ctrl'`: Ctrl itself (Ctrl+Y, Windows' redo). */
  mod?: boolean | 'ctrl';
  alt?: boolean;
  /** Unset: with or without Shift. */
  shift?: boolean;
  /** Also when typed with AltGr, which reports as Ctrl+Alt (some layouts type ? so). */
  altGraph?: boolean;
  /** With whatever modifiers are held (Space held for the hand, while Ctrl is down). */
  anyModifiers?: boolean;
}

/**
 * One line of the keymap: the keys, what they do, and when they may. By default a
 * binding runs neither while the user types in a text field nor while a modal
 * dialog is open, and once per press (not again as a held key repeats).
 */
export interface Binding<A extends string = string> {
  action: A;
  /** None: a gesture or a key of one element (a layer's F2), listed in the help only. */
  chords: Chord[];
  /** The keys as the help and the tooltips show them. */
  keys: string;
  description: string;
  /** The help's section. */
  group: string;
  whileTyping?: boolean;
  whileModal?: boolean;
  /** In a modal, the browser's own action of the key is still held back (Save page). */
  heldBackInModal?: boolean;
  /**
   * Not from a control with keys of its own (a slider's arrows, a select's letters),
   * unless the control is marked `data-keymap` (the timeline strip, whose keys these are).
   */
  notFromControls?: boolean;
  /** Runs again while the key is held (the key repeats). */
  repeats?: boolean;
  /**
   * A key held while doing something else (Space for the hand, Alt for a new brush):
   * its handlers see the press and the release, and the press also goes on to the
   * other bindings, whoever took it before.
   */
  held?: boolean;
  /** Left out of the help: the `?` that opens it. */
  unlisted?: boolean;
}

/** Handles a press; `true`: the key was used, and the browser's own action is held back. */
export type KeyHandler = (e: KeyLike) => boolean | void;

/** A handler for a held key: its press and its release. */
export interface HeldKeyHandler {
  down?: KeyHandler;
  up?: (e: KeyLike) => void;
}

export interface Keymap<A extends string> {
  readonly bindings: readonly Binding<A>[];
  /** Handle `action`'s keys, until the function returned is called. Several may: all run. */
  register(action: A, handler: KeyHandler | HeldKeyHandler): () => void;
  keyDown(e: KeyLike): void;
  keyUp(e: KeyLike): void;
  /** The one keydown listener (and keyup) on `target`; returns their removal. */
  install(target: Window): () => void;
}

/** Controls whose keys are their own (`notFromControls`). */
const KEYED_CONTROLS = 'input, select, [role=slider], [role=listbox]';

/** The letter of a key whatever the layout: the character if Latin, else the key's position. */
function letterOf(e: KeyLike): string | null {
  if (/^[a-z]$/i.test(e.key)) return e.key.toLowerCase();
  if (/^Key[A-Z]$/.test(e.code)) return e.code.slice(3).toLowerCase();
  return null;
}

/** The chord's key, whatever the modifiers. */
function keyMatches(c: Chord, e: KeyLike): boolean {
  if (c.letter !== undefined) return letterOf(e) === c.letter;
  if (c.key !== undefined) return (e.key.length === 1 ? e.key.toLowerCase() : e.key) === c.key;
  return e.code === c.code;
}

export function chordMatches(c: Chord, e: KeyLike): boolean {
  if (!keyMatches(c, e)) return false;
  if (c.anyModifiers) return true;
  if (c.altGraph && e.getModifierState('AltGraph')) return true;
  const mod = c.mod ?? false;
  if (mod === 'ctrl' ? !e.ctrlKey : (e.ctrlKey || e.metaKey) !== mod) return false;
  if (e.altKey !== (c.alt ?? false)) return false;
  if (c.shift !== undefined && e.shiftKey !== c.shift) return false;
  // AltGr reports as Ctrl+Alt: what it types is a character, not a Ctrl+Alt shortcut.
  return !(mod !== false && c.alt && e.getModifierState('AltGraph'));
}

function fromOtherControl(target: EventTarget | null): boolean {
  const el = target as Partial<Element> | null;
  if (el === null || typeof el.closest !== 'function') return false;
  const control = el.closest(KEYED_CONTROLS);
  return control !== null && !control.hasAttribute('data-keymap');
}

/**
 * The keymap over `bindings`: one listener dispatches each key to the handlers the
 * parts that own the actions registered (the timeline its seeks, the canvas its
 * view and tools, the document's keys in shortcuts.ts its files and undo).
 *
 * A press runs every `held` binding it matches, then the first other binding that
 * matches and may run, and no more: on a layout where Shift+1 types +, it zooms in
 * and does not also fit. A press another handler already took (`defaultPrevented`)
 * or one composing text is left alone.
 */
export function createKeymap<A extends string>(
  bindings: readonly Binding<A>[],
  modalOpen: () => boolean,
): Keymap<A> {
  const handlers = new Map<A, Set<HeldKeyHandler>>();

  const mayRun = (b: Binding<A>, e: KeyLike, typing: boolean, modal: boolean): boolean =>
    (b.whileTyping || !typing) &&
    (b.whileModal || !modal) &&
    !(b.notFromControls && fromOtherControl(e.target));

  const run = (b: Binding<A>, e: KeyLike): boolean => {
    let used = false;
    for (const h of handlers.get(b.action) ?? []) if (h.down?.(e) === true) used = true;
    return used;
  };

  const keyDown = (e: KeyLike): void => {
    const typing = isTyping(e.target);
    const modal = modalOpen();
    let taken = e.defaultPrevented || e.isComposing;
    let used = false;
    if (modal && !taken) {
      const held = bindings.some(
        (b) =>
          b.heldBackInModal &&
          b.chords.some((c) => keyMatches(c, e) && (e.ctrlKey || e.metaKey) === (c.mod ?? false)),
      );
      if (held) used = true;
    }
    for (const b of bindings) {
      if (b.held ? false : taken) continue;
      if (!b.chords.some((c) => chordMatches(c, e)) || !mayRun(b, e, typing, modal)) continue;
      if (!b.held) taken = true;
      if (e.repeat && !b.repeats) continue;
      if (run(b, e)) used = true;
    }
    if (used) e.preventDefault();
  };

  // A release ends what its press began, wherever it happens.
  const keyUp = (e: KeyLike): void => {
    for (const b of bindings) {
      if (!b.chords.some((c) => keyMatches(c, e))) continue;
      for (const h of handlers.get(b.action) ?? []) h.up?.(e);
    }
  };

  return {
    bindings,
    register(action, handler) {
      if (!bindings.some((b) => b.action === action)) throw new Error(`No key for ${action}`);
      const h = typeof handler === 'function' ? { down: handler } : handler;
      let set = handlers.get(action);
      if (!set) handlers.set(action, (set = new Set()));
      set.add(h);
      return () => void set.delete(h);
    },
    keyDown,
    keyUp,
    install(target) {
      // Capture for the release: a focused button clicks on Space's keyup, and the
      // play binding must hold that back before the button sees it.
      target.addEventListener('keydown', keyDown);
      target.addEventListener('keyup', keyUp, true);
      return () => {
        target.removeEventListener('keydown', keyDown);
        target.removeEventListener('keyup', keyUp, true);
      };
    },
  };
}
