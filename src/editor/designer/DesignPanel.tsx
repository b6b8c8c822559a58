import { useRef } from 'react';
import { useStore } from 'zustand';
import { PARTICLE_PRESETS } from '../../core/index.ts';
import { FORCE_COLORS } from '../../render/index.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { ClearIcon } from '../controls/Icons.tsx';
import { Slider } from '../controls/Slider.tsx';
import { ToggleButton } from '../controls/ToggleButton.tsx';
import { TintEditor } from '../controls/TintEditor.tsx';
import { dragKey, endDrag } from '../controls/dragKey.ts';
import { commitRaw, draftFromPreset, newDraft } from './designDraft.ts';
import { designerFor, type Designer } from './designer.ts';
import { FieldCanvas } from './FieldCanvas.tsx';
import { KeyframeList } from './KeyframeList.tsx';
import { ParticlePreview, useLayerForces } from './ParticlePreview.tsx';
import { previewForces, type PreviewForceSettings } from './previewScene.ts';
import { exportDesign, importParticleFile, PARTICLE_FILE_SUFFIX } from './particleFileIo.ts';
import { formatDivergence } from './formatDivergence.ts';

/**
 * The Flow particle design tool (paper: "Designing New Flow Particles", Figures
 * 16–17): a library of the scene's particles and presets across the top; the
 * velocity-field canvas with its sketch tools; beside it the design's name and
 * colour, its colour change, its key-frames, a live preview, and saving, export and import.
 */
export function DesignPanel({ store }: { store: EditorStore }) {
  const designer = designerFor(store);
  return (
    <section className="context designer" aria-label="Flow particle design">
      <Library store={store} designer={designer} />
      <div className="designer-body">
        <div className="designer-field">
          <SketchTools designer={designer} />
          <div className="field-frame">
            <FieldCanvas designer={designer} />
            <p id="field-canvas-help" className="field-help">
              Sketch strokes to set the field’s direction; the particle travels up. Letting go
              smooths the flow (see below).
            </p>
          </div>
          <Divergence designer={designer} />
        </div>
        <div className="designer-side">
          <Properties designer={designer} />
          <div className="designer-group" role="group" aria-label="Colour change">
            <h3 className="designer-heading" aria-hidden="true">
              Colour change
            </h3>
            <DesignTint designer={designer} />
          </div>
          <div className="designer-group" role="group" aria-label="Key-frames">
            <h3 className="designer-heading" aria-hidden="true">
              Key-frames
            </h3>
            <KeyframeList designer={designer} />
          </div>
          <div className="designer-group" role="group" aria-label="Preview">
            <h3 className="designer-heading" aria-hidden="true">
              Preview
            </h3>
            <ParticlePreview designer={designer} store={store} />
            <PreviewForces store={store} designer={designer} />
          </div>
          <SaveActions store={store} designer={designer} />
        </div>
      </div>
    </section>
  );
}

/** The scene's particles (to edit), a new one, and the presets. */
function Library({ store, designer }: { store: EditorStore; designer: Designer }) {
  const particles = useStore(store, (s) => s.doc.particles);
  const sourceId = useStore(designer.state, (s) => s.draft.sourceId);
  return (
    <div className="designer-library">
      <h2 className="designer-title">Flow particle design</h2>
      <div className="library-group" role="group" aria-label="Particles of this scene">
        <span className="library-label" aria-hidden="true">
          Scene
        </span>
        {particles.length === 0 && <span className="library-empty">none yet</span>}
        {particles.map((p) => (
          <ToggleButton
            key={p.id}
            pressed={sourceId === p.id}
            label={`Edit particle ${p.name}`}
            title={`Edit ${p.name}; its brushes follow live`}
            onClick={() => designer.openParticle(p.id)}
          >
            <span className="dot" style={{ background: p.color }} aria-hidden="true" />
            {p.name}
          </ToggleButton>
        ))}
        <button
          type="button"
          onClick={() => designer.open(newDraft())}
          title="Start an empty design"
        >
          New particle
        </button>
      </div>
      <div className="library-group" role="group" aria-label="Presets">
        <span className="library-label" aria-hidden="true">
          Presets
        </span>
        <div className="segmented">
          {PARTICLE_PRESETS.map((p) => (
            <button
              key={p.id}
              type="button"
              aria-label={`Preset ${p.name}`}
              title={`Start from the ${p.name.toLowerCase()} preset (${p.keyframes.length} key-frame${p.keyframes.length === 1 ? '' : 's'})`}
              onClick={() => designer.open(draftFromPreset(p))}
            >
              <span className="dot" style={{ background: p.color }} aria-hidden="true" />
              {p.name}
            </button>
          ))}
        </div>
      </div>
    </div>
  );
}

function SketchTools({ designer }: { designer: Designer }) {
  const mode = useStore(designer.state, (s) => s.mode);
  const radius = useStore(designer.state, (s) => s.radius);
  const showRaw = useStore(designer.state, (s) => s.showRaw);
  const clear = () => {
    const d = designer.draft;
    designer.update(
      commitRaw(d, new Float64Array(2 * d.resolution * d.resolution)),
      'Clear key-frame of',
    );
  };
  return (
    <div className="sketch-tools" role="toolbar" aria-label="Sketch tools">
      <div className="segmented">
        <ToggleButton
          pressed={mode === 'sketch'}
          title="Strokes set the field's direction"
          onClick={() => designer.set({ mode: 'sketch' })}
        >
          Sketch
        </ToggleButton>
        <ToggleButton
          pressed={mode === 'erase'}
          title="Strokes fade the field to zero"
          onClick={() => designer.set({ mode: 'erase' })}
        >
          Eraser
        </ToggleButton>
      </div>
      <Slider
        label="Brush radius"
        title="How far a stroke reaches, as a fraction of the particle's radius"
        min={0.05}
        max={0.6}
        step={0.01}
        value={radius}
        format={(v) => v.toFixed(2)}
        onChange={(v) => designer.set({ radius: v })}
      />
      <button type="button" title="Empty this key-frame's field" onClick={clear}>
        <ClearIcon />
        Clear
      </button>
      <div className="segmented" role="group" aria-label="Field shown">
        <ToggleButton
          pressed={!showRaw}
          title="The divergence-free field the particle carries"
          onClick={() => designer.set({ showRaw: false })}
        >
          Projected
        </ToggleButton>
        <ToggleButton
          pressed={showRaw}
          title="The field as sketched, before projection"
          onClick={() => designer.set({ showRaw: true })}
        >
          Raw
        </ToggleButton>
      </div>
    </div>
  );
}

/**
 * What the projection did to the active key-frame, in plain words; the divergence
 * before and after (the figures) are in the tooltip, and on data attributes for tests.
 */
function Divergence({ designer }: { designer: Designer }) {
  const k = useStore(designer.state, (s) => s.draft.keyframes[s.draft.active]);
  const sketched = k.divergenceRaw > 0;
  const ratio = sketched ? k.divergenceProjected / k.divergenceRaw : 0;
  const figures = sketched
    ? `Divergence of the sketch ${formatDivergence(k.divergenceRaw)}, after smoothing ${formatDivergence(k.divergenceProjected)} (${formatDivergence(ratio * 100)} % left).`
    : 'Divergence 0: nothing sketched yet.';
  return (
    <p className="divergence" aria-label="What letting go did" title={figures}>
      <span hidden data-divergence="raw" data-value={k.divergenceRaw} />
      <span hidden data-divergence="projected" data-value={k.divergenceProjected} />
      {sketched
        ? 'Smoothed when you let go: where your sketch would squeeze strokes together or pull them apart, the flow now goes round instead, so the particle only carries and swirls what it passes, as water and smoke do. Your strokes stay faintly under the arrows.'
        : 'Nothing sketched yet: the particle leaves strokes where they are.'}
    </p>
  );
}

function Properties({ designer }: { designer: Designer }) {
  const name = useStore(designer.state, (s) => s.draft.name);
  const color = useStore(designer.state, (s) => s.draft.color);
  const linked = useStore(designer.state, (s) => s.draft.sourceId !== null);
  return (
    <div className="designer-group properties" role="group" aria-label="Particle">
      <h3 className="designer-heading" aria-hidden="true">
        Particle {linked && <span className="badge">In scene · brushes update live</span>}
      </h3>
      <div className="properties-row">
        <label className="text-field">
          <span>Name</span>
          <input
            type="text"
            value={name}
            maxLength={80}
            aria-label="Particle name"
            onChange={(e) =>
              designer.update(
                { ...designer.draft, name: e.currentTarget.value },
                'Rename particle',
                'particle-name',
              )
            }
          />
        </label>
        <label className="swatch" title="The colour of its brushes and particle icons">
          <input
            type="color"
            value={color}
            aria-label="Particle colour"
            onChange={(e) =>
              designer.update(
                { ...designer.draft, color: e.currentTarget.value },
                'Recolour particle',
                'particle-colour',
              )
            }
          />
        </label>
      </div>
    </div>
  );
}

/** The design's colour change; its brushes without their own take it. */
function DesignTint({ designer }: { designer: Designer }) {
  const tint = useStore(designer.state, (s) => s.draft.tint);
  return (
    <TintEditor
      tint={tint}
      onChange={(next, label, key, committing) => {
        designer.update({ ...designer.draft, tint: next }, label, dragKey(`design-tint-${key}`));
        if (committing) endDrag();
      }}
    />
  );
}

/**
 * Static forces in the preview, to design a particle as it will act with them (hair
 * that falls and swirls): a gravity of the preview's own, and the active layer's
 * gravity. They change the preview only, never the document.
 */
function PreviewForces({ store, designer }: { store: EditorStore; designer: Designer }) {
  const settings = useStore(designer.state, (s) => s.previewForces);
  const layerForces = useLayerForces(store);
  const layerName = useStore(
    store,
    (s) => s.doc.layers.find((l) => l.id === s.activeLayerId)?.name ?? null,
  );
  const change = (patch: Partial<PreviewForceSettings>) =>
    designer.set({ previewForces: { ...settings, ...patch } });
  const gravities = layerForces.filter((f) => f.kind === 'gravity').length;
  const { leftOut } = previewForces({ ...settings, layerForces: true }, layerForces);
  return (
    <div className="preview-forces" role="group" aria-label="Static forces in the preview">
      <div className="segmented wrap">
        <ToggleButton
          pressed={settings.gravity}
          label="Preview gravity"
          title="Try the design under a gravity of the preview's own (the scene is not changed)"
          onClick={() => change({ gravity: !settings.gravity })}
        >
          <span className="dot" style={{ background: FORCE_COLORS.gravity }} aria-hidden="true" />
          Gravity
        </ToggleButton>
        <ToggleButton
          pressed={settings.layerForces && gravities > 0}
          disabled={gravities === 0}
          label="Preview with the layer's static forces"
          title={
            gravities === 0
              ? `${layerName ?? 'The active layer'} has no gravity to preview with`
              : `Add the gravity of ${layerName ?? 'the active layer'} to the preview`
          }
          onClick={() => change({ layerForces: !settings.layerForces })}
        >
          Layer's forces{gravities > 0 ? ` (${gravities})` : ''}
        </ToggleButton>
      </div>
      {settings.gravity && (
        <>
          <Slider
            label="Gravity strength"
            min={0}
            max={60}
            step={1}
            value={settings.gravityStrength}
            title="How fast it pulls, px per unit time, as a Gravity force's strength"
            onChange={(v) => change({ gravityStrength: v })}
          />
          <Slider
            label="Gravity direction"
            min={-180}
            max={180}
            step={1}
            value={settings.gravityAngle}
            format={(v) => `${v}°`}
            title="The way it pulls: 90° is down"
            onChange={(v) => change({ gravityAngle: v })}
          />
        </>
      )}
      {settings.layerForces && leftOut > 0 && (
        <p className="preview-forces-note">
          {leftOut === 1 ? 'One force' : `${leftOut} forces`} of the layer (wind, attractor,
          repeller) act at places on the canvas, not in the preview.
        </p>
      )}
    </div>
  );
}

function SaveActions({ store, designer }: { store: EditorStore; designer: Designer }) {
  const linked = useStore(designer.state, (s) => s.draft.sourceId !== null);
  const input = useRef<HTMLInputElement>(null);
  return (
    <div className="designer-actions" role="group" aria-label="Save and share">
      <button
        type="button"
        className="primary"
        onClick={() => designer.saveAsNew()}
        title="Add it to the scene's particles and to the Energy brush tool"
      >
        {linked ? 'Save as new particle' : 'Save particle'}
      </button>
      <button
        type="button"
        onClick={() => exportDesign(designer)}
        title="Download this design as a particle file"
      >
        Export particle
      </button>
      <button
        type="button"
        onClick={() => input.current?.click()}
        title="Add the particles of a particle file to the scene"
      >
        Import particles
      </button>
      <input
        ref={input}
        type="file"
        accept={`${PARTICLE_FILE_SUFFIX},.json,application/json`}
        className="visually-hidden"
        tabIndex={-1}
        aria-label="Particle file to import"
        onChange={(e) => {
          const file = e.currentTarget.files?.[0];
          e.currentTarget.value = '';
          if (file) void importParticleFile(file, store, designer);
        }}
      />
    </div>
  );
}
