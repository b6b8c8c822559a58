/**
 * The editor page: restore the autosaved work (or open the default example), wire
 * the document store, the live animation, autosave and shortcuts, and show the UI.
 */
import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { formatSceneError, loadScene, type Scene } from '../core/index.ts';
import smoke from '../../examples/smoke.json';
import { LiveSimulation } from './live/LiveSimulation.ts';
import type { Simulation } from './live/Simulation.ts';
import { WorkerSimulation } from './live/WorkerSimulation.ts';
import { installShortcuts } from './keys/shortcuts.ts';
import { restoreOutcome, startAutosave } from './persistence/index.ts';
import { createEditorStore } from './state/editorStore.ts';
import { App } from './ui/App.tsx';

async function start(): Promise<void> {
  const root = document.getElementById('root');
  if (!root) throw new Error('The page lacks its #root element.');

  // Autosave must not write before the saved copy has been read: if reading fails,
  // the copy may still be there, so autosave stays off and the user is told why.
  let restored: Scene | null = null;
  let restoredPlaying: boolean | null = null;
  let restoreError: string | null = null;
  try {
    const outcome = await restoreOutcome();
    restored = outcome.scene;
    restoredPlaying = outcome.playing ?? null;
  } catch (e) {
    restoreError = e instanceof Error ? e.message : String(e);
  }

  const store = createEditorStore(restored ?? defaultExample());
  // Paused as it was left: set before the animation starts, so not one frame plays.
  if (restoredPlaying !== null) store.getState().set({ playing: restoredPlaying });
  // The animation runs in a worker where the browser can paint a canvas from one
  // (?worker=0 keeps it on the main thread, for comparison).
  const inWorker =
    WorkerSimulation.supported() && new URLSearchParams(location.search).get('worker') !== '0';
  const sim: Simulation = inWorker ? new WorkerSimulation(store) : new LiveSimulation(store);
  if (restoreError === null) {
    startAutosave(store);
  } else {
    store
      .getState()
      .notify(
        'error',
        `Your autosaved work could not be read, so autosave is off for this tab (use Save): ${restoreError}`,
      );
  }
  installShortcuts(store, sim);

  createRoot(root).render(
    <StrictMode>
      <App store={store} sim={sim} />
    </StrictMode>,
  );
}

/** The bundled example that opens when there is no autosaved work. */
function defaultExample(): Scene {
  const result = loadScene(smoke);
  if (!result.ok) {
    // Only a broken build gets here; the examples are checked by the tests.
    throw new Error(
      `The default example does not load:\n${result.errors.map(formatSceneError).join('\n')}`,
    );
  }
  return result.scene;
}

start().catch((e: unknown) => {
  // Nothing of the editor is up; say so on the page rather than leave it blank.
  const message = document.createElement('p');
  message.className = 'fatal';
  message.setAttribute('role', 'alert');
  message.textContent = `The editor could not start: ${e instanceof Error ? e.message : String(e)}`;
  document.body.append(message);
  console.error(e);
});
