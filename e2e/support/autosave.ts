import type { Page } from '@playwright/test';
import {
  DB_NAME,
  DOCUMENT_KEY,
  SESSION_PREFIX,
  STORE_NAME,
  type AutosaveRecord,
} from '../../src/editor/persistence/autosaveDb.ts';
import { TAB_SESSION_KEY } from '../../src/editor/persistence/autosaveSessions.ts';

/**
 * This tab's autosaved record, read straight from IndexedDB (null if none). If the database
 * does not exist yet, its creation is aborted: a database created here, without the
 * editor's object store, would break the editor's own autosave.
 */
export async function autosavedRecord(page: Page): Promise<AutosaveRecord | null> {
  return page.evaluate(
    ({ db, store, key: first, prefix, tabKey }) =>
      new Promise<AutosaveRecord | null>((resolve, reject) => {
        const open = indexedDB.open(db);
        open.onupgradeneeded = () => open.transaction?.abort();
        open.onerror = () => resolve(null);
        open.onsuccess = () => {
          const conn = open.result;
          if (!conn.objectStoreNames.contains(store)) {
            conn.close();
            resolve(null);
            return;
          }
          // The record of this tab's session (the first session: the older key).
          const sid = sessionStorage.getItem(tabKey) ?? first;
          const key = sid === first ? first : prefix + sid;
          const get = conn.transaction(store).objectStore(store).get(key);
          get.onsuccess = () => {
            conn.close();
            resolve((get.result as AutosaveRecord | undefined) ?? null);
          };
          get.onerror = () => reject(get.error);
        };
      }),
    {
      db: DB_NAME,
      store: STORE_NAME,
      key: DOCUMENT_KEY,
      prefix: SESSION_PREFIX,
      tabKey: TAB_SESSION_KEY,
    },
  );
}
