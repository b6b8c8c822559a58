/**
 * What the export dialog asks for, and what each format can do. Plain data: it is
 * posted to the export worker as it is.
 */
import { SCENE_LIMITS } from '../../core/format/sceneLimits.ts';
import {
  formatFrameStep,
  OUTPUT_FORMAT_IDS,
  OUTPUT_FORMATS,
  type OutputFormat,
  type OutputFormatInfo,
} from '../../export/formats.ts';

export type ExportFormat = OutputFormat | 'scene';

export type ExportQuality = 'draft' | 'good' | 'high' | 'best';

export interface ExportSettings {
  format: ExportFormat;
  /** Output px per scene px; the aspect ratio is the scene's. */
  scale: number;
  /** Keep every k-th simulated frame: the output plays at scene fps / k, in real time. */
  frameStep: number;
  /** Length in seconds (a seamless loop rounds it up to whole periods). */
  seconds: number;
  /**
   * The first frame exported (the timeline's export range); the frames before it are
   * a warm-up, simulated and not shown. 0 with a seamless loop: its own warm-up.
   */
  start?: number;
  quality: ExportQuality;
  /** A CSS colour painted under the drawing, unless `transparent`. */
  background: string;
  transparent: boolean;
  loop: boolean;
  gifPalette: 'global' | 'per-frame';
  dither: boolean;
  /** The video codec the dialog found this browser encodes (mediabunny's name), or null to let the encoder pick. */
  videoCodec: string | null;
}

/** What the dialog knows of a format: the table's entry (see export/formats.ts). */
export type FormatInfo = Pick<
  OutputFormatInfo,
  'label' | 'hint' | 'extension' | 'mime' | 'animated' | 'transparency' | 'lossy' | 'maxFps'
>;

/** The output formats, and the scene file: the document itself, saved, not encoded. */
export const FORMATS: Record<ExportFormat, FormatInfo> = {
  ...OUTPUT_FORMATS,
  scene: {
    label: 'Scene file',
    hint: 'The document, to open again or render on the command line',
    extension: 'json',
    mime: 'application/json',
    animated: false,
    transparency: false,
    lossy: false,
    maxFps: SCENE_LIMITS.maxFps,
  },
};

/** The dialog's options, in order. */
export const FORMAT_ORDER: ExportFormat[] = [...OUTPUT_FORMAT_IDS, 'scene'];

export const QUALITIES: { value: ExportQuality; label: string; gifColors: number }[] = [
  { value: 'draft', label: 'Draft', gifColors: 32 },
  { value: 'good', label: 'Good', gifColors: 64 },
  { value: 'high', label: 'High', gifColors: 128 },
  { value: 'best', label: 'Best', gifColors: 256 },
];

export const SCALES = [0.25, 0.5, 0.75, 1, 1.5, 2];

/** Longest export, seconds. */
export const MAX_SECONDS = 60;
/**
 * Longest side the dialog offers, px: half of what the encoders are given on the
 * command line (MAX_OUTPUT_SIDE), as the pictures are drawn and held in a browser.
 */
export const MAX_EXPORT_SIDE = 4096;

export function defaultSettings(scene: { background: string; fps: number }): ExportSettings {
  return {
    format: 'gif',
    scale: 0.5,
    frameStep: formatFrameStep('gif', scene.fps),
    seconds: 2,
    quality: 'best',
    background: scene.background,
    transparent: false,
    loop: true,
    gifPalette: 'global',
    dither: false,
    videoCodec: null,
  };
}

/** The output size for a scene: rounded, at least 1 px. */
export function outputSize(scene: { width: number; height: number }, scale: number) {
  return {
    width: Math.max(1, Math.round(scene.width * scale)),
    height: Math.max(1, Math.round(scene.height * scale)),
  };
}

/**
 * The frame rates an export can have: the scene's fps divided by a whole number, so
 * every output frame is a simulated frame and the animation plays at its own speed.
 */
export function frameRates(sceneFps: number, maxFps: number): { step: number; fps: number }[] {
  const out = [];
  for (let step = 1; step <= 12; step++) {
    const fps = sceneFps / step;
    if (fps < 4) break;
    if (fps <= maxFps) out.push({ step, fps });
  }
  return out.length > 0 ? out : [{ step: 1, fps: sceneFps }];
}

export function fpsLabel(fps: number): string {
  return `${Math.round(fps * 100) / 100} fps`;
}
