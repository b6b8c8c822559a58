import type { ReactNode } from 'react';
import { useStore } from 'zustand';
import type { EditorStore, Tool } from '../state/editorStore.ts';
import { DesignIcon, DrawIcon, EnergyIcon, MotionIcon } from './Icons.tsx';

interface ToolEntry {
  tool: Tool;
  /** The accessible name (DESIGN §5). */
  name: string;
  /** What fits under the icon; always a part of the name, so speech input finds it. */
  short: string;
  hint: string;
  icon: ReactNode;
}

const TOOLS: ToolEntry[] = [
  { tool: 'draw', name: 'Draw', short: 'Draw', hint: 'Draw strokes (B)', icon: <DrawIcon /> },
  {
    tool: 'energy',
    name: 'Energy brush',
    short: 'Energy',
    hint: 'Paint energy brushes that animate strokes (E)',
    icon: <EnergyIcon />,
  },
  {
    tool: 'motion',
    name: 'Motion',
    short: 'Motion',
    hint: 'Record a motion path for a layer',
    icon: <MotionIcon />,
  },
  {
    tool: 'design',
    name: 'Flow particle design',
    short: 'Particle',
    hint: 'Design custom flow particles',
    icon: <DesignIcon />,
  },
];

/** The global toolbar (Figure 9c): the four main tools, one of them active. */
export function GlobalToolbar({ store }: { store: EditorStore }) {
  const tool = useStore(store, (s) => s.tool);
  return (
    <div className="tools" role="toolbar" aria-orientation="vertical" aria-label="Tools">
      {TOOLS.map((t) => (
        <button
          key={t.tool}
          type="button"
          className="tool"
          aria-label={t.name}
          aria-pressed={tool === t.tool}
          title={t.hint}
          onClick={() => store.getState().set({ tool: t.tool })}
        >
          {t.icon}
          <span className="tool-name" aria-hidden="true">
            {t.short}
          </span>
        </button>
      ))}
    </div>
  );
}
