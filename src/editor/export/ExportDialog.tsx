import { svgFrame } from '../../export/svgFrame.ts';
import { drawableFrame } from '../live/copyFrame.ts';
import { useEffect, useId, useMemo, useState, type ReactNode } from 'react';
import { useStore } from 'zustand';
import { BARELY_MOVES, measureMotion } from '../../clip/measureMotion.ts';
import { planLoop } from '../../clip/planLoop.ts';
import type { Scene } from '../../core/index.ts';
import type { Simulation } from '../live/Simulation.ts';
import { saveSceneFile } from '../persistence/index.ts';
import { currentFile } from '../persistence/sceneFile.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { exportRange, resolveRange, setExportRange } from './exportRange.ts';
import { useModalDialog } from '../controls/useModalDialog.ts';
import { downloadBlob } from './downloadBlob.ts';
import {
  changeSettings,
  clampSeconds,
  exportAction,
  exportSummary,
  formatUnavailable,
  hasPictureSize,
  loopChosen,
  openingSettings,
  primaryLabel,
  qualityNote,
  rangeNote,
  roundSeconds,
  scaleForSide,
  stillWarning as stillWarningFor,
  toHex,
  transparencyNote,
} from './exportChoices.ts';
import { exportJobs, startExport } from './exportJob.ts';
import {
  FORMAT_ORDER,
  FORMATS,
  MAX_SECONDS,
  MAX_EXPORT_SIDE,
  QUALITIES,
  SCALES,
  fpsLabel,
  frameRates,
  outputSize,
  type ExportSettings,
} from './exportSettings.ts';
import { codecName, probeVideoSupport, type VideoSupport } from './probeVideoSupport.ts';
import { renderCurrentFrame } from './renderCurrentFrame.ts';

interface Props {
  store: EditorStore;
  sim: Simulation;
  onClose(): void;
}

/**
 * `Export…`: the format, size, timing and look of an export. A modal dialog while
 * choosing; the export itself runs in a worker behind the progress panel, so the
 * editor is free again as soon as Export is pressed.
 */
export function ExportDialog({ store, sim, onClose }: Props) {
  const doc = useStore(store, (s) => s.doc);
  const running = useStore(exportJobs, (s) => s.job?.status === 'running');
  const [settings, setSettings] = useState<ExportSettings>(() => openingSettings(doc));
  // Duration as typed, before Enter or blur applies it: the summary follows it at once.
  const [typedSeconds, setTypedSeconds] = useState<number | null>(null);
  const [video, setVideo] = useState<Record<'mp4' | 'webm', VideoSupport> | null>(null);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<string | null>(null);
  const modal = useModalDialog(onClose);
  const id = useId();

  const format = FORMATS[settings.format];
  const { width, height } = outputSize(doc, settings.scale);
  const rates = frameRates(doc.fps, format.maxFps);
  const fps = doc.fps / settings.frameStep;
  // Which frames: the timeline's export range (this dialog's Start and Duration set it too).
  const range = resolveRange(useStore(exportRange), doc.fps, settings.seconds);

  const set = (patch: Partial<ExportSettings>) => {
    setError(null);
    setSettings((s) => changeSettings(s, patch, doc.fps));
  };
  const seconds = typedSeconds ?? range.frames / doc.fps;

  // Codecs can depend on the picture size (codec levels), so ask again when it changes.
  useEffect(() => {
    let live = true;
    probeVideoSupport(width, height).then(
      (v) => live && setVideo(v),
      () => live && setVideo(null),
    );
    return () => {
      live = false;
    };
  }, [width, height]);

  const blocked = formatUnavailable(settings.format, video);

  // The loop as it would be planned, whether or not Seamless loop is on: its motion
  // decides the default, and the note describes it.
  const plainFrames = Math.max(1, Math.round(seconds * doc.fps));
  const rangeLast = range.start + plainFrames - 1;
  const loopPlan = useMemo(
    () =>
      planLoop(doc, {
        minFrames: plainFrames,
        frameStep: settings.frameStep,
        findSeam: false,
        warmup: range.start > 0 ? range.start : undefined,
      }),
    [doc, plainFrames, settings.frameStep, range.start],
  );
  const loopNote = settings.loop && format.animated ? { plan: loopPlan } : null;
  const motion = useClipMotion(
    doc,
    format.animated ? Math.max(loopPlan.warmup + loopPlan.length, range.start + plainFrames) : 0,
  );
  const loopMotion = motion?.meanStep(loopPlan.warmup, loopPlan.warmup + loopPlan.length) ?? null;
  const plainMotion = motion?.meanStep(range.start, range.start + plainFrames) ?? null;

  // Seamless loop suits a scene that keeps moving after its warm-up; on one that has
  // settled by then it would export a still picture, so it starts off there (until
  // the person sets it).
  const loopSet = loopChosen();
  const loopStill = loopMotion !== null && loopMotion < BARELY_MOVES;
  // Adjusted while rendering, as React advises for state that follows other values.
  if (!loopSet && loopStill && settings.loop) setSettings({ ...settings, loop: false });

  const clipMotion = loopNote ? loopMotion : plainMotion;
  const stillWarning = stillWarningFor(format.animated, loopNote !== null, loopMotion, plainMotion);

  const sceneFrames = loopNote ? loopNote.plan.length : plainFrames;
  const outFrames = Math.ceil(sceneFrames / settings.frameStep);
  const transparent = settings.transparent && format.transparency;

  const submit = async () => {
    if (blocked || busy) return;
    const action = exportAction(settings, {
      fileName: currentFile.name,
      seconds,
      start: range.start,
      video,
      width,
      height,
      frames: outFrames,
    });
    try {
      if (action.kind === 'save-scene') {
        setBusy(true);
        await saveSceneFile(store);
      } else if (action.kind === 'current-frame' && action.format === 'png') {
        setBusy(true);
        const { blob, frame } = await renderCurrentFrame(doc, sim, settings);
        downloadBlob(blob, action.fileName(frame));
      } else if (action.kind === 'current-frame') {
        setBusy(true);
        const frame = drawableFrame(await sim.snapshot());
        const { svg } = svgFrame(frame);
        downloadBlob(new Blob([svg], { type: FORMATS.svg.mime }), action.fileName(frame.frame));
      } else {
        startExport(doc, action.settings, action.fileBase, action.title);
      }
      onClose();
    } catch (e) {
      setError(e instanceof Error ? e.message : String(e));
    } finally {
      setBusy(false);
    }
  };

  const scaleIsPreset = SCALES.includes(settings.scale);
  const setSide = (px: number, side: number) => {
    const scale = scaleForSide(px, side, doc);
    if (scale !== null) set({ scale });
  };

  return (
    <dialog
      {...modal}
      className="export-dialog"
      aria-labelledby={`${id}-title`}
      // What the motion measurement has found so far (tests wait for it).
      data-motion={clipMotion === null ? 'measuring' : stillWarning ? 'still' : 'moving'}
    >
      <form
        onSubmit={(e) => {
          e.preventDefault();
          void submit();
        }}
      >
        <header className="export-head">
          <h2 id={`${id}-title`}>Export</h2>
          <span className="export-sub">
            {doc.width} × {doc.height} px scene · {doc.fps} fps
          </span>
        </header>

        <div className="export-body">
          <fieldset className="export-formats">
            <legend>Format</legend>
            {FORMAT_ORDER.map((f) => {
              const off = formatUnavailable(f, video);
              const support = f === 'mp4' || f === 'webm' ? video?.[f] : undefined;
              const codec = support?.codec ? codecName(support.codec) : null;
              return (
                <label
                  key={f}
                  className={`format-option${settings.format === f ? ' selected' : ''}${off ? ' off' : ''}`}
                >
                  <input
                    type="radio"
                    name={`${id}-format`}
                    value={f}
                    checked={settings.format === f}
                    disabled={off !== null && video !== null}
                    aria-label={FORMATS[f].label}
                    aria-describedby={`${id}-hint-${f}`}
                    onChange={() => set({ format: f })}
                  />
                  <span className="format-text">
                    <span className="format-name">
                      {FORMATS[f].label}
                      {codec && <span className="format-codec">{codec}</span>}
                    </span>
                    <span className="format-hint" id={`${id}-hint-${f}`}>
                      {off ?? support?.warning ?? FORMATS[f].hint}
                    </span>
                  </span>
                </label>
              );
            })}
          </fieldset>

          <div className="export-options">
            {settings.format === 'svg' && (
              <Group title="SVG frame">
                <p className="export-note">
                  The frame on the canvas now, at the scene’s size: one group per layer (labelled
                  for Inkscape and Illustrator), one path per stroke with its fill, colour, width
                  and opacity. A line of varying width is its filled outline; a tinted stroke takes
                  the mean of its colours; textures are not carried. Import brings it back.
                </p>
              </Group>
            )}
            {hasPictureSize(settings.format) && (
              <Group title="Size">
                <div className="export-row">
                  <Field label="Scale" id={`${id}-scale`}>
                    <select
                      id={`${id}-scale`}
                      value={scaleIsPreset ? String(settings.scale) : 'custom'}
                      onChange={(e) => {
                        if (e.currentTarget.value !== 'custom')
                          set({ scale: Number(e.currentTarget.value) });
                      }}
                    >
                      {SCALES.map((s) => (
                        <option key={s} value={String(s)}>
                          {Math.round(s * 100)}%
                        </option>
                      ))}
                      {!scaleIsPreset && (
                        <option value="custom">{Math.round(settings.scale * 1000) / 10}%</option>
                      )}
                    </select>
                  </Field>
                  <Field label="Width" id={`${id}-width`}>
                    <NumberInput
                      id={`${id}-width`}
                      value={width}
                      min={1}
                      max={MAX_EXPORT_SIDE}
                      unit="px"
                      onCommit={(w) => setSide(w, doc.width)}
                    />
                  </Field>
                  <Field label="Height" id={`${id}-height`}>
                    <NumberInput
                      id={`${id}-height`}
                      value={height}
                      min={1}
                      max={MAX_EXPORT_SIDE}
                      unit="px"
                      onCommit={(h) => setSide(h, doc.height)}
                    />
                  </Field>
                </div>
              </Group>
            )}

            {format.animated && (
              <Group title="Timing">
                <div className="export-row">
                  <Field label="Frame rate" id={`${id}-fps`}>
                    <select
                      id={`${id}-fps`}
                      value={String(settings.frameStep)}
                      onChange={(e) => set({ frameStep: Number(e.currentTarget.value) })}
                    >
                      {rates.map((r) => (
                        <option key={r.step} value={String(r.step)}>
                          {fpsLabel(r.fps)}
                        </option>
                      ))}
                    </select>
                  </Field>
                  <Field label="Start" id={`${id}-start`}>
                    <NumberInput
                      id={`${id}-start`}
                      value={roundSeconds(range.start / doc.fps)}
                      min={0}
                      max={MAX_SECONDS * 10}
                      step={0.1}
                      unit="s"
                      onCommit={(v) =>
                        setExportRange(Math.round(Math.max(0, v) * doc.fps), range.frames, doc.fps)
                      }
                    />
                  </Field>
                  <Field label="Duration" id={`${id}-seconds`}>
                    <NumberInput
                      id={`${id}-seconds`}
                      value={roundSeconds(seconds)}
                      min={0.1}
                      max={MAX_SECONDS}
                      step={0.1}
                      unit="s"
                      onDraft={(v) => setTypedSeconds(v === null ? null : clampSeconds(v))}
                      onCommit={(v) => {
                        setTypedSeconds(null);
                        const s = clampSeconds(v);
                        set({ seconds: s });
                        setExportRange(range.start, Math.round(s * doc.fps), doc.fps);
                      }}
                    />
                  </Field>
                </div>
                <label className="check export-check">
                  <input
                    type="checkbox"
                    checked={settings.loop}
                    aria-describedby={`${id}-loop-note`}
                    onChange={(e) => set({ loop: e.currentTarget.checked })}
                  />
                  Seamless loop
                </label>
                <p className="export-note" id={`${id}-loop-note`}>
                  {rangeNote(
                    loopNote?.plan ?? null,
                    { start: range.start, last: rangeLast },
                    doc.fps,
                  )}
                </p>
                {stillWarning && (
                  <p
                    className="export-warning"
                    role="status"
                    title={`Strokes move ${clipMotion!.toFixed(3)} px a frame on average (below ${BARELY_MOVES}).`}
                  >
                    {stillWarning}
                  </p>
                )}
              </Group>
            )}

            {hasPictureSize(settings.format) && (
              <Group title="Look">
                <div className="export-row">
                  {format.animated && (
                    <Field label="Quality" id={`${id}-quality`}>
                      <select
                        id={`${id}-quality`}
                        value={settings.quality}
                        disabled={!format.lossy}
                        aria-describedby={`${id}-quality-note`}
                        onChange={(e) =>
                          set({ quality: e.currentTarget.value as ExportSettings['quality'] })
                        }
                      >
                        {QUALITIES.map((q) => (
                          <option key={q.value} value={q.value}>
                            {q.label}
                            {settings.format === 'gif' ? ` (${q.gifColors} colours)` : ''}
                          </option>
                        ))}
                      </select>
                    </Field>
                  )}
                  <Field label="Background" id={`${id}-background`}>
                    <span className="swatch">
                      <input
                        id={`${id}-background`}
                        type="color"
                        value={toHex(settings.background)}
                        disabled={transparent}
                        onChange={(e) => set({ background: e.currentTarget.value })}
                      />
                    </span>
                  </Field>
                  <label className="check export-check">
                    <input
                      type="checkbox"
                      checked={transparent}
                      disabled={!format.transparency}
                      aria-describedby={`${id}-transparent-note`}
                      onChange={(e) => set({ transparent: e.currentTarget.checked })}
                    />
                    Transparent
                  </label>
                </div>
                <p className="export-note" id={`${id}-transparent-note`}>
                  {transparencyNote(settings.format)}
                </p>
                {format.animated && (
                  <p className="export-note" id={`${id}-quality-note`}>
                    {qualityNote(settings.format)}
                  </p>
                )}
              </Group>
            )}

            {settings.format === 'gif' && (
              <Group title="GIF">
                <div className="export-row" role="radiogroup" aria-label="GIF palette">
                  <label className="check export-check">
                    <input
                      type="radio"
                      name={`${id}-palette`}
                      checked={settings.gifPalette === 'global'}
                      onChange={() => set({ gifPalette: 'global' })}
                    />
                    Global palette
                  </label>
                  <label className="check export-check">
                    <input
                      type="radio"
                      name={`${id}-palette`}
                      checked={settings.gifPalette === 'per-frame'}
                      onChange={() => set({ gifPalette: 'per-frame' })}
                    />
                    Palette per frame
                  </label>
                  <label className="check export-check">
                    <input
                      type="checkbox"
                      checked={settings.dither}
                      onChange={(e) => set({ dither: e.currentTarget.checked })}
                    />
                    Dithering
                  </label>
                </div>
                <p className="export-note">
                  {settings.gifPalette === 'global'
                    ? 'One palette for all frames: smaller, no colour flicker.'
                    : 'Each frame its own colours: truer colours, larger file.'}
                  {settings.dither ? ' Ordered dithering smooths gradients.' : ''}
                </p>
              </Group>
            )}
          </div>
        </div>

        <footer className="export-foot">
          <span className="export-summary" aria-live="polite">
            {error ? (
              <span className="export-error" role="alert">
                {error}
              </span>
            ) : (
              exportSummary(settings.format, doc, { width, height, frames: outFrames, fps })
            )}
          </span>
          <button type="button" onClick={onClose}>
            Cancel
          </button>
          <button
            type="submit"
            className="primary"
            disabled={blocked !== null || busy || (format.animated && running)}
            title={format.animated && running ? 'Another export is running' : undefined}
          >
            {primaryLabel(settings.format)}
          </button>
        </footer>
      </form>
    </dialog>
  );
}

function Group({ title, children }: { title: string; children: ReactNode }) {
  const id = useId();
  return (
    <section className="export-group" aria-labelledby={id}>
      <h3 id={id}>{title}</h3>
      {children}
    </section>
  );
}

function Field({ label, id, children }: { label: string; id: string; children: ReactNode }) {
  return (
    <div className="export-field">
      <label htmlFor={id}>{label}</label>
      {children}
    </div>
  );
}

/** A number field that applies its value on Enter or blur, not on every keystroke. */
function NumberInput({
  id,
  value,
  min,
  max,
  step = 1,
  unit,
  onCommit,
  onDraft,
}: {
  id: string;
  value: number;
  min: number;
  max: number;
  step?: number;
  unit: string;
  onCommit(v: number): void;
  /** Called on every keystroke with the number typed (null when it is none yet). */
  onDraft?(v: number | null): void;
}) {
  const [text, setText] = useState(String(value));
  // A new value from outside replaces what is typed (adjusted while rendering).
  const [shown, setShown] = useState(value);
  if (value !== shown) {
    setShown(value);
    setText(String(value));
  }
  const commit = () => {
    const v = Number(text);
    if (text.trim() !== '' && Number.isFinite(v)) onCommit(v);
    else setText(String(value));
  };
  return (
    <span className="number-field">
      <input
        id={id}
        type="number"
        value={text}
        min={min}
        max={max}
        step={step}
        onChange={(e) => {
          const t = e.currentTarget.value;
          setText(t);
          const v = Number(t);
          onDraft?.(t.trim() !== '' && Number.isFinite(v) && v > 0 ? v : null);
        }}
        onBlur={commit}
        onKeyDown={(e) => {
          if (e.key === 'Enter') {
            e.preventDefault();
            commit();
          }
        }}
      />
      <span className="unit" aria-hidden="true">
        {unit}
      </span>
    </span>
  );
}

/** Per scene frame, how much the scene moves; simulated a few milliseconds at a time. */
function useClipMotion(doc: Scene, frames: number) {
  const profile = useMemo(() => measureMotion(doc), [doc]);
  const [, setMeasured] = useState(0);
  useEffect(() => {
    if (profile.frames() >= frames) return;
    let timer = 0;
    const run = () => {
      const until = performance.now() + 12;
      while (profile.frames() < frames && performance.now() < until) profile.advance(1);
      setMeasured(profile.frames());
      if (profile.frames() < frames) timer = window.setTimeout(run, 0);
    };
    timer = window.setTimeout(run, 0);
    return () => window.clearTimeout(timer);
  }, [profile, frames]);
  return frames > 0 && profile.frames() >= frames ? profile : null;
}
