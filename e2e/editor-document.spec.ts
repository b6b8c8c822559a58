import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import type { Scene } from '../src/core/index.ts';
import { DB_NAME, DOCUMENT_KEY, STORE_NAME } from '../src/editor/persistence/autosaveDb.ts';
import { autosavedRecord as autosaved } from './support/autosave.ts';

/*
 * Document safety as a person meets it: Save and Open through the buttons (in a
 * browser driven by tests the editor uses the download and upload fallbacks, since
 * nobody can answer a file picker), autosave across reloads and tabs, a broken file
 * that leaves the work alone, undo and redo from the keyboard, and a full disk.
 * Each test reads the document from the store the page exposes as `__ebStore`.
 */

const AUTOSAVE_SETTLE_MS = 1500;

async function doc(page: Page): Promise<Scene> {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: unknown } } }).__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc)) as Scene;
  });
}

async function layerNames(page: Page): Promise<string[]> {
  return (await doc(page)).layers.map((l) => l.name);
}

/** The editor is up: its store exists and the canvas is on screen. */
async function openEditor(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(
    () => 'getState' in ((window as { __ebStore?: object }).__ebStore ?? {}),
  );
  await expect(page.getByRole('button', { name: 'Add layer' })).toBeVisible();
}

/** Waits until the autosaved copy is the document on screen. */
async function waitForAutosave(page: Page): Promise<void> {
  const expected = await doc(page);
  await expect
    .poll(async () => {
      const r = await autosaved(page);
      return r ? (JSON.parse(r.text) as Scene) : null;
    })
    .toEqual(expected);
}

async function addLayer(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Add layer' }).click();
}

async function saveToDownload(page: Page): Promise<{ name: string; text: string }> {
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    page.getByRole('button', { name: 'Save', exact: true }).click(),
  ]);
  const path = await download.path();
  return { name: download.suggestedFilename(), text: readFileSync(path, 'utf8') };
}

function frameOf(counter: string | null): number {
  return Number(/Frame (\d+)/.exec(counter ?? '')?.[1] ?? NaN);
}

async function openFile(page: Page, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([
    page.waitForEvent('filechooser'),
    page.getByRole('button', { name: 'Open', exact: true }).click(),
  ]);
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

test.describe('the document', () => {
  test('Save then Open gives back the same document', async ({ page }) => {
    await openEditor(page);
    await addLayer(page);
    const saved = await doc(page);

    const file = await saveToDownload(page);
    expect(file.name).toBe('scene.json');
    expect(JSON.parse(file.text)).toEqual(saved);
    await expect(page.getByRole('status').filter({ hasText: 'Saved scene.json' })).toBeVisible();

    // Change the work, then open the saved file: the document is the saved one again.
    await addLayer(page);
    await addLayer(page);
    expect((await doc(page)).layers.length).toBe(saved.layers.length + 2);
    await openFile(page, 'scene.json', file.text);
    await expect.poll(() => doc(page)).toEqual(saved);

    // Open replaces the document; it starts a fresh history.
    await expect(page.getByRole('button', { name: 'Undo' })).toBeDisabled();

    // An opened document plays from its first frame, as the command line renders it:
    // paused, the counter reads 0 after Open, not the frame the old work was at.
    const counter = page.getByLabel('Frame counter');
    await expect.poll(async () => frameOf(await counter.textContent())).toBeGreaterThan(30);
    await page.getByRole('button', { name: 'Pause', exact: true }).click();
    await openFile(page, 'scene.json', file.text);
    await expect(counter).toHaveText('Frame 0');
    await page.getByRole('button', { name: 'Play', exact: true }).click();

    // The next Save suggests the name of the file that was opened.
    await openFile(page, 'my drawing.json', file.text);
    await expect.poll(() => doc(page)).toEqual(saved);
    expect((await saveToDownload(page)).name).toBe('my drawing.json');
  });

  test('Ctrl+S saves and Ctrl+O opens', async ({ page }) => {
    await openEditor(page);
    await addLayer(page);
    const saved = await doc(page);
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.keyboard.press('Control+s'),
    ]);
    const text = readFileSync(await download.path(), 'utf8');
    expect(JSON.parse(text)).toEqual(saved);

    await addLayer(page);
    const [chooser] = await Promise.all([
      page.waitForEvent('filechooser'),
      page.keyboard.press('Control+o'),
    ]);
    await chooser.setFiles({
      name: 'scene.json',
      mimeType: 'application/json',
      buffer: Buffer.from(text),
    });
    await expect.poll(() => doc(page)).toEqual(saved);
  });

  test('a file that fails to load says why and leaves the work as it was', async ({ page }) => {
    await openEditor(page);
    await addLayer(page);
    const before = await doc(page);

    await openFile(page, 'broken.json', '{ "format": "energy-brushes-scene", ');
    const syntax = page.getByRole('alert').filter({ hasText: 'Could not open broken.json' });
    await expect(syntax).toBeVisible();
    await expect(syntax).toContainText('not valid JSON');
    expect(await doc(page)).toEqual(before);

    // Valid JSON, one wrong number deep inside: the message names its JSON path.
    const bad = structuredClone(before);
    bad.layers[0].strokes[0].width = -4;
    bad.width = -800;
    await openFile(page, 'negative.json', JSON.stringify(bad));
    const invalid = page.getByRole('alert').filter({ hasText: 'Could not open negative.json' });
    await expect(invalid).toBeVisible();
    await expect(invalid).toContainText('layers[0].strokes[0].width');
    await expect(invalid.getByText(/^width: /)).toBeVisible();
    expect(await doc(page)).toEqual(before);

    // The history is kept too: undo still takes back the layer added before.
    await page.getByRole('button', { name: 'Undo' }).click();
    expect((await doc(page)).layers.length).toBe(before.layers.length - 1);
  });

  test('undo and redo from the keyboard, not from inside a text field', async ({ page }) => {
    await openEditor(page);
    const start = await layerNames(page);
    await addLayer(page);
    await addLayer(page);
    const two = await layerNames(page);
    expect(two.length).toBe(start.length + 2);

    await page.locator('body').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('Control+z');
    expect(await layerNames(page)).toEqual(two.slice(0, -1));
    await page.keyboard.press('Control+z');
    expect(await layerNames(page)).toEqual(start);
    await page.keyboard.press('Control+Shift+z');
    expect(await layerNames(page)).toEqual(two.slice(0, -1));
    await page.keyboard.press('Control+y');
    expect(await layerNames(page)).toEqual(two);
    await page.keyboard.press('Meta+z');
    expect(await layerNames(page)).toEqual(two.slice(0, -1));
    await page.keyboard.press('Meta+Shift+z');
    expect(await layerNames(page)).toEqual(two);

    // In the rename field, Ctrl+Z is the field's own undo, not the document's.
    const name = page.getByText(two.at(-1)!, { exact: true });
    await name.dblclick();
    const field = page.getByRole('textbox', { name: 'Layer name' });
    await expect(field).toBeFocused();
    await field.pressSequentially('Sky');
    await page.keyboard.press('Control+z');
    expect(await layerNames(page)).toEqual(two);
    await page.keyboard.press('Escape');
  });
});

test.describe('autosave', () => {
  test('survives a reload', async ({ page }) => {
    await openEditor(page);
    await addLayer(page);
    await addLayer(page);
    const edited = await doc(page);
    await waitForAutosave(page);

    await page.reload();
    await openEditor(page);
    expect(await doc(page)).toEqual(edited);
  });

  test('writes nothing until something changed, so a reload cannot lose saved work', async ({
    page,
  }) => {
    await openEditor(page);
    await page.waitForTimeout(AUTOSAVE_SETTLE_MS);
    expect(await autosaved(page), 'the untouched example is not written').toBeNull();

    await addLayer(page);
    await waitForAutosave(page);
    const first = (await autosaved(page))!;
    const edited = await doc(page);

    // Reload and wait: the restored work is shown and not written again.
    await page.reload();
    await openEditor(page);
    expect(await doc(page)).toEqual(edited);
    await page.waitForTimeout(AUTOSAVE_SETTLE_MS);
    expect((await autosaved(page))!.revision).toBe(first.revision);
  });

  test('edits whose write had not landed when the page closed are still there', async ({
    page,
  }) => {
    await page.addInitScript(() => {
      // In the first load only, autosave writes never finish (the read half of their
      // read-then-write transaction never answers), as when a page closes mid-write.
      if (sessionStorage.getItem('loaded')) return;
      sessionStorage.setItem('loaded', '1');
      const get = IDBObjectStore.prototype.get;
      IDBObjectStore.prototype.get = function (this: IDBObjectStore, key: IDBValidKey) {
        if (this.transaction.mode === 'readwrite') return {} as IDBRequest;
        return get.call(this, key);
      };
    });
    await openEditor(page);
    await addLayer(page);
    await addLayer(page);
    const edited = await doc(page);
    await page.waitForTimeout(AUTOSAVE_SETTLE_MS);
    expect(await autosaved(page), 'no write landed').toBeNull();

    await page.reload();
    await openEditor(page);
    expect(await doc(page)).toEqual(edited);
    // …and the restored edits are written to IndexedDB now.
    await waitForAutosave(page);
  });

  test('a corrupt autosave does not break the editor and is kept aside', async ({ page }) => {
    await openEditor(page);
    await addLayer(page);
    await waitForAutosave(page);
    const record = (await autosaved(page))!;
    const broken = JSON.parse(record.text) as Scene;
    broken.layers[0].strokes[0].width = -1;
    await page.evaluate(
      ({ db, store, key, value }) =>
        new Promise<void>((resolve, reject) => {
          const open = indexedDB.open(db);
          open.onsuccess = () => {
            const tx = open.result.transaction(store, 'readwrite');
            tx.objectStore(store).put(value, key);
            tx.oncomplete = () => {
              open.result.close();
              resolve();
            };
            tx.onerror = () => reject(tx.error);
          };
        }),
      {
        db: DB_NAME,
        store: STORE_NAME,
        key: DOCUMENT_KEY,
        value: { ...record, text: JSON.stringify(broken) },
      },
    );

    await page.reload();
    await openEditor(page);
    const alert = page.getByRole('alert').filter({ hasText: 'autosaved work could not be opened' });
    await expect(alert).toBeVisible();
    await expect(alert).toContainText('layers[0].strokes[0].width');
    // The editor works: the example is open and edits are autosaved again.
    await addLayer(page);
    await waitForAutosave(page);
  });

  test('a full disk is shown once and stays, with Save; autosave resumes by itself', async ({
    page,
  }) => {
    await page.addInitScript(() => {
      // Every write fails as a browser out of storage quota fails it, until space is made.
      const put = IDBObjectStore.prototype.put;
      (window as unknown as { __diskFull: boolean }).__diskFull = true;
      IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args) {
        if ((window as unknown as { __diskFull: boolean }).__diskFull) {
          throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        }
        return put.apply(this, args);
      } as typeof put;
    });
    await openEditor(page);
    await addLayer(page);
    const failed = page.getByRole('alert').filter({ hasText: 'Autosave failed' });
    await expect(failed).toBeVisible();
    await expect(failed).toContainText('storage for this page is full');
    await expect(failed).toContainText('Your work is still here');
    await addLayer(page);
    await addLayer(page);
    await page.waitForTimeout(AUTOSAVE_SETTLE_MS);
    await expect(failed).toHaveCount(1);
    // Save is offered in the notice itself: the work goes to a file.
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      failed.getByRole('button', { name: 'Save', exact: true }).click(),
    ]);
    expect(JSON.parse(readFileSync(await download.path(), 'utf8')).layers).toEqual(
      (await doc(page)).layers,
    );
    // Space is made: with no new edit, autosave writes the work and says so.
    await page.evaluate(() => {
      (window as unknown as { __diskFull: boolean }).__diskFull = false;
    });
    await expect(page.getByRole('status').filter({ hasText: 'Autosave works again' })).toBeVisible({
      timeout: 15_000,
    });
    await expect(failed).toHaveCount(0);
    await waitForAutosave(page);
  });
});

test.describe('shortcuts', () => {
  test('B, E, Space, Delete, Esc and R', async ({ page }) => {
    await openEditor(page);
    const state = <T>(pick: string) =>
      page.evaluate(
        (k) =>
          (
            window as unknown as { __ebStore: { getState(): Record<string, unknown> } }
          ).__ebStore.getState()[k],
        pick,
      ) as Promise<T>;
    await page.locator('body').click({ position: { x: 5, y: 5 } });

    await page.keyboard.press('e');
    await expect(page.getByRole('button', { name: 'Energy brush' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await page.keyboard.press('b');
    await expect(page.getByRole('button', { name: 'Draw' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    expect(await state<string>('drawMode')).toBe('brush');

    const playing = await state<boolean>('playing');
    await page.keyboard.press('Space');
    expect(await state<boolean>('playing')).toBe(!playing);
    await page.keyboard.press('Space');
    expect(await state<boolean>('playing')).toBe(playing);

    // A button left focused by a click does not take Space: it still plays and pauses.
    const layers = (await doc(page)).layers.length;
    await page.getByRole('button', { name: 'Add layer' }).click();
    await page.keyboard.press('Space');
    expect(await state<boolean>('playing')).toBe(!playing);
    expect((await doc(page)).layers.length).toBe(layers + 1);
    await page.keyboard.press('Space');
    expect(await state<boolean>('playing')).toBe(playing);
    // A control reached with the keyboard keeps it: Space toggles the checkbox.
    const row = page.getByRole('listitem').filter({ hasText: (await doc(page)).layers[0].name });
    await row.getByText((await doc(page)).layers[0].name, { exact: true }).click();
    await page.keyboard.press('Tab');
    await expect(row.getByRole('checkbox', { name: 'Visible' })).toBeFocused();
    await page.keyboard.press('Space');
    expect((await doc(page)).layers[0].visible).toBe(false);
    expect(await state<boolean>('playing')).toBe(playing);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect((await doc(page)).layers.length).toBe(layers);
    await page.locator('body').click({ position: { x: 5, y: 5 } });

    // Select the example's first brush, then delete it from the keyboard.
    const first = (await doc(page)).layers[0].brushes[0].id;
    await page.evaluate(
      (id) =>
        (window as unknown as { __ebStore: { getState(): { set(p: object): void } } }).__ebStore
          .getState()
          .set({ selectedBrushId: id }),
      first,
    );
    await page.keyboard.press('Escape');
    expect(await state<string | null>('selectedBrushId')).toBeNull();
    await page.evaluate(
      (id) =>
        (window as unknown as { __ebStore: { getState(): { set(p: object): void } } }).__ebStore
          .getState()
          .set({ selectedBrushId: id }),
      first,
    );
    await page.keyboard.press('Delete');
    expect((await doc(page)).layers[0].brushes.map((b) => b.id)).not.toContain(first);
    await page.keyboard.press('Control+z');
    expect((await doc(page)).layers[0].brushes.map((b) => b.id)).toContain(first);

    // R is the recovery tool: the animation back to its first frame.
    const counter = page
      .getByRole('status', { name: 'Frame counter' })
      .or(page.getByLabel('Frame counter'));
    await expect(counter).not.toHaveText('Frame 0');
    if (await state<boolean>('playing')) await page.keyboard.press('Space');
    await page.keyboard.press('r');
    await expect(counter).toHaveText('Frame 0');
  });
});
