/**
 * What the export dialog asks for, and what each format can do. Plain data: it is
 * posted to the export worker as it is.
 */

export type ExportFormat = 'gif' | 'mp4' | 'webm' | 'png-zip' | 'lottie' | 'png' | 'svg' | 'scene';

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

export interface FormatInfo {
  label: string;
  /** What it is good for, shown under its name. */
  hint: string;
  extension: string;
  /** Several frames (the timing settings apply). */
  animated: boolean;
  /** An alpha channel (GIF's is 1-bit). */
  transparency: boolean;
  /** Quality trades size for fidelity (PNG is lossless). */
  lossy: boolean;
  /** Highest frame rate the format plays at. */
  maxFps: number;
}

export const FORMATS: Record<ExportFormat, FormatInfo> = {
  gif: {
    label: 'GIF',
    hint: 'Plays everywhere; 256 colours, 1-bit transparency',
    extension: 'gif',
    animated: true,
    transparency: true,
    lossy: true,
    // GIF delays are hundredths of a second, and browsers stretch anything under 2.
    maxFps: 50,
  },
  mp4: {
    label: 'MP4',
    hint: 'Video for social posts and editing software',
    extension: 'mp4',
    animated: true,
    transparency: false,
    lossy: true,
    maxFps: 240,
  },
  webm: {
    label: 'WebM',
    hint: 'Video for the web',
    extension: 'webm',
    animated: true,
    transparency: false,
    lossy: true,
    maxFps: 240,
  },
  'png-zip': {
    label: 'PNG sequence',
    hint: 'One lossless image per frame, in a .zip',
    extension: 'zip',
    animated: true,
    transparency: true,
    lossy: false,
    maxFps: 240,
  },
  lottie: {
    label: 'Lottie',
    hint: 'Vector animation (JSON) for web and app players; each stroke a path',
    extension: 'json',
    animated: true,
    // The background is a layer that can be left out.
    transparency: true,
    lossy: false,
    maxFps: 240,
  },
  png: {
    label: 'PNG of this frame',
    hint: 'The frame on the canvas now',
    extension: 'png',
    animated: false,
    transparency: true,
    lossy: false,
    maxFps: 240,
  },
  svg: {
    label: 'SVG frame',
    hint: 'The frame on the canvas as vector paths, for Inkscape or Illustrator',
    extension: 'svg',
    animated: false,
    transparency: false,
    lossy: false,
    maxFps: 240,
  },
  scene: {
    label: 'Scene file',
    hint: 'The document, to open again or render on the command line',
    extension: 'json',
    animated: false,
    transparency: false,
    lossy: false,
    maxFps: 240,
  },
};

export const FORMAT_ORDER: ExportFormat[] = [
  'gif',
  'mp4',
  'webm',
  'png-zip',
  'lottie',
  'png',
  'svg',
  'scene',
];

export const QUALITIES: { value: ExportQuality; label: string; gifColors: number }[] = [
  { value: 'draft', label: 'Draft', gifColors: 32 },
  { value: 'good', label: 'Good', gifColors: 64 },
  { value: 'high', label: 'High', gifColors: 128 },
  { value: 'best', label: 'Best', gifColors: 256 },
];

export const SCALES = [0.25, 0.5, 0.75, 1, 1.5, 2];

/** Longest export, seconds; longest side, px. */
export const MAX_SECONDS = 60;
export const MAX_SIDE = 4096;

export function defaultSettings(scene: { background: string; fps: number }): ExportSettings {
  return {
    format: 'gif',
    scale: 0.5,
    frameStep: Math.max(1, Math.ceil(scene.fps / FORMATS.gif.maxFps)),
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
