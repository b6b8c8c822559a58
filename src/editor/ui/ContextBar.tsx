import { useStore } from 'zustand';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { DrawToolbar } from './DrawToolbar.tsx';
import { EnergyToolbar } from './EnergyToolbar.tsx';
import { MotionToolbar } from './MotionToolbar.tsx';
import { DesignPanel } from '../designer/DesignPanel.tsx';
import { toolById } from '../tools/editorTools.ts';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/** The contextual toolbar (Figure 9d): the controls of the active global tool. */
export function ContextBar({ store, sim }: Props) {
  const tool = useStore(store, (s) => s.tool);
  // The designer is a workspace, not a bar: it takes the context bar's place and the layer panel's.
  if (tool === 'design') return <DesignPanel store={store} />;
  return (
    <div className="context" role="toolbar" aria-label={`${toolById(tool).name} options`}>
      {tool === 'draw' && <DrawToolbar store={store} />}
      {tool === 'energy' && <EnergyToolbar store={store} sim={sim} />}
      {tool === 'motion' && <MotionToolbar store={store} />}
    </div>
  );
}
