import { svgFrame } from '../../export/svgFrame.ts';
import { drawableFrame } from '../live/copyFrame.ts';
import { useEffect, useId, useMemo, useState, type ReactNode } from 'react';
import { useStore } from 'zustand';
import { BARELY_MOVES, measureMotion } from '../../clip/measureMotion.ts';
import { planLoop, type LoopPlan } from '../../clip/planLoop.ts';
import type { Scene } from '../../core/index.ts';
import type { Simulation } from '../live/Simulation.ts';
import { saveSceneFile } from '../persistence/index.ts';
import { currentFile } from '../persistence/sceneFile.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { exportRange, resolveRange, setExportRange } from '../timeline/exportRange.ts';
import { useModalDialog } from '../ui/useModalDialog.ts';
import { downloadBlob } from './downloadBlob.ts';
import { exportJobs, startExport } from './exportJob.ts';
import {
  FORMAT_ORDER,
  FORMATS,
  MAX_SECONDS,
  MAX_EXPORT_SIDE,
  QUALITIES,
  SCALES,
  defaultSettings,
  fpsLabel,
  frameRates,
  outputSize,
  type ExportFormat,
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
 * The last settings used, so the dialog opens as it was left (for this page's life).
 * `loop` is remembered only once the person has set it; until then it follows the scene.
 */
let remembered: Partial<ExportSettings> | null = null;

/**
 * `Export…`: the format, size, timing and look of an export. A modal dialog while
 * choosing; the export itself runs in a worker behind the progress panel, so the
 * editor is free again as soon as Export is pressed.
 */
export function ExportDialog({ store, sim, onClose }: Props) {
  const doc = useStore(store, (s) => s.doc);
  const running = useStore(exportJobs, (s) => s.job?.status === 'running');
  const [settings, setSettings] = useState<ExportSettings>(() => ({
    ...defaultSettings(doc),
    ...remembered,
  }));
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
    setSettings((s) => {
      const next = { ...s, ...patch };
      // A frame rate the new format cannot play becomes the fastest it can.
      const allowed = frameRates(doc.fps, FORMATS[next.format].maxFps);
      if (!allowed.some((r) => r.step === next.frameStep)) next.frameStep = allowed[0].step;
      const loopSet = 'loop' in patch || (remembered !== null && 'loop' in remembered);
      remembered = { ...next };
      if (!loopSet) delete remembered.loop;
      return next;
    });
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

  const unavailable = (f: ExportFormat): string | null => {
    if (f !== 'mp4' && f !== 'webm') return null;
    if (!video) return 'Checking this browser’s video encoders…';
    return video[f].reason;
  };
  const blocked = unavailable(settings.format);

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
  const loopChosen = remembered !== null && 'loop' in remembered;
  const loopStill = loopMotion !== null && loopMotion < BARELY_MOVES;
  useEffect(() => {
    if (!loopChosen && loopStill) setSettings((s) => (s.loop ? { ...s, loop: false } : s));
  }, [loopChosen, loopStill]);

  const clipMotion = loopNote ? loopMotion : plainMotion;
  const stillWarning =
    !format.animated || clipMotion === null || clipMotion >= BARELY_MOVES
      ? null
      : loopNote && plainMotion !== null && plainMotion >= BARELY_MOVES
        ? 'This loop barely moves: the scene has settled by the end of the warm-up. Turn off Seamless loop to export it from frame 0, as it settles.'
        : 'This clip barely moves: it would look like a still picture. Add an energy brush, or set a layer running, to make the strokes move.';

  const sceneFrames = loopNote ? loopNote.plan.length : plainFrames;
  const outFrames = Math.ceil(sceneFrames / settings.frameStep);
  const transparent = settings.transparent && format.transparency;

  const submit = async () => {
    if (blocked || busy) return;
    const fileBase = (currentFile.name ?? 'energy-brushes').replace(/\.json$/i, '');
    try {
      if (settings.format === 'scene') {
        setBusy(true);
        await saveSceneFile(store);
      } else if (settings.format === 'png') {
        setBusy(true);
        const { blob, frame } = await renderCurrentFrame(doc, sim, settings);
        downloadBlob(blob, `${fileBase}-frame-${String(frame).padStart(4, '0')}.png`);
      } else if (settings.format === 'svg') {
        setBusy(true);
        const frame = drawableFrame(await sim.snapshot());
        const { svg } = svgFrame(frame);
        const blob = new Blob([svg], { type: FORMATS.svg.mime });
        downloadBlob(blob, `${fileBase}-frame-${String(frame.frame).padStart(4, '0')}.svg`);
      } else {
        const videoCodec =
          settings.format === 'mp4' || settings.format === 'webm'
            ? (video?.[settings.format].codec ?? null)
            : null;
        startExport(
          doc,
          { ...settings, seconds, start: range.start, videoCodec },
          settings.loop ? `${fileBase}-loop` : fileBase,
          `${format.label} · ${width} × ${height} · ${outFrames} frames`,
        );
      }
      onClose();
    } catch (e) {
      setError(e instanceof Error ? e.message : String(e));
    } finally {
      setBusy(false);
    }
  };

  const scaleIsPreset = SCALES.includes(settings.scale);
  const setWidth = (w: number) => {
    if (Number.isFinite(w) && w >= 1) set({ scale: clampScale(w / doc.width, doc) });
  };
  const setHeight = (h: number) => {
    if (Number.isFinite(h) && h >= 1) set({ scale: clampScale(h / doc.height, doc) });
  };
  const primary =
    settings.format === 'scene'
      ? 'Save scene file'
      : settings.format === 'png'
        ? 'Export PNG'
        : settings.format === 'svg'
          ? 'Export SVG'
          : `Export ${format.label}`;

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
              const off = unavailable(f);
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
            {settings.format !== 'scene' && settings.format !== 'svg' && (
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
                      onCommit={setWidth}
                    />
                  </Field>
                  <Field label="Height" id={`${id}-height`}>
                    <NumberInput
                      id={`${id}-height`}
                      value={height}
                      min={1}
                      max={MAX_EXPORT_SIDE}
                      unit="px"
                      onCommit={setHeight}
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
                  {loopNote
                    ? loopSummary(loopNote.plan, doc.fps)
                    : range.start > 0
                      ? `Frames ${range.start}–${rangeLast} (the timeline’s export range); the ${range.start} before are a warm-up, simulated, not shown.`
                      : `Frames 0–${rangeLast} (the timeline’s export range), from the strokes as drawn.`}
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

            {settings.format !== 'scene' && settings.format !== 'svg' && (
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
                  {!format.transparency
                    ? `${format.label} has no transparency: the background colour is painted.`
                    : settings.format === 'gif'
                      ? 'GIF transparency is all or nothing per pixel; soft edges get the nearest.'
                      : 'The background colour, or none (an alpha channel).'}
                </p>
                {format.animated && (
                  <p className="export-note" id={`${id}-quality-note`}>
                    {!format.lossy
                      ? 'PNG is lossless: quality does not apply.'
                      : settings.format === 'gif'
                        ? 'Fewer colours make a smaller file.'
                        : 'Higher quality spends more bits per second.'}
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
            ) : settings.format === 'scene' ? (
              'The document as a .json scene file'
            ) : settings.format === 'svg' ? (
              `${doc.width} × ${doc.height} px, vector: one group per layer, one path per stroke`
            ) : format.animated ? (
              `${outFrames} frames · ${width} × ${height} px · ${fpsLabel(fps)} · ${(outFrames / fps).toFixed(2)} s`
            ) : (
              `${width} × ${height} px`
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
            {primary}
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
  useEffect(() => setText(String(value)), [value]);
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

function loopSummary(plan: LoopPlan, fps: number): string {
  const s = (frames: number) => `${Math.round((frames / fps) * 100) / 100} s`;
  const periods = plan.length / plan.period;
  const span =
    periods === 1
      ? `one ${s(plan.period)} period of the brushes’ rhythm`
      : `${periods} periods of ${s(plan.period)} of the brushes’ rhythm`;
  const partial =
    plan.partial.length > 0
      ? ` ${plan.partial.length} ${plan.partial.length === 1 ? 'rhythm does' : 'rhythms do'} not fit whole; the blend covers ${plan.partial.length === 1 ? 'it' : 'them'}.`
      : '';
  return `${s(plan.length)}: ${span}, after a warm-up. The last ${s(plan.blend)} is blended into the start.${partial}`;
}

function clampSeconds(v: number): number {
  return Math.min(MAX_SECONDS, Math.max(0.1, v));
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

/** Seconds as a field shows them: to the hundredth (a frame at up to 100 fps). */
function roundSeconds(s: number): number {
  return Math.round(s * 100) / 100;
}

function clampScale(scale: number, doc: { width: number; height: number }): number {
  return Math.max(
    1 / Math.max(doc.width, doc.height),
    Math.min(scale, MAX_EXPORT_SIDE / Math.max(doc.width, doc.height)),
  );
}

/** `<input type=color>` takes #rrggbb only; other CSS colours show as black until picked. */
function toHex(colour: string): string {
  if (/^#[0-9a-f]{6}$/i.test(colour)) return colour.toLowerCase();
  const short = /^#([0-9a-f])([0-9a-f])([0-9a-f])$/i.exec(colour);
  if (short)
    return `#${short[1]}${short[1]}${short[2]}${short[2]}${short[3]}${short[3]}`.toLowerCase();
  return '#000000';
}
