/**
 * Every output format, in one table: the command line's `render` (which `--out` asks
 * for which, its messages and help) and the editor's export dialog (its options, the
 * file it downloads) both derive from it. What each encoder does stays in its file.
 */
import { SCENE_LIMITS } from '../core/format/sceneLimits.ts';

export interface OutputFormatInfo {
  /** Its name in the export dialog (the option's accessible name). */
  label: string;
  /** What it is good for, shown under its name. */
  hint: string;
  /** The command line's words for such a file: "writing a GIF there would replace it". */
  noun: string;
  /** Its line in `render --help`. */
  cliHelp: string;
  /** What `render --out OUT` ends in to ask for it: an extension, or a folder. */
  cliOut: `.${string}` | 'folder';
  /** The file the editor downloads: its extension (no dot) and type. A PNG sequence comes as a .zip. */
  extension: string;
  mime: string;
  /** Several frames (the timing settings apply); else a still of one frame. */
  animated: boolean;
  /** An alpha channel (GIF's is 1-bit). */
  transparency: boolean;
  /** Quality trades size for fidelity (PNG is lossless). */
  lossy: boolean;
  /** Highest frame rate it plays at: above it an output keeps every k-th frame. */
  maxFps: number;
  /**
   * What its encoder takes of each kept frame: RGBA pixels, a PNG file, or the frame
   * itself (vector formats draw no pixels).
   */
  takes: 'rgba' | 'png' | 'frame';
}

/**
 * The largest side of a picture the encoders are given; the command line refuses
 * more. Encoders and memory give out long before (the editor stops lower still).
 */
export const MAX_OUTPUT_SIDE = 8192;

/** In the order the export dialog lists them. */
export const OUTPUT_FORMATS = {
  gif: {
    label: 'GIF',
    hint: 'Plays everywhere; 256 colours, 1-bit transparency',
    noun: 'a GIF',
    cliHelp: 'a GIF',
    cliOut: '.gif',
    extension: 'gif',
    mime: 'image/gif',
    animated: true,
    transparency: true,
    lossy: true,
    // GIF delays are hundredths of a second, and browsers stretch anything under 2.
    maxFps: 50,
    takes: 'rgba',
  },
  mp4: {
    label: 'MP4',
    hint: 'Video for social posts and editing software',
    noun: 'an MP4 video',
    cliHelp: 'an MP4 video',
    cliOut: '.mp4',
    extension: 'mp4',
    mime: 'video/mp4',
    animated: true,
    transparency: false,
    lossy: true,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'rgba',
  },
  webm: {
    label: 'WebM',
    hint: 'Video for the web',
    noun: 'a WebM video',
    cliHelp: 'a WebM video',
    cliOut: '.webm',
    extension: 'webm',
    mime: 'video/webm',
    animated: true,
    transparency: false,
    lossy: true,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'rgba',
  },
  'png-sequence': {
    label: 'PNG sequence',
    hint: 'One lossless image per frame, in a .zip',
    noun: 'a PNG frame',
    cliHelp: 'a PNG per frame: frame-0000.png, …',
    cliOut: 'folder',
    extension: 'zip',
    mime: 'application/zip',
    animated: true,
    transparency: true,
    lossy: false,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'png',
  },
  lottie: {
    label: 'Lottie',
    hint: 'Vector animation (JSON) for web and app players; each stroke a path',
    noun: 'a Lottie animation',
    cliHelp:
      'a Lottie animation: each stroke a shape layer key-framed every frame, a texture an image layer where its mesh stays rigid',
    cliOut: '.json',
    extension: 'json',
    mime: 'application/json',
    animated: true,
    // The background is a layer that can be left out.
    transparency: true,
    lossy: false,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'frame',
  },
  png: {
    label: 'PNG of this frame',
    hint: 'The frame on the canvas now',
    noun: 'a PNG',
    cliHelp: 'a PNG of the last frame',
    cliOut: '.png',
    extension: 'png',
    mime: 'image/png',
    animated: false,
    transparency: true,
    lossy: false,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'png',
  },
  svg: {
    label: 'SVG frame',
    hint: 'The frame on the canvas as vector paths, for Inkscape or Illustrator',
    noun: 'an SVG',
    cliHelp: "an SVG of the last frame, at the scene's size",
    cliOut: '.svg',
    extension: 'svg',
    mime: 'image/svg+xml',
    animated: false,
    transparency: false,
    lossy: false,
    maxFps: SCENE_LIMITS.maxFps,
    takes: 'frame',
  },
} as const satisfies Record<string, OutputFormatInfo>;

export type OutputFormat = keyof typeof OUTPUT_FORMATS;

/** The formats in the table's order. */
export const OUTPUT_FORMAT_IDS = Object.keys(OUTPUT_FORMATS) as OutputFormat[];

/**
 * Every k-th frame an output at `fps` keeps, so that it still plays in real time
 * where its format plays slower (a GIF above 50 fps).
 */
export function formatFrameStep(format: OutputFormat, fps: number): number {
  return Math.max(1, Math.ceil(fps / OUTPUT_FORMATS[format].maxFps));
}

/** The formats of several frames (`animated` in the table). */
export type AnimatedFormat = {
  [F in OutputFormat]: (typeof OUTPUT_FORMATS)[F]['animated'] extends true ? F : never;
}[OutputFormat];

/** Whether `format` is one of the table's animations (false for anything else). */
export function isAnimated(format: string): format is AnimatedFormat {
  return Object.hasOwn(OUTPUT_FORMATS, format) && OUTPUT_FORMATS[format as OutputFormat].animated;
}
