/**
 * What the export dialog decides, outside React: the settings it opens with and how
 * a change is kept valid (frame rate, size, duration), which formats this browser
 * cannot write, whether the clip barely moves, which export runs for which format,
 * and the words it shows. ExportDialog.tsx renders these and runs the action.
 */
import type { LoopPlan } from '../../clip/planLoop.ts';
import { BARELY_MOVES } from '../../clip/measureMotion.ts';
import {
  FORMATS,
  MAX_EXPORT_SIDE,
  MAX_SECONDS,
  defaultSettings,
  fpsLabel,
  frameRates,
  type ExportFormat,
  type ExportSettings,
} from './exportSettings.ts';
import type { VideoSupport } from './probeVideoSupport.ts';

/**
 * The last settings used, so the dialog opens as it was left (for this page's life).
 * `loop` is remembered only once the person has set it; until then it follows the scene.
 */
let remembered: Partial<ExportSettings> | null = null;

/** The settings the dialog opens with: the defaults for `doc`, then the last ones used. */
export function openingSettings(doc: { background: string; fps: number }): ExportSettings {
  return { ...defaultSettings(doc), ...remembered };
}

/** Whether the person has set Seamless loop (else it follows the scene's motion). */
export function loopChosen(): boolean {
  return remembered !== null && 'loop' in remembered;
}

/** Forgets the last settings used (a new page's dialog; tests). */
export function forgetSettings(): void {
  remembered = null;
}

/**
 * `settings` with `patch` applied, and remembered for the next opening. A frame rate
 * the new format cannot play becomes the fastest it can.
 */
export function changeSettings(
  settings: ExportSettings,
  patch: Partial<ExportSettings>,
  sceneFps: number,
): ExportSettings {
  const next = { ...settings, ...patch };
  const allowed = frameRates(sceneFps, FORMATS[next.format].maxFps);
  if (!allowed.some((r) => r.step === next.frameStep)) next.frameStep = allowed[0].step;
  const loopSet = 'loop' in patch || loopChosen();
  remembered = { ...next };
  if (!loopSet) delete remembered.loop;
  return next;
}

/** Why this browser cannot write `format` (video without an encoder), or null. */
export function formatUnavailable(
  format: ExportFormat,
  video: Record<'mp4' | 'webm', VideoSupport> | null,
): string | null {
  if (format !== 'mp4' && format !== 'webm') return null;
  if (!video) return 'Checking this browser’s video encoders…';
  return video[format].reason;
}

/** Duration as a field takes it: 0.1 s to MAX_SECONDS. */
export function clampSeconds(v: number): number {
  return Math.min(MAX_SECONDS, Math.max(0.1, v));
}

/** Seconds as a field shows them: to the hundredth (a frame at up to 100 fps). */
export function roundSeconds(s: number): number {
  return Math.round(s * 100) / 100;
}

/** A scale that gives each side at least 1 px and at most MAX_EXPORT_SIDE. */
export function clampScale(scale: number, doc: { width: number; height: number }): number {
  return Math.max(
    1 / Math.max(doc.width, doc.height),
    Math.min(scale, MAX_EXPORT_SIDE / Math.max(doc.width, doc.height)),
  );
}

/**
 * The scale a typed width (or height) asks for, `side` the scene's width (or
 * height); null for a value that is no size, which the field then drops.
 */
export function scaleForSide(
  px: number,
  side: number,
  doc: { width: number; height: number },
): number | null {
  return Number.isFinite(px) && px >= 1 ? clampScale(px / side, doc) : null;
}

/**
 * Whether the clip barely moves, and why, from the mean motion per scene frame of
 * the loop and of the plain clip (null while still measuring): a still format never
 * warns; a loop that is still while the plain clip moves has settled by the end of
 * its warm-up.
 */
export function stillWarning(
  animated: boolean,
  loopOn: boolean,
  loopMotion: number | null,
  plainMotion: number | null,
): string | null {
  const clipMotion = loopOn ? loopMotion : plainMotion;
  if (!animated || clipMotion === null || clipMotion >= BARELY_MOVES) return null;
  return loopOn && plainMotion !== null && plainMotion >= BARELY_MOVES
    ? 'This loop barely moves: the scene has settled by the end of the warm-up. Turn off Seamless loop to export it from frame 0, as it settles.'
    : 'This clip barely moves: it would look like a still picture. Add an energy brush, or set a layer running, to make the strokes move.';
}

/** What pressing the dialog's primary button does for `settings.format`. */
export type ExportAction =
  | { kind: 'save-scene' }
  /** The frame on the canvas now, as a PNG or SVG file named after its frame number. */
  | { kind: 'current-frame'; format: 'png' | 'svg'; fileName(frame: number): string }
  /** An animation, rendered in the export worker. */
  | { kind: 'animation'; settings: ExportSettings; fileBase: string; title: string };

/**
 * The action for the dialog's settings. `clip` is what the dialog shows: the open
 * document's name (or null), the clip's duration and first frame, the codecs found
 * for video, and the output's size and frame count (for the progress panel's title).
 */
export function exportAction(
  settings: ExportSettings,
  clip: {
    fileName: string | null;
    seconds: number;
    start: number;
    video: Record<'mp4' | 'webm', VideoSupport> | null;
    width: number;
    height: number;
    frames: number;
  },
): ExportAction {
  const fileBase = (clip.fileName ?? 'energy-brushes').replace(/\.json$/i, '');
  const format = settings.format;
  if (format === 'scene') return { kind: 'save-scene' };
  if (format === 'png' || format === 'svg') {
    const extension = FORMATS[format].extension;
    return {
      kind: 'current-frame',
      format,
      fileName: (frame) => `${fileBase}-frame-${String(frame).padStart(4, '0')}.${extension}`,
    };
  }
  return {
    kind: 'animation',
    settings: {
      ...settings,
      seconds: clip.seconds,
      start: clip.start,
      videoCodec:
        format === 'mp4' || format === 'webm' ? (clip.video?.[format].codec ?? null) : null,
    },
    fileBase: settings.loop ? `${fileBase}-loop` : fileBase,
    title: `${FORMATS[format].label} · ${clip.width} × ${clip.height} · ${clip.frames} frames`,
  };
}

/** The primary button's label. */
export function primaryLabel(format: ExportFormat): string {
  if (format === 'scene') return 'Save scene file';
  if (format === 'png') return 'Export PNG';
  if (format === 'svg') return 'Export SVG';
  return `Export ${FORMATS[format].label}`;
}

/** Whether the format has a picture size (Size and Look apply): not the scene, not the SVG at the scene's size. */
export function hasPictureSize(format: ExportFormat): boolean {
  return format !== 'scene' && format !== 'svg';
}

/** The footer's one line: what will be written. */
export function exportSummary(
  format: ExportFormat,
  doc: { width: number; height: number },
  out: { width: number; height: number; frames: number; fps: number },
): string {
  if (format === 'scene') return 'The document as a .json scene file';
  if (format === 'svg')
    return `${doc.width} × ${doc.height} px, vector: one group per layer, one path per stroke`;
  if (FORMATS[format].animated)
    return `${out.frames} frames · ${out.width} × ${out.height} px · ${fpsLabel(out.fps)} · ${(out.frames / out.fps).toFixed(2)} s`;
  return `${out.width} × ${out.height} px`;
}

/** The note under Transparent. */
export function transparencyNote(format: ExportFormat): string {
  const info = FORMATS[format];
  if (!info.transparency)
    return `${info.label} has no transparency: the background colour is painted.`;
  return format === 'gif'
    ? 'GIF transparency is all or nothing per pixel; soft edges get the nearest.'
    : 'The background colour, or none (an alpha channel).';
}

/** The note under Quality. */
export function qualityNote(format: ExportFormat): string {
  if (!FORMATS[format].lossy) return 'PNG is lossless: quality does not apply.';
  return format === 'gif'
    ? 'Fewer colours make a smaller file.'
    : 'Higher quality spends more bits per second.';
}

/** The note under Seamless loop: the loop's make-up, or which frames the range takes. */
export function rangeNote(
  loop: LoopPlan | null,
  range: { start: number; last: number },
  fps: number,
): string {
  if (loop) return loopSummary(loop, fps);
  return range.start > 0
    ? `Frames ${range.start}–${range.last} (the timeline’s export range); the ${range.start} before are a warm-up, simulated, not shown.`
    : `Frames 0–${range.last} (the timeline’s export range), from the strokes as drawn.`;
}

/** A loop's make-up, for people. */
export function loopSummary(plan: LoopPlan, fps: number): string {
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

/** `<input type=color>` takes #rrggbb only; other CSS colours show as black until picked. */
export function toHex(colour: string): string {
  if (/^#[0-9a-f]{6}$/i.test(colour)) return colour.toLowerCase();
  const short = /^#([0-9a-f])([0-9a-f])([0-9a-f])$/i.exec(colour);
  if (short)
    return `#${short[1]}${short[1]}${short[2]}${short[2]}${short[3]}${short[3]}`.toLowerCase();
  return '#000000';
}
