import { useStore } from 'zustand';
import type { Simulation } from '../live/Simulation.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { DrawToolbar } from './DrawToolbar.tsx';
import { EnergyToolbar } from './EnergyToolbar.tsx';
import { MotionToolbar } from './MotionToolbar.tsx';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

/** The contextual toolbar (Figure 9d): the controls of the active global tool. */
export function ContextBar({ store, sim }: Props) {
  const tool = useStore(store, (s) => s.tool);
  return (
    <div className="context" role="toolbar" aria-label={`${TOOL_NAMES[tool]} options`}>
      {tool === 'draw' && <DrawToolbar store={store} />}
      {tool === 'energy' && <EnergyToolbar store={store} sim={sim} />}
      {/* A tool of a later version says what it will do; no controls that do nothing. */}
      {tool === 'motion' && <MotionToolbar store={store} />}
      {tool === 'design' && (
        <p className="coming">
          <strong>Flow particle design</strong> lets you sketch the velocity field of a new flow
          particle, with keyframes for fields that change over time; it then appears as a brush type
          of the Energy brush tool. It arrives in a later version.
        </p>
      )}
    </div>
  );
}

const TOOL_NAMES = {
  draw: 'Draw',
  energy: 'Energy brush',
  motion: 'Motion',
  design: 'Flow particle design',
} as const;
