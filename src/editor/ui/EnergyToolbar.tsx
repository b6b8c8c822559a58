import type { ReactNode } from 'react';
import type { Draft } from 'immer';
import { useStore } from 'zustand';
import {
  PARTICLE_KINDS,
  particleKind,
  MATERIALS,
  MATERIAL_NAMES,
  type MaterialName,
  type EnergyBrush,
  type FadedParameter,
  type CustomParticle,
  type Scene,
  type Tint,
} from '../../core/index.ts';
import type { Simulation } from '../live/Simulation.ts';
import {
  findBrush,
  findForce,
  findLayer,
  removeBrush,
  setBrush,
  setFade,
  setLayer,
  setMaterial,
  setBrushTint,
  setRandomness,
  type BrushNumber,
} from '../state/commands.ts';
import { BRUSH_RANGES, LAYER_RANGES } from '../state/sliderRanges.ts';
import type { EditorStore, ViewOptions } from '../state/editorStore.ts';
import { withKeys } from '../keys/bindings.ts';
import { brushDefaults, type BrushSettings } from '../state/brushDefaults.ts';
import { dragKey, endDrag } from '../controls/dragKey.ts';
import { ForceKinds, SelectedForce } from './ForceControls.tsx';
import { ResetIcon } from '../controls/Icons.tsx';
import { Section } from '../controls/Section.tsx';
import { Slider, percent } from '../controls/Slider.tsx';
import { ToggleButton } from '../controls/ToggleButton.tsx';
import { TintPopover } from '../controls/TintPopover.tsx';

interface Props {
  store: EditorStore;
  sim: Simulation;
}

type Recipe = (draft: Draft<Scene>) => void;

interface ParameterRow {
  key: BrushNumber;
  label: string;
  min: number;
  max: number;
  step: number;
  format(v: number): string;
  hint: string;
  /** Interval is when particles are emitted, not a property a particle carries: it has no fade. */
  fades: boolean;
}

const PARAMETERS: ParameterRow[] = [
  {
    key: 'interval',
    label: 'Interval',
    ...BRUSH_RANGES.interval,
    format: (v) => `${Math.round(v)} f`,
    hint: 'Frames between two particles emitted by the brush',
    fades: false,
  },
  {
    key: 'speed',
    label: 'Speed',
    ...BRUSH_RANGES.speed,
    format: (v) => v.toFixed(1),
    hint: 'How fast particles travel along the brush, px per frame',
    fades: true,
  },
  {
    key: 'size',
    label: 'Size',
    ...BRUSH_RANGES.size,
    format: (v) => `${Math.round(v)}`,
    hint: 'Radius of the particles, px',
    fades: true,
  },
  {
    key: 'strength',
    label: 'Strength',
    ...BRUSH_RANGES.strength,
    format: (v) => v.toFixed(2),
    hint: 'How strongly particles push the strokes',
    fades: true,
  },
];

/**
 * What the parameter table edits: the selected brush, through undoable commands, or
 * the settings the next brush will get (not part of the document, so not undoable).
 */
interface BrushTarget {
  settings: BrushSettings;
  particle: string;
  setNumber(key: BrushNumber, value: number, committing: boolean): void;
  setRandomness(key: BrushNumber, value: number, committing: boolean): void;
  setFade(key: FadedParameter, end: 'in' | 'out', value: number, committing: boolean): void;
  setClockwise(value: boolean): void;
  setGust(value: number, committing: boolean): void;
  setTint(tint: Tint | null, label: string, key: string, committing: boolean): void;
}

function brushTarget(store: EditorStore, brush: EnergyBrush): BrushTarget {
  const id = brush.id;
  // Each slider drag is one undo step (see dragKey).
  const edit = (label: string, recipe: Recipe, key: string, committing: boolean) => {
    store.getState().edit(label, recipe, dragKey(`brush:${id}:${key}`));
    if (committing) endDrag();
  };
  return {
    settings: brush,
    particle: brush.particle,
    setNumber: (key, v, c) => edit(`Change brush ${key}`, setBrush(id, key, v), key, c),
    setRandomness: (key, v, c) =>
      edit(`Change ${key} randomness`, setRandomness(id, key, v), `${key}-randomness`, c),
    setFade: (key, end, v, c) =>
      edit(`Change ${key} fade ${end}`, setFade(id, key, end, v), `${key}-fade-${end}`, c),
    setClockwise: (v) =>
      store.getState().edit('Change swirl direction', setBrush(id, 'clockwise', v)),
    setGust: (v, c) => edit('Change brush gust', setBrush(id, 'gust', v), 'gust', c),
    setTint: (t, label, key, c) => edit(label, setBrushTint(id, t), `tint-${key}`, c),
  };
}

function defaultsTarget(settings: BrushSettings, particle: string): BrushTarget {
  const update = (patch: Partial<BrushSettings>) => brushDefaults.setState(patch);
  return {
    settings,
    particle,
    setNumber: (key, v) => update({ [key]: v }),
    setRandomness: (key, v) => update({ randomness: { ...settings.randomness, [key]: v } }),
    setFade: (key, end, v) => {
      const fade = settings.fade[key] ?? { in: 0, out: 0 };
      update({ fade: { ...settings.fade, [key]: { ...fade, [end]: v } } });
    },
    setClockwise: (clockwise) => update({ clockwise }),
    setGust: (gust) => update({ gust }),
    setTint: (tint) => update({ tint }),
  };
}

/** The Energy brush tool's contextual toolbar (Figure 12). */
export function EnergyToolbar({ store, sim }: Props) {
  const particle = useStore(store, (s) => s.brushParticle);
  const placingForce = useStore(store, (s) => s.forceKind !== null);
  const selectedForce = useStore(store, (s) =>
    s.selectedForceId === null ? null : (findForce(s.doc, s.selectedForceId)?.force ?? null),
  );
  const custom = useStore(store, (s) => s.doc.particles);
  const selectedId = useStore(store, (s) => s.selectedBrushId);
  const selected = useStore(store, (s) =>
    s.selectedBrushId === null ? null : (findBrush(s.doc, s.selectedBrushId)?.brush ?? null),
  );
  const defaults = useStore(brushDefaults, (s) => s);
  const target = selected ? brushTarget(store, selected) : defaultsTarget(defaults, particle);

  return (
    <div className="context-body one-row">
      <Section title="Brush type" className="types">
        <div className="segmented wrap" role="group" aria-label="Particle type of new brushes">
          {PARTICLE_KINDS.map(({ id, label, color }) => (
            <ToggleButton
              key={id}
              pressed={!placingForce && particle === id}
              title={`Paint ${id} brushes (Alt+drag on a handle starts one there)`}
              onClick={() =>
                store.getState().set({ brushParticle: id, forceKind: null, selectedForceId: null })
              }
            >
              <span className="dot" style={{ background: color }} aria-hidden="true" />
              {label}
            </ToggleButton>
          ))}
          {custom.map((p) => (
            <ToggleButton
              key={p.id}
              pressed={!placingForce && particle === p.id}
              title={`Paint brushes of the custom particle ${p.name}`}
              onClick={() =>
                store
                  .getState()
                  .set({ brushParticle: p.id, forceKind: null, selectedForceId: null })
              }
            >
              <span className="dot" style={{ background: p.color }} aria-hidden="true" />
              {p.name}
            </ToggleButton>
          ))}
        </div>
      </Section>

      <ForceKinds store={store} />

      {selectedForce ? (
        <SelectedForce store={store} force={selectedForce} />
      ) : (
        <BrushParameters
          store={store}
          target={target}
          selectedName={selected ? particleName(selected.particle, custom) : null}
          selectedId={selectedId}
          colour={<BrushTint target={target} particles={custom} />}
        />
      )}

      <LayerConstraints store={store} />

      {/* Recovery over View, one column: the bar keeps one row down to a 1024 px window. */}
      <div className="section-stack">
        <Section title="Recovery">
          <button
            type="button"
            title={withKeys('Put every stroke back to its drawn shape', 'reset')}
            onClick={() => sim.reset()}
          >
            <ResetIcon />
            Reset
          </button>
        </Section>

        <ViewToggles store={store} />
      </div>
    </div>
  );
}

/**
 * The colour change of the selected brush (or of new brushes): its own tint, else
 * its custom particle's, shown as inherited. Off on a brush whose particle has one
 * keeps an own tint of amount 0; on again goes back to the particle's.
 */
function BrushTint({ target, particles }: { target: BrushTarget; particles: CustomParticle[] }) {
  const own = target.settings.tint ?? null;
  const fromParticle = particles.find((p) => p.id === target.particle) ?? null;
  const inherited = own === null && fromParticle?.tint ? fromParticle : null;
  const tint = own ?? inherited?.tint ?? null;
  const onChange = (next: Tint | null, label: string, key: string, committing: boolean) => {
    let value = next;
    if (fromParticle?.tint) {
      if (next === null) value = { ...fromParticle.tint, amount: 0 };
      else if (key === 'on') value = null;
    }
    target.setTint(value, label, key, committing);
  };
  return <TintPopover tint={tint} inheritedFrom={inherited?.name ?? null} onChange={onChange} />;
}

function particleName(id: string, custom: { id: string; name: string }[]): string {
  return particleKind(id)?.label ?? custom.find((p) => p.id === id)?.name ?? id;
}

interface ParametersProps {
  store: EditorStore;
  target: BrushTarget;
  selectedName: string | null;
  selectedId: string | null;
  /** The colour change control, a row under the parameters. */
  colour: ReactNode;
}

/** The control panel (Figure 12d): each parameter with its randomness and fades. */
function BrushParameters({ store, target, selectedName, selectedId, colour }: ParametersProps) {
  const { settings } = target;
  const title = selectedName === null ? 'New brushes' : `Selected brush · ${selectedName}`;
  return (
    <Section title={title} className="brush">
      <div className="params">
        <span className="params-corner">
          {/* Always there, hidden without a selection: selecting a brush must not widen
              the panel, which could wrap the toolbar and move the canvas mid-drag. */}
          <button
            type="button"
            className="link"
            title="Delete the selected brush (Delete)"
            aria-hidden={selectedId === null}
            tabIndex={selectedId === null ? -1 : 0}
            style={{ visibility: selectedId === null ? 'hidden' : 'visible' }}
            onClick={() => {
              if (selectedId !== null)
                store.getState().edit('Delete brush', removeBrush(selectedId));
            }}
          >
            Delete brush
          </button>
        </span>
        <span className="params-head">Value</span>
        <span className="params-head">Randomness</span>
        <span className="params-head">Fade in</span>
        <span className="params-head">Fade out</span>
        {PARAMETERS.map((p) => (
          <ParameterRowView key={p.key} row={p} target={target} settings={settings} />
        ))}
        <span className="params-name" aria-hidden="true">
          Colour
        </span>
        <span className="params-colour">{colour}</span>
        {/* On the Colour row, so a swirl brush's extra option adds no row: a taller
            toolbar would move the canvas. */}
        <span className="params-rest">
          <Slider
            label="Gust"
            title="Gusts: how far the brush's strength swells and ebbs over a few seconds; keeps flags, hair and water moving"
            min={0}
            max={1}
            step={0.05}
            value={settings.gust ?? 0}
            format={(v) => `${Math.round(v * 100)}%`}
            onChange={(v, c) => target.setGust(v, c)}
          />
        </span>
        {particleKind(target.particle)?.clockwise && (
          <label
            className="check params-rest"
            title={`Which way ${target.particle} particles turn`}
          >
            <input
              type="checkbox"
              checked={settings.clockwise}
              onChange={(e) => target.setClockwise(e.currentTarget.checked)}
            />
            Clockwise
          </label>
        )}
      </div>
    </Section>
  );
}

function ParameterRowView({
  row,
  target,
  settings,
}: {
  row: ParameterRow;
  target: BrushTarget;
  settings: BrushSettings;
}) {
  const fade = settings.fade[row.key] ?? { in: 0, out: 0 };
  return (
    <>
      <span className="params-name" title={row.hint} aria-hidden="true">
        {row.label}
      </span>
      <Slider
        label={row.label}
        hideLabel
        title={row.hint}
        min={row.min}
        max={row.max}
        step={row.step}
        value={settings[row.key]}
        format={row.format}
        onChange={(v, c) => target.setNumber(row.key, v, c)}
      />
      <Slider
        label={`${row.label} randomness`}
        hideLabel
        min={0}
        max={1}
        step={0.01}
        value={settings.randomness[row.key]}
        format={percent}
        onChange={(v, c) => target.setRandomness(row.key, v, c)}
      />
      {row.fades ? (
        <>
          <Slider
            label={`${row.label} fade in`}
            hideLabel
            min={0}
            max={1}
            step={0.01}
            value={fade.in}
            format={percent}
            onChange={(v, c) => target.setFade(row.key, 'in', v, c)}
          />
          <Slider
            label={`${row.label} fade out`}
            hideLabel
            min={0}
            max={1}
            step={0.01}
            value={fade.out}
            format={percent}
            onChange={(v, c) => target.setFade(row.key, 'out', v, c)}
          />
        </>
      ) : (
        <span className="params-none" aria-hidden="true">
          —
        </span>
      )}
    </>
  );
}

/**
 * The active layer's material (a recipe for the settings below it) and its stretch,
 * rigidity strength (Figure 12f, g; Figure 15), elastic pull, flutter, swing and fold.
 */
function LayerConstraints({ store }: { store: EditorStore }) {
  const layer = useStore(store, (s) =>
    s.activeLayerId === null ? null : (findLayer(s.doc, s.activeLayerId) ?? null),
  );
  const id = layer?.id ?? null;
  const change = (
    label: string,
    key: 'stretch' | 'rigidity' | 'elasticity' | 'flutter' | 'swing' | 'fold',
    value: number,
    committing: boolean,
  ) => {
    if (id === null) return;
    store.getState().edit(label, setLayer(id, key, value), dragKey(`layer:${id}:${key}`));
    if (committing) endDrag();
  };
  const material = layer?.material ?? 'custom';
  const chooseMaterial = (name: string) => {
    if (id === null) return;
    const m = name in MATERIALS ? MATERIALS[name as MaterialName] : null;
    store.getState().edit(`Material: ${m ? m.label : 'Custom'}`, setMaterial(id, name, m));
  };
  return (
    <Section title={layer ? `Layer · ${layer.name}` : 'Layer'} className="constraints">
      <label
        className="material"
        title="Sets stretch, rigidity, elasticity, flutter, swing and fold for this layer. Cloth and Custom make filled shapes meshes that keep their form; Smoke, Water and Fire make them flow"
      >
        <span>Material</span>
        <select
          value={material}
          disabled={!layer}
          onChange={(e) => chooseMaterial(e.currentTarget.value)}
        >
          {MATERIAL_NAMES.map((name) => (
            <option key={name} value={name}>
              {MATERIALS[name].label}
            </option>
          ))}
          <option value="custom">Custom</option>
        </select>
      </label>
      <Slider
        label="Stretch"
        title="Stretch iterations per frame: higher keeps strokes closer to their length"
        {...LAYER_RANGES.stretch}
        value={layer?.stretch ?? 0}
        disabled={!layer}
        onChange={(v, c) => change('Change stretch', 'stretch', Math.round(v), c)}
      />
      <Slider
        label="Rigidity strength"
        shortLabel="Rigidity"
        title="Rigidity strength: how firmly the parts you painted rigid (green) keep their drawn shape while the rest moves; 0 lets them bend like the rest, 1 keeps them exactly as drawn. On a filled shape with nothing painted, how firmly the whole shape keeps its drawn form"
        {...LAYER_RANGES.rigidity}
        value={layer?.rigidity ?? 0}
        disabled={!layer}
        format={(v) => v.toFixed(2)}
        onChange={(v, c) => change('Change rigidity strength', 'rigidity', v, c)}
      />
      <Slider
        label="Elasticity"
        title="How much of its way back to the drawn shape a stroke swings each frame: keeps the motion going"
        {...LAYER_RANGES.elasticity}
        value={layer?.elasticity ?? 0}
        disabled={!layer}
        format={(v) => `${(v * 100).toFixed(1)}%`}
        onChange={(v, c) => change('Change elasticity', 'elasticity', v, c)}
      />
      <Slider
        label="Flutter"
        title="How far the particles push to one side and then the other as they pass: makes cloth wave in a wind along it"
        {...LAYER_RANGES.flutter}
        value={layer?.flutter ?? 0}
        disabled={!layer}
        format={(v) => v.toFixed(2)}
        onChange={(v, c) => change('Change flutter', 'flutter', v, c)}
      />
      <Slider
        label="Swing"
        title="How much of its motion a stroke carries into the next frame: pushed strands and cloth swing past their rest and back"
        {...LAYER_RANGES.swing}
        value={layer?.swing ?? 0}
        disabled={!layer}
        format={(v) => v.toFixed(2)}
        onChange={(v, c) => change('Change swing', 'swing', v, c)}
      />
      <Slider
        label="Fold"
        title="How freely filled shapes fold inside, like cloth rather than card: 0 holds them flat, 1 lets them ripple and fold while keeping their area"
        {...LAYER_RANGES.fold}
        value={layer?.fold ?? 0}
        disabled={!layer}
        format={(v) => v.toFixed(2)}
        onChange={(v, c) => change('Change fold', 'fold', v, c)}
      />
    </Section>
  );
}

const VIEWS: { key: keyof ViewOptions; label: string; hint: string }[] = [
  {
    key: 'showParticles',
    label: 'Show flow particles',
    hint: 'Particle icons, coloured by type, sized and shaded by size and strength',
  },
  { key: 'showField', label: 'Show velocity field', hint: 'Arrows of the flow particles’ field' },
  { key: 'showFill', label: 'Show fill', hint: 'Draw strokes as filled regions' },
];

function ViewToggles({ store }: { store: EditorStore }) {
  const view = useStore(store, (s) => s.view);
  return (
    <Section title="View" className="view">
      {VIEWS.map((v) => (
        <label key={v.key} className="check" title={v.hint}>
          <input
            type="checkbox"
            checked={view[v.key]}
            onChange={(e) =>
              store
                .getState()
                .set({ view: { ...store.getState().view, [v.key]: e.currentTarget.checked } })
            }
          />
          {v.label}
        </label>
      ))}
    </Section>
  );
}
