import { useStore } from 'zustand';
import type { ForceKind, StaticForce } from '../../core/index.ts';
import { FORCE_COLORS } from '../../render/index.ts';
import { FORCE_NAMES } from '../tools/energyBrushTool.ts';
import { removeForce, setForce } from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { dragKey, endDrag } from '../controls/dragKey.ts';
import { Section } from '../controls/Section.tsx';
import { Slider } from '../controls/Slider.tsx';
import { ToggleButton } from '../controls/ToggleButton.tsx';

const KINDS: { kind: ForceKind; hint: string }[] = [
  {
    kind: 'gravity',
    hint: 'Click the canvas to pull the layer down, or drag the way it should pull',
  },
  { kind: 'wind', hint: 'Draw the path a steady wind blows along' },
  { kind: 'attractor', hint: 'Click where strokes should be drawn to' },
  { kind: 'repeller', hint: 'Click where strokes should be pushed away from' },
];

/** Static forces in the Energy brush tool: the kinds to place, in place of a brush type. */
export function ForceKinds({ store }: { store: EditorStore }) {
  const placing = useStore(store, (s) => s.forceKind);
  return (
    <>
      <Section title="Static forces" className="types">
        <div className="segmented wrap" role="group" aria-label="Static force to place">
          {KINDS.map(({ kind, hint }) => (
            <ToggleButton
              key={kind}
              pressed={placing === kind}
              title={hint}
              onClick={() => store.getState().set({ forceKind: placing === kind ? null : kind })}
            >
              <span className="dot" style={{ background: FORCE_COLORS[kind] }} aria-hidden="true" />
              {FORCE_NAMES[kind]}
            </ToggleButton>
          ))}
        </div>
      </Section>
    </>
  );
}

/** The selected force's settings (in place of the brush parameters), each drag one undo step. */
export function SelectedForce({ store, force }: { store: EditorStore; force: StaticForce }) {
  const id = force.id;
  const change = <K extends 'strength' | 'size' | 'direction'>(
    key: K,
    value: StaticForce[K],
    committing: boolean,
  ) => {
    store
      .getState()
      .edit(
        `Change ${FORCE_NAMES[force.kind].toLowerCase()} ${key}`,
        setForce(id, key, value),
        dragKey(`force:${id}:${key}`),
      );
    if (committing) endDrag();
  };
  const angle = Math.round((Math.atan2(force.direction[1], force.direction[0]) * 180) / Math.PI);
  return (
    <Section title={`Selected force · ${FORCE_NAMES[force.kind]}`} className="force">
      <Slider
        label="Force strength"
        min={-100}
        max={100}
        step={1}
        value={force.strength}
        title="How fast it moves the strokes, px per unit time (t_g = 0.1 of it a frame)"
        onChange={(v, c) => change('strength', v, c)}
      />
      {force.kind === 'gravity' ? (
        <Slider
          label="Direction"
          min={-180}
          max={180}
          step={1}
          value={angle}
          format={(v) => `${v}°`}
          title="The way it pulls: 90° is down"
          onChange={(v, c) => {
            const a = (v * Math.PI) / 180;
            const r3 = (x: number) => Math.round(x * 1000) / 1000;
            change('direction', [r3(Math.cos(a)), r3(Math.sin(a))], c);
          }}
        />
      ) : (
        <Slider
          label="Reach"
          min={5}
          max={400}
          step={1}
          value={force.size}
          format={(v) => `${v} px`}
          title={force.kind === 'wind' ? 'How far from its path it blows' : 'Radius of its pull'}
          onChange={(v, c) => change('size', v, c)}
        />
      )}
      <button
        type="button"
        title="Delete the selected force (Delete)"
        onClick={() => store.getState().edit('Delete force', removeForce(id))}
      >
        Delete force
      </button>
    </Section>
  );
}
