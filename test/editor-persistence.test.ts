/**
 * Autosave's rules without a browser: idb-keyval is replaced by a map (with failures
 * on demand), the page by bare event targets, and other tabs by a second
 * BroadcastChannel and writes straight into the map.
 */
import { readFileSync } from 'node:fs';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { loadScene, saveScene, type Scene } from '../src/core/index.ts';
import { addLayer } from '../src/editor/state/commands.ts';
import { createEditorStore, type EditorStore } from '../src/editor/state/editorStore.ts';

const idb = vi.hoisted(() => ({
  map: new Map<string, unknown>(),
  /** Thrown by every write while set. */
  writeError: null as unknown,
  /** Thrown by every read while set. */
  readError: null as unknown,
  /** Reads wait for this while set. */
  readGate: null as Promise<void> | null,
  /** Writes wait for this while set (a page closed before its write landed: never resolved). */
  writeGate: null as Promise<void> | null,
  writes: 0,
}));

vi.mock('idb-keyval', () => ({
  createStore: () => () => Promise.reject(new Error('not used')),
  async get(key: string) {
    if (idb.readGate) await idb.readGate;
    if (idb.readError) throw idb.readError;
    return idb.map.get(key);
  },
  async set(key: string, value: unknown) {
    if (idb.writeError) throw idb.writeError;
    idb.map.set(key, value);
  },
  async entries() {
    if (idb.readGate) await idb.readGate;
    if (idb.readError) throw idb.readError;
    return [...idb.map.entries()];
  },
  async del(key: string) {
    if (idb.writeError) throw idb.writeError;
    idb.map.delete(key);
  },
  async update(key: string, updater: (old: unknown) => unknown) {
    await Promise.resolve();
    if (idb.writeGate) await idb.writeGate;
    if (idb.writeError) throw idb.writeError;
    // One transaction: the updater sees the stored value and its result replaces it.
    const next = updater(idb.map.get(key));
    idb.writes++;
    idb.map.set(key, next);
  },
}));

type Persistence = typeof import('../src/editor/persistence/index.ts');
type Db = typeof import('../src/editor/persistence/autosaveDb.ts');

const DELAY = 20;
const settle = (ms = DELAY * 4) => new Promise((r) => setTimeout(r, ms));

function example(): Scene {
  const r = loadScene(
    JSON.parse(readFileSync(new URL('../examples/smoke.json', import.meta.url), 'utf8')),
  );
  if (!r.ok) throw new Error('example does not load');
  return r.scene;
}

let p: Persistence;
let db: Db;
let stops: (() => void)[] = [];
let page: EventTarget & { visibilityState: string };
const local = new Map<string, string>();

/** The page is closed: its handlers run, then nothing of it (its write never lands). */
async function closePage(): Promise<void> {
  idb.writeGate = new Promise(() => {});
  page.visibilityState = 'hidden';
  page.dispatchEvent(new Event('visibilitychange'));
  (window as unknown as EventTarget).dispatchEvent(new Event('pagehide'));
  for (const stop of stops) stop();
  stops = [];
  await settle(5);
}

/** A new page load in the same browser. */
async function reloadPage(): Promise<void> {
  idb.writeGate = null;
  page = Object.assign(new EventTarget(), { visibilityState: 'visible' });
  vi.stubGlobal('document', page);
  vi.stubGlobal('window', new EventTarget());
  vi.resetModules();
  p = await import('../src/editor/persistence/index.ts');
  db = await import('../src/editor/persistence/autosaveDb.ts');
}

beforeEach(async () => {
  idb.map.clear();
  idb.writeError = null;
  idb.readError = null;
  idb.readGate = null;
  idb.writeGate = null;
  idb.writes = 0;
  local.clear();
  vi.stubGlobal('localStorage', {
    getItem: (k: string) => local.get(k) ?? null,
    setItem: (k: string, v: string) => void local.set(k, v),
    removeItem: (k: string) => void local.delete(k),
  });
  page = Object.assign(new EventTarget(), { visibilityState: 'visible' });
  vi.stubGlobal('document', page);
  vi.stubGlobal('window', new EventTarget());
  // Each test is a fresh page: the restore and the tab's revision are per page.
  vi.resetModules();
  p = await import('../src/editor/persistence/index.ts');
  db = await import('../src/editor/persistence/autosaveDb.ts');
});

afterEach(() => {
  for (const stop of stops) stop();
  stops = [];
  vi.unstubAllGlobals();
});

/** What a page does on start: restore, make the store, start autosave. */
async function startPage(fallback: Scene = example()): Promise<EditorStore> {
  const restored = await p.restoreAutosave();
  const store = createEditorStore(restored ?? fallback);
  stops.push(p.startAutosave(store, DELAY));
  return store;
}

function stored(): { text: string; revision: number; tabId: string } | undefined {
  return idb.map.get(db.DOCUMENT_KEY) as
    { text: string; revision: number; tabId: string } | undefined;
}

function storeRecord(doc: Scene, revision: number, tabId = 'another-tab'): void {
  idb.map.set(db.DOCUMENT_KEY, { text: saveScene(doc), revision, tabId, savedAt: 0 });
}

const edit = (store: EditorStore, name = 'New') => {
  const id = `l${store.getState().doc.layers.length + 100}`;
  store.getState().edit('Add layer', addLayer(id, name));
};

const texts = (store: EditorStore) => store.getState().messages.map((m) => m.text);

describe('the first write', () => {
  it('waits for a change: the untouched start document is not written', async () => {
    const store = await startPage();
    await settle();
    expect(idb.writes).toBe(0);
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(1);
    expect(stored()!.text).toBe(JSON.stringify(store.getState().doc));
  });

  it('after a restore, writes the next revision only once something changed', async () => {
    const saved = example();
    saved.layers[0].name = 'Saved work';
    storeRecord(saved, 7);
    const store = await startPage();
    expect(store.getState().doc.layers[0].name).toBe('Saved work');
    await settle();
    expect(idb.writes).toBe(0);
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(8);
  });

  it('never writes before the saved copy was read, even if edits come first', async () => {
    let open!: () => void;
    idb.readGate = new Promise((r) => (open = r));
    const saved = example();
    saved.layers[0].name = 'Saved work';
    storeRecord(saved, 3);
    // A page that (wrongly) starts autosave before its restore finished, and is edited.
    const store = createEditorStore(example());
    stops.push(p.startAutosave(store, DELAY));
    edit(store);
    await settle();
    expect(idb.writes).toBe(0);
    open();
    await settle();
    // Its document is not the saved work: writing it would destroy that, so it pauses.
    expect(idb.writes).toBe(0);
    expect(JSON.parse(stored()!.text).layers[0].name).toBe('Saved work');
    expect(texts(store).join('\n')).toContain('Autosave is paused here');
  });

  it('debounces: a burst of edits is one write', async () => {
    const store = await startPage();
    for (let i = 0; i < 10; i++) edit(store, `n${i}`);
    await settle();
    expect(idb.writes).toBe(1);
    expect(JSON.parse(stored()!.text)).toEqual(JSON.parse(saveScene(store.getState().doc)));
  });

  it('writes at once when the page is hidden, and when stopped', async () => {
    const store = await startPage();
    await settle();
    edit(store);
    page.visibilityState = 'hidden';
    page.dispatchEvent(new Event('visibilitychange'));
    await settle(5);
    expect(idb.writes).toBe(1);
    page.visibilityState = 'visible';
    edit(store, 'again');
    stops.pop()!();
    await settle(5);
    expect(idb.writes).toBe(2);
  });
});

describe('the restored session', () => {
  /** A page as main.tsx starts one: the restored play state set before autosave starts. */
  async function startRestoring(): Promise<EditorStore> {
    const outcome = await p.restoreOutcome();
    const store = createEditorStore(outcome.scene ?? example());
    if (outcome.playing != null) store.getState().set({ playing: outcome.playing });
    stops.push(p.startAutosave(store, DELAY));
    return store;
  }

  it('says so, once, with a way to a new scene that Undo takes back', async () => {
    const saved = example();
    saved.layers[0].name = 'Saved work';
    storeRecord(saved, 2);
    const store = await startPage();
    await settle();
    const notes = store.getState().messages.filter((m) => m.text === p.RESTORED_MESSAGE);
    expect(notes).toHaveLength(1);
    expect(notes[0]).toMatchObject({ kind: 'info', action: { label: 'Start a new scene' } });
    notes[0].action!.run();
    expect(store.getState().doc.layers.map((l) => l.name)).toEqual(['Layer 1']);
    expect(texts(store)).not.toContain(p.RESTORED_MESSAGE);
    store.getState().undo();
    expect(store.getState().doc.layers[0].name).toBe('Saved work');
  });

  it('says nothing when there was nothing to restore', async () => {
    const store = await startPage();
    await settle();
    expect(texts(store)).toEqual([]);
  });

  it('keeps the play state: a pause is written with the work and comes back paused', async () => {
    const store = await startPage();
    edit(store);
    store.getState().set({ playing: false });
    await settle();
    expect(stored()).toMatchObject({ revision: 1, playing: false });
    for (const stop of stops) stop();
    stops = [];
    vi.resetModules();
    p = await import('../src/editor/persistence/index.ts');
    const again = await startRestoring();
    expect(again.getState().playing).toBe(false);
    expect(again.getState().doc).toEqual(store.getState().doc);
  });

  it('a pause alone is written when there is saved work, but not for the untouched example', async () => {
    const store = await startPage();
    store.getState().set({ playing: false });
    await settle();
    expect(idb.writes).toBe(0);
    edit(store);
    await settle();
    store.getState().set({ playing: true });
    await settle();
    expect(stored()).toMatchObject({ revision: 2, playing: true });
  });

  it('a record of an older editor, without a play state, plays', async () => {
    storeRecord(example(), 1);
    const store = await startRestoring();
    expect(store.getState().playing).toBe(true);
  });
});

describe('closing the page', () => {
  it('keeps the edits of the last moments, written on the next start', async () => {
    const store = await startPage();
    edit(store, 'written');
    await settle();
    expect(stored()!.revision).toBe(1);
    edit(store, 'just before closing');
    const last = saveScene(store.getState().doc);
    await closePage();
    expect(stored()!.revision).toBe(1);

    await reloadPage();
    const next = await startPage();
    expect(saveScene(next.getState().doc)).toBe(last);
    await settle();
    expect(stored()!.revision).toBe(2);
    expect(JSON.parse(stored()!.text)).toEqual(JSON.parse(last));
    expect(local.size, 'the copy is cleared once written').toBe(0);
  });

  it('a write on its way when the page closed: the copy applies whether it landed or not', async () => {
    const store = await startPage();
    edit(store, 'first');
    await settle();
    idb.writeGate = new Promise(() => {});
    edit(store, 'in flight');
    await settle();
    edit(store, 'after');
    const last = saveScene(store.getState().doc);
    await closePage();
    // As if the write in flight had landed after all.
    storeRecord(JSON.parse(stored()!.text) as Scene, 2, db.TAB_ID);

    await reloadPage();
    const next = await startPage();
    expect(saveScene(next.getState().doc)).toBe(last);
  });

  it('drops the copy if another tab wrote since', async () => {
    const store = await startPage();
    edit(store, 'mine');
    await closePage();
    const theirs = example();
    theirs.layers[0].name = 'Theirs';
    storeRecord(theirs, 1);

    await reloadPage();
    const next = await startPage();
    expect(next.getState().doc.layers[0].name).toBe('Theirs');
    expect(local.size).toBe(0);
  });

  it('writes no copy of an untouched document', async () => {
    await startPage();
    await settle();
    await closePage();
    expect(local.size).toBe(0);
    expect(idb.writes).toBe(0);
  });
});

describe('two tabs', () => {
  it('pauses when another tab wrote in between (found at write time)', async () => {
    const store = await startPage();
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(1);
    const theirs = example();
    theirs.layers[0].name = 'Theirs';
    storeRecord(theirs, 2);
    edit(store, 'mine');
    await settle();
    expect(texts(store)).toContain(p.OTHER_TAB_MESSAGE);
    expect(JSON.parse(stored()!.text).layers[0].name).toBe('Theirs');
    edit(store, 'mine again');
    await settle();
    expect(stored()!.revision).toBe(2);
    expect(texts(store).filter((t) => t === p.OTHER_TAB_MESSAGE)).toHaveLength(1);
  });

  it('pauses when another tab announces a newer save, before any edit here', async () => {
    const store = await startPage();
    const other = new BroadcastChannel('energy-brushes');
    other.postMessage({ type: 'saved', tabId: 'another-tab', revision: 1 });
    await settle();
    other.close();
    expect(texts(store)).toContain(p.OTHER_TAB_MESSAGE);
    edit(store);
    await settle();
    expect(idb.writes).toBe(0);
  });

  it("ignores its own announcements and other tabs' older ones", async () => {
    storeRecord(example(), 5);
    const store = await startPage();
    const other = new BroadcastChannel('energy-brushes');
    other.postMessage({ type: 'saved', tabId: db.TAB_ID, revision: 9 });
    other.postMessage({ type: 'saved', tabId: 'another-tab', revision: 4 });
    other.postMessage({ nonsense: true });
    await settle();
    other.close();
    // Only the note that the work was restored: no word of another tab.
    expect(texts(store)).toEqual([p.RESTORED_MESSAGE]);
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(6);
  });

  it('checks the stored copy when the tab comes back to the front', async () => {
    const store = await startPage();
    storeRecord(example(), 1);
    page.dispatchEvent(new Event('visibilitychange'));
    await settle();
    expect(texts(store)).toContain(p.OTHER_TAB_MESSAGE);
  });
});

describe('storage errors', () => {
  it('are shown once, and taken back when writing works again', async () => {
    idb.writeError = new DOMException('Quota exceeded', 'QuotaExceededError');
    const store = await startPage();
    for (let i = 0; i < 3; i++) {
      edit(store, `n${i}`);
      await settle();
    }
    const failures = store.getState().messages.filter((m) => m.text.startsWith('Autosave failed'));
    expect(failures).toHaveLength(1);
    expect(failures[0].kind).toBe('error');
    expect(failures[0].text).toContain('storage for this page is full');

    idb.writeError = null;
    edit(store, 'works');
    await settle();
    expect(stored()!.text).toBe(JSON.stringify(store.getState().doc));
    expect(texts(store)).toEqual(['Autosave works again.']);
  });

  it('no storage at all is said once, when the restore cannot read', async () => {
    idb.readError = new DOMException('The user denied permission', 'SecurityError');
    idb.writeError = idb.readError;
    const store = await startPage();
    expect(store.getState().doc.layers[0].name).toBe(example().layers[0].name);
    edit(store);
    await settle();
    expect(texts(store)).toHaveLength(1);
    expect(texts(store)[0]).toMatch(/^Autosave is not available: this browser does not let/);
  });
});

describe('a corrupt autosave', () => {
  it('restores nothing, keeps the record aside, and says what is wrong', async () => {
    const bad = JSON.parse(saveScene(example())) as Scene;
    bad.layers[0].strokes[0].width = -2;
    idb.map.set(db.DOCUMENT_KEY, {
      text: JSON.stringify(bad),
      revision: 4,
      tabId: 'old',
      savedAt: 0,
    });
    const record = stored();
    expect(await p.restoreAutosave()).toBeNull();
    expect(idb.map.get(db.UNREADABLE_KEY)).toEqual(record);
    expect(p.lastRestoreProblem?.details?.join('\n')).toContain('layers[0].strokes[0].width');

    const store = await startPage();
    const [message] = store.getState().messages;
    expect(message.kind).toBe('error');
    expect(message.text).toContain('could not be opened');
    // The editor goes on: the next edit is written as the next revision.
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(5);
  });

  it('a value that is not a record at all', async () => {
    idb.map.set(db.DOCUMENT_KEY, 'garbage');
    expect(await p.restoreAutosave()).toBeNull();
    expect(idb.map.get(db.UNREADABLE_KEY)).toBe('garbage');
    const store = await startPage();
    expect(texts(store)[0]).toContain('was kept aside');
    edit(store);
    await settle();
    expect(stored()!.revision).toBe(1);
  });
});

describe('describeStorageError', () => {
  it('names a full disk and a missing storage in words', async () => {
    const { describeStorageError } =
      await import('../src/editor/persistence/describeStorageError.ts');
    expect(describeStorageError(new DOMException('x', 'QuotaExceededError'))).toContain('full');
    expect(describeStorageError(new ReferenceError('indexedDB is not defined'))).toContain(
      'does not let the page store data',
    );
    vi.stubGlobal('indexedDB', {});
    expect(describeStorageError(new Error('boom'))).toBe(
      'boom. Use Save to keep your work in a file.',
    );
  });
});

describe('sessions: one per tab', () => {
  /** Web Locks as a browser keeps them, across the tabs (module instances) of a test. */
  function fakeLocks() {
    const held = new Set<string>();
    const locks = {
      held,
      async request(
        name: string,
        _options: { ifAvailable: boolean },
        callback: (lock: unknown) => unknown,
      ) {
        if (held.has(name)) return callback(null);
        held.add(name);
        void Promise.resolve(callback({ name })).then(() => held.delete(name));
      },
      async query() {
        return { held: [...held].map((name) => ({ name })) };
      },
    };
    vi.stubGlobal('navigator', { locks });
    return locks;
  }

  const sessionKeys = () => [...idb.map.keys()].filter((k) => k.startsWith('session:'));

  it('a second tab works on a copy of its own, and each keeps its work', async () => {
    const locks = fakeLocks();
    const a = await startPage();
    edit(a, 'A1');
    await settle();
    expect(stored()!.text).toContain('A1');

    await reloadPage(); // a second tab: the first still holds its session
    const b = await startPage();
    expect(b.getState().doc.layers.map((l) => l.name)).toContain('A1');
    expect(texts(b)).toContain(p.COPY_MESSAGE);
    await settle();
    // The copy is written at once, under a session of its own.
    expect(sessionKeys()).toHaveLength(1);
    edit(b, 'B1');
    await settle();
    edit(a, 'A2');
    await settle();
    expect(stored()!.text).toContain('A2');
    expect(stored()!.text).not.toContain('B1');
    const bText = (idb.map.get(sessionKeys()[0]!) as { text: string }).text;
    expect(bText).toContain('B1');
    expect(bText).not.toContain('A2');
    expect(texts(a).join()).not.toMatch(/another tab/);

    // Tab A is closed: the next new tab takes its session, the newest no tab holds.
    locks.held.delete('energy-brushes:session:document');
    await reloadPage();
    const c = await startPage();
    expect(c.getState().doc.layers.map((l) => l.name)).toContain('A2');
    expect(texts(c)).not.toContain(p.COPY_MESSAGE);
  });
});
