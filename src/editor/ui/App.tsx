import { useEffect } from 'react';
import { EditorCanvas } from '../canvas/EditorCanvas.tsx';
import { editorKeymap } from '../keys/bindings.ts';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { ContextBar } from './ContextBar.tsx';
import { GlobalToolbar } from './GlobalToolbar.tsx';
import { LayerPanel } from './LayerPanel.tsx';
import { Messages } from './Messages.tsx';
import { Timeline } from '../timeline/Timeline.tsx';
import { TopBar } from './TopBar.tsx';
import './editor.css';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/**
 * The editor's layout, after the paper's Figure 9: the bar that is always there on
 * top, the global toolbar down the left, the active tool's contextual toolbar
 * under the top bar, the main canvas with the timeline under it, and the layer panel
 * on the right.
 */
export function App({ store, sim }: Props) {
  // The one listener for the editor's keys; each part registers the actions it owns.
  useEffect(() => editorKeymap.install(window), []);
  return (
    <div className="editor">
      <TopBar store={store} sim={sim} />
      <GlobalToolbar store={store} />
      <ContextBar store={store} sim={sim} />
      <div className="stage-column">
        <main className="stage" aria-label="Canvas">
          <EditorCanvas store={store} sim={sim} />
          <Messages store={store} />
        </main>
        <Timeline store={store} sim={sim} />
      </div>
      <LayerPanel store={store} />
    </div>
  );
}
