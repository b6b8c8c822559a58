/**
 * The editor's keymap: one table of bindings dispatched by one listener, the tool
 * table its tool keys come from, and the help dialog that lists it.
 */
import { createElement } from 'react';
import { renderToStaticMarkup } from 'react-dom/server';
import { describe, expect, it } from 'vitest';
import { BINDINGS, keysOf, withKeys, type ActionId } from '../src/editor/keys/bindings.ts';
import { isTyping } from '../src/editor/keys/isTyping.ts';
import { chordMatches, createKeymap, type KeyLike } from '../src/editor/keys/keymap.ts';
import { EDITOR_TOOLS, toolAction, toolById } from '../src/editor/tools/editorTools.ts';
import { helpGroups, ShortcutsDialog } from '../src/editor/ui/ShortcutsDialog.tsx';

type FakeKey = KeyLike & { prevented: boolean };

/** A key press as the browser would send it; `altGraph` as AltGr reports (Ctrl+Alt). */
function press(key: string, init: Partial<KeyLike> & { altGraph?: boolean } = {}): FakeKey {
  const { altGraph = false, ...rest } = init;
  const e: FakeKey = {
    key,
    code: /^[a-z]$/i.test(key) ? `Key${key.toUpperCase()}` : key === ' ' ? 'Space' : '',
    ctrlKey: false,
    metaKey: false,
    altKey: false,
    shiftKey: false,
    repeat: false,
    isComposing: false,
    defaultPrevented: false,
    target: element('DIV'),
    getModifierState: (m) => m === 'AltGraph' && altGraph,
    prevented: false,
    preventDefault() {
      e.prevented = true;
      e.defaultPrevented = true;
    },
    ...rest,
  };
  return e;
}

/** A stand-in element: what isTyping and the control check read. */
function element(
  tagName: string,
  props: { type?: string; isContentEditable?: boolean; control?: 'own' | 'other' } = {},
): EventTarget {
  const { control, ...rest } = props;
  return {
    tagName,
    ...rest,
    closest: () => (control === undefined ? null : { hasAttribute: () => control === 'own' }),
  } as unknown as EventTarget;
}

/** A keymap over the editor's bindings that records which actions ran. */
function recorder(opts: { modal?: boolean; result?: boolean } = {}) {
  const keymap = createKeymap(BINDINGS, () => opts.modal ?? false);
  const ran: ActionId[] = [];
  for (const b of BINDINGS) {
    if (b.chords.length === 0 || ran.includes(b.action)) continue;
    keymap.register(b.action, () => {
      ran.push(b.action);
      return opts.result ?? true;
    });
  }
  return { keymap, ran };
}

describe('keymap dispatch', () => {
  it('runs the action bound to a key and holds back the browser when it is used', () => {
    const { keymap, ran } = recorder();
    const e = press('z', { ctrlKey: true });
    keymap.keyDown(e);
    expect(ran).toEqual(['undo']);
    expect(e.prevented).toBe(true);

    const unused = recorder({ result: false });
    const f = press('b');
    unused.keymap.keyDown(f);
    expect(unused.ran).toEqual([toolAction('draw', 'brush')]);
    expect(f.prevented).toBe(false);
  });

  it('tells modifiers apart: Cmd as Ctrl, Shift for redo, Ctrl+Y, Ctrl+Alt+N', () => {
    const cases: [FakeKey, ActionId[]][] = [
      [press('z', { metaKey: true }), ['undo']],
      [press('z', { ctrlKey: true, shiftKey: true }), ['redo']],
      [press('Z', { metaKey: true, shiftKey: true }), ['redo']],
      [press('y', { ctrlKey: true }), ['redo']],
      // Cmd+Y is the Mac's history window, not a redo.
      [press('y', { metaKey: true }), []],
      [press('s', { ctrlKey: true, shiftKey: true }), ['save']],
      [press('o', { ctrlKey: true, shiftKey: true }), []],
      [press('n', { ctrlKey: true, altKey: true }), ['newScene']],
      [press('n', { ctrlKey: true }), []],
      // Tool letters take Shift (Caps Lock), not Ctrl or Alt.
      [press('E', { shiftKey: true }), [toolAction('energy')]],
      [press('e', { ctrlKey: true }), []],
      [press('e', { altKey: true }), []],
      [press('i', { shiftKey: true }), []],
      [press('Home', { shiftKey: true }), ['seekStart']],
    ];
    for (const [e, actions] of cases) {
      const { keymap, ran } = recorder();
      keymap.keyDown(e);
      expect(ran, `${e.key} ctrl=${e.ctrlKey} meta=${e.metaKey} shift=${e.shiftKey}`).toEqual(
        actions,
      );
    }
  });

  it('finds letters by their place on a non-Latin layout, the timeline’s I and O by character', () => {
    const { keymap, ran } = recorder();
    keymap.keyDown(press('и', { code: 'KeyB' }));
    keymap.keyDown(press('я', { code: 'KeyZ', ctrlKey: true }));
    keymap.keyDown(press('ш', { code: 'KeyI' }));
    expect(ran).toEqual([toolAction('draw', 'brush'), 'undo']);
  });

  it('leaves keys typed into text fields to them, except Save and Open', () => {
    const fields = [
      element('INPUT', { type: 'text' }),
      element('INPUT', { type: 'number' }),
      element('TEXTAREA'),
      element('SELECT'),
      element('DIV', { isContentEditable: true }),
    ];
    for (const target of fields) {
      const { keymap, ran } = recorder();
      for (const k of ['b', 'e', 'r', '.', '+', 'Home', 'i', '?', ' ', 'Delete', 'Escape'])
        keymap.keyDown(press(k, { target }));
      const undo = press('z', { ctrlKey: true, target });
      keymap.keyDown(undo);
      keymap.keyDown(press('n', { ctrlKey: true, altKey: true, target }));
      keymap.keyDown(press('s', { ctrlKey: true, target }));
      keymap.keyDown(press('o', { ctrlKey: true, target }));
      expect(ran).toEqual(['save', 'open']);
      // Ctrl+Z undoes the typing, not the document.
      expect(undo.prevented).toBe(false);
    }
  });

  it('takes keys pressed on controls that take no text', () => {
    for (const type of ['checkbox', 'radio', 'range', 'button', 'submit', 'color', 'file']) {
      const { keymap, ran } = recorder();
      keymap.keyDown(press('e', { target: element('INPUT', { type }) }));
      expect(ran, type).toEqual([toolAction('energy')]);
    }
    expect(isTyping(element('INPUT', { type: 'image' }))).toBe(false);
    expect(isTyping(element('INPUT', { type: 'reset' }))).toBe(false);
    expect(isTyping(element('INPUT', { type: 'search' }))).toBe(true);
    expect(isTyping(element('BUTTON'))).toBe(false);
    expect(isTyping(null)).toBe(false);
  });

  it('leaves the keys to an open modal dialog, holding back the browser’s Save and Open', () => {
    const { keymap, ran } = recorder({ modal: true });
    const plain = ['b', 'e', ' ', '.', 'Escape', 'Delete', 'Home', '+', '?'].map((k) => press(k));
    for (const e of plain) keymap.keyDown(e);
    const undo = press('z', { ctrlKey: true });
    const save = press('s', { ctrlKey: true });
    const saveAs = press('s', { metaKey: true, shiftKey: true });
    const open = press('o', { ctrlKey: true, altKey: true });
    for (const e of [undo, save, saveAs, open]) keymap.keyDown(e);
    expect(ran).toEqual([]);
    expect([undo, save, saveAs, open].map((e) => e.prevented)).toEqual([false, true, true, true]);
    expect(plain.some((e) => e.prevented)).toBe(false);
  });

  it('runs held keys always, and after them only the first binding that matches', () => {
    const keymap = createKeymap(BINDINGS, () => false);
    const log: string[] = [];
    keymap.register('pan', {
      down: () => void log.push('pan down'),
      up: () => void log.push('pan up'),
    });
    keymap.register('play', {
      down: () => (log.push('play'), true),
      up: () => void log.push('play up'),
    });
    keymap.register('zoom', () => (log.push('zoom'), true));
    keymap.register('fit', () => (log.push('fit'), true));
    keymap.keyDown(press(' '));
    keymap.keyUp(press(' '));
    // Space with Ctrl still holds the hand; it does not play.
    keymap.keyDown(press(' ', { ctrlKey: true }));
    // A Swiss keyboard types + with Shift+1: that zooms, and does not also fit.
    keymap.keyDown(press('+', { code: 'Digit1', shiftKey: true }));
    keymap.keyDown(press('!', { code: 'Digit1', shiftKey: true }));
    expect(log).toEqual(['play', 'pan down', 'play up', 'pan up', 'pan down', 'zoom', 'fit']);
  });

  it('leaves a key another handler took, or one composing text, to it', () => {
    const { keymap, ran } = recorder();
    keymap.keyDown(press('Home', { defaultPrevented: true }));
    keymap.keyDown(press('e', { isComposing: true }));
    expect(ran).toEqual([]);
  });

  it('runs a held key again only where the binding repeats', () => {
    const { keymap, ran } = recorder();
    for (const k of ['b', 'r', '.', 'Delete', 'Escape']) keymap.keyDown(press(k, { repeat: true }));
    keymap.keyDown(press('z', { ctrlKey: true, repeat: true }));
    keymap.keyDown(press('ArrowRight', { repeat: true }));
    keymap.keyDown(press('+', { repeat: true }));
    expect(ran).toEqual(['undo', 'frameBackOn', 'zoom']);
  });

  it('takes AltGr+? as ?, and no AltGr letter as Ctrl+Alt', () => {
    const { keymap, ran } = recorder();
    keymap.keyDown(press('?', { ctrlKey: true, altKey: true, altGraph: true }));
    keymap.keyDown(press('?', { ctrlKey: true }));
    keymap.keyDown(press('n', { ctrlKey: true, altKey: true, altGraph: true }));
    expect(ran).toEqual(['help']);
  });

  it('keeps the timeline’s keys from other sliders, but not from the strip', () => {
    const { keymap, ran } = recorder();
    keymap.keyDown(press('ArrowLeft', { target: element('DIV', { control: 'other' }) }));
    keymap.keyDown(press('i', { target: element('INPUT', { type: 'range', control: 'other' }) }));
    keymap.keyDown(press('ArrowLeft', { target: element('DIV', { control: 'own' }) }));
    // Other keys are not the slider's.
    keymap.keyDown(press('e', { target: element('INPUT', { type: 'range', control: 'other' }) }));
    expect(ran).toEqual(['frameBackOn', toolAction('energy')]);
  });

  it('runs every handler of an action, and stops running one when it is removed', () => {
    const keymap = createKeymap(BINDINGS, () => false);
    const log: string[] = [];
    const off = keymap.register('escape', () => void log.push('canvas'));
    keymap.register('escape', () => void log.push('selection'));
    keymap.keyDown(press('Escape'));
    off();
    keymap.keyDown(press('Escape'));
    expect(log).toEqual(['canvas', 'selection', 'selection']);
    expect(() => keymap.register('nothing' as ActionId, () => {})).toThrow();
  });
});

describe('the bindings', () => {
  const bound = BINDINGS.filter((b) => b.chords.length > 0);

  it('give each action one line', () => {
    const actions = BINDINGS.map((b) => b.action);
    expect(new Set(actions).size).toBe(actions.length);
  });

  it('bind no key twice, but for held keys', () => {
    // Every chord of every binding, pressed: only its own binding (and held keys) match.
    for (const b of bound) {
      for (const c of b.chords) {
        const e = press(c.key ?? c.letter ?? '', {
          code: c.code ?? (c.letter ? `Key${c.letter.toUpperCase()}` : ''),
          ctrlKey: c.mod !== undefined && c.mod !== false,
          altKey: c.alt ?? false,
          shiftKey: c.shift ?? false,
        });
        const others = bound.filter(
          (o) => o !== b && !o.held && !b.held && o.chords.some((oc) => chordMatches(oc, e)),
        );
        expect(
          others.map((o) => o.action),
          b.action,
        ).toEqual([]);
      }
    }
  });

  it('give the tooltips their keys', () => {
    expect(withKeys('Draw strokes', toolAction('draw', 'brush'))).toBe('Draw strokes (B)');
    expect(keysOf(toolAction('draw', 'select'))).toBe('V');
    expect(keysOf('newScene')).toBe('Ctrl+Alt+N');
    expect(keysOf('play')).toBe('Space');
    expect(() => keysOf('nothing' as ActionId)).toThrow();
  });
});

describe('the tool table', () => {
  it('gives every tool a unique id, name and keys', () => {
    const ids = EDITOR_TOOLS.map((t) => t.id);
    const names = EDITOR_TOOLS.map((t) => t.name);
    const letters = EDITOR_TOOLS.flatMap((t) => t.keys.map((k) => k.letter));
    expect(new Set(ids).size).toBe(ids.length);
    expect(new Set(names).size).toBe(names.length);
    expect(new Set(letters).size).toBe(letters.length);
    for (const l of letters) expect(l).toMatch(/^[a-z]$/);
  });

  it('keeps the toolbar’s accessible names and keys', () => {
    expect(EDITOR_TOOLS.map((t) => [t.id, t.name])).toEqual([
      ['draw', 'Draw'],
      ['energy', 'Energy brush'],
      ['motion', 'Motion'],
      ['design', 'Flow particle design'],
    ]);
    expect(EDITOR_TOOLS.flatMap((t) => t.keys.map((k) => k.letter))).toEqual(['b', 'v', 'e']);
    expect(toolById('design').canvasTool).toBeNull();
  });

  it('puts each tool key in the keymap', () => {
    for (const t of EDITOR_TOOLS) {
      for (const k of t.keys) {
        const b = BINDINGS.find((b) => b.action === toolAction(t.id, k.drawMode));
        expect(b?.chords).toEqual([{ letter: k.letter }]);
        expect(b?.description).toBe(k.does);
      }
    }
  });
});

describe('the shortcuts dialog', () => {
  it('lists every binding but the ? that opens it, in groups', () => {
    const html = renderToStaticMarkup(createElement(ShortcutsDialog, { onClose: () => {} }));
    const text = (s: string) =>
      s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
    for (const b of BINDINGS) {
      const row = `<dt>${text(b.keys)}</dt><dd>${text(b.description)}</dd>`;
      expect(html.includes(row), b.action).toBe(!b.unlisted);
    }
    expect(BINDINGS.filter((b) => b.unlisted).map((b) => b.action)).toEqual(['help']);
    expect(helpGroups(BINDINGS).map((g) => g.group)).toEqual([
      'Tools',
      'Energy brush',
      'Animation',
      'Timeline',
      'View',
      'Document',
      'Layers (on a focused layer)',
    ]);
  });
});
