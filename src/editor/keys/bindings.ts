import { EDITOR_TOOLS, toolAction } from '../tools/editorTools.ts';
import { modalOpen } from './modalOpen.ts';
import { createKeymap, type Binding } from './keymap.ts';

/** Actions a part of the editor handles; `tool:…` are the tool keys (`EDITOR_TOOLS`). */
export type ActionId =
  | `tool:${string}`
  | 'escape'
  | 'delete'
  | 'dragHandle'
  | 'newBrushFromHandle'
  | 'play'
  | 'step'
  | 'reset'
  | 'scrub'
  | 'seekStart'
  | 'seekEnd'
  | 'frameBackOn'
  | 'rangeAtPlayhead'
  | 'dragRange'
  | 'pan'
  | 'wheelZoom'
  | 'zoom'
  | 'actualSize'
  | 'fit'
  | 'undo'
  | 'redo'
  | 'save'
  | 'open'
  | 'newScene'
  | 'layerMove'
  | 'layerRename'
  | 'layerActivate'
  | 'help';

/** Keys of the timeline: from the strip or the page, not from another slider. */
const TIMELINE = { group: 'Timeline', notFromControls: true, repeats: true } as const;

const toolBindings: Binding<ActionId>[] = EDITOR_TOOLS.flatMap((t) =>
  t.keys.map((k) => ({
    action: toolAction(t.id, k.drawMode),
    chords: [{ letter: k.letter }],
    keys: k.letter.toUpperCase(),
    description: k.does,
    group: 'Tools',
  })),
);

/**
 * The editor's keys and gestures, in the order the help lists them (⌘ on a Mac for
 * Ctrl). Bindings without chords are gestures, or keys of one element (a focused
 * layer), listed for the help only.
 */
export const BINDINGS: readonly Binding<ActionId>[] = [
  ...toolBindings,
  {
    action: 'escape',
    chords: [{ key: 'Escape' }],
    keys: 'Esc',
    description: 'Drop the selection (then, in Draw, back to the brush); stop a drag',
    group: 'Tools',
  },
  {
    action: 'delete',
    chords: [{ key: 'Delete' }, { key: 'Backspace' }],
    keys: 'Delete, Backspace',
    description: 'Remove the selected stroke, brush or force',
    group: 'Tools',
  },
  {
    action: 'dragHandle',
    chords: [],
    keys: 'Drag a handle',
    description: 'Move the brush or force (drop it off the canvas: delete it)',
    group: 'Energy brush',
  },
  {
    // Held: a handle under the pointer shows at once that a drag would start a new brush.
    action: 'newBrushFromHandle',
    chords: [{ key: 'Alt', anyModifiers: true }],
    keys: 'Alt+drag on a handle',
    description: 'A new brush starting there (Option on a Mac)',
    group: 'Energy brush',
    held: true,
    repeats: true,
    whileTyping: true,
    whileModal: true,
  },
  {
    action: 'play',
    chords: [{ code: 'Space' }, { key: ' ' }],
    keys: 'Space',
    description: 'Play / Pause',
    group: 'Animation',
    // Held down it neither scrolls the page nor presses a button.
    repeats: true,
  },
  {
    action: 'step',
    chords: [{ key: '.' }],
    keys: '.',
    description: 'One frame on, while paused',
    group: 'Animation',
  },
  {
    action: 'reset',
    chords: [{ letter: 'r' }],
    keys: 'R',
    description: 'Reset: every stroke back to its drawn shape',
    group: 'Animation',
  },
  {
    action: 'scrub',
    chords: [],
    keys: 'Drag on the timeline',
    description: 'Scrub to a frame (pauses): what playing to it shows',
    group: 'Timeline',
  },
  {
    ...TIMELINE,
    action: 'seekStart',
    chords: [{ key: 'Home' }],
    keys: 'Home',
    description: 'Frame 0',
  },
  {
    ...TIMELINE,
    action: 'seekEnd',
    chords: [{ key: 'End' }],
    keys: 'End',
    description: 'The export range’s last frame',
  },
  {
    ...TIMELINE,
    action: 'frameBackOn',
    chords: [{ key: 'ArrowLeft' }, { key: 'ArrowRight' }],
    keys: '←  /  →',
    description: 'A frame back / on, while paused (Shift: 10 frames)',
  },
  {
    ...TIMELINE,
    action: 'rangeAtPlayhead',
    // By the character, as typed (not by the key's place as the tool letters).
    chords: [
      { key: 'i', shift: false },
      { key: 'o', shift: false },
    ],
    keys: 'I  /  O',
    description: 'The export range starts / ends at the playhead',
  },
  {
    action: 'dragRange',
    chords: [],
    keys: 'Drag a range end',
    description: 'Set the export range (the Export dialog’s Start and Duration)',
    group: 'Timeline',
  },
  {
    action: 'pan',
    chords: [{ code: 'Space', anyModifiers: true }],
    keys: 'Space + drag, middle button drag',
    description: 'Pan',
    group: 'View',
    held: true,
    repeats: true,
  },
  {
    action: 'wheelZoom',
    chords: [],
    keys: 'Wheel, two-finger pinch',
    description: 'Zoom around the pointer',
    group: 'View',
  },
  {
    action: 'zoom',
    // By the character first: on some layouts + is Shift+1 itself, and zooms, not fits.
    // Ctrl/Cmd with them is the browser's own page zoom: left to it.
    chords: [{ key: '+' }, { key: '=' }, { key: '-' }, { key: '_' }],
    keys: '+  /  −',
    description: 'Zoom in / out',
    group: 'View',
    repeats: true,
  },
  {
    action: 'actualSize',
    chords: [{ code: 'Digit0', shift: true }],
    keys: 'Shift+0',
    description: 'Show at 100 %',
    group: 'View',
    repeats: true,
  },
  {
    // As in other design tools.
    action: 'fit',
    chords: [{ code: 'Digit1', shift: true }],
    keys: 'Shift+1',
    description: 'Fit the whole scene',
    group: 'View',
    repeats: true,
  },
  {
    // Held, it repeats, as drawing tools do.
    action: 'undo',
    chords: [{ letter: 'z', mod: true, shift: false }],
    keys: 'Ctrl+Z',
    description: 'Undo',
    group: 'Document',
    repeats: true,
  },
  {
    action: 'redo',
    chords: [
      { letter: 'z', mod: true, shift: true },
      { letter: 'y', mod: 'ctrl', shift: false },
    ],
    keys: 'Ctrl+Shift+Z (Ctrl+Y on Windows)',
    description: 'Redo',
    group: 'Document',
    repeats: true,
  },
  {
    // A text field has no use for Save and Open: they work while typing. Held, the
    // keys open no second dialog, but neither do they reach the browser's own.
    action: 'save',
    chords: [{ letter: 's', mod: true }],
    keys: 'Ctrl+S',
    description: 'Save (Ctrl+Shift+S: save as)',
    group: 'Document',
    whileTyping: true,
    heldBackInModal: true,
    repeats: true,
  },
  {
    action: 'open',
    chords: [{ letter: 'o', mod: true, shift: false }],
    keys: 'Ctrl+O',
    description: 'Open',
    group: 'Document',
    whileTyping: true,
    heldBackInModal: true,
    repeats: true,
  },
  {
    // Ctrl+N alone is the browser's new window, which a page cannot take.
    action: 'newScene',
    chords: [{ letter: 'n', mod: true, alt: true, shift: false }],
    keys: 'Ctrl+Alt+N',
    description: 'New scene (Undo brings the old one back)',
    group: 'Document',
    repeats: true,
  },
  {
    action: 'layerMove',
    chords: [],
    keys: 'Alt+↑  /  Alt+↓',
    description: 'Move the layer up / down',
    group: 'Layers (on a focused layer)',
  },
  {
    action: 'layerRename',
    chords: [],
    keys: 'F2, or double-click the name',
    description: 'Rename (Enter keeps the name, Esc cancels)',
    group: 'Layers (on a focused layer)',
  },
  {
    action: 'layerActivate',
    chords: [],
    keys: 'Enter',
    description: 'Make it the active layer',
    group: 'Layers (on a focused layer)',
  },
  {
    action: 'help',
    chords: [{ key: '?', altGraph: true }],
    keys: '?',
    description: 'This list of keys',
    group: 'Help',
    unlisted: true,
    repeats: true,
  },
];

/** The editor's keymap; `App` installs its listener, each part registers its actions. */
export const editorKeymap = createKeymap(BINDINGS, modalOpen);

/** The keys of `action`, as the help shows them. */
export function keysOf(action: ActionId): string {
  const b = BINDINGS.find((b) => b.action === action);
  if (!b) throw new Error(`No key for ${action}`);
  return b.keys;
}

/** A tooltip with its key: "Draw strokes (B)". */
export function withKeys(text: string, action: ActionId): string {
  return `${text} (${keysOf(action)})`;
}
