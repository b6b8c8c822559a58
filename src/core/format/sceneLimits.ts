/** The paper's sampling distance, in px (strokes/sampleStroke.ts samples at it). */
export const SAMPLE_SPACING = 6;

/**
 * What a scene file may hold. A document over any of these is refused with an error
 * naming the field, so a hostile or corrupt file cannot make the loader, the
 * simulation or the renderer allocate without bound, hang, or meet a non-finite number.
 *
 * The sizes are generous for hand-drawn work (a 1280×720 scene of 20 layers ×
 * 200 strokes is a tenth of the sample budget) and small enough that a scene at every
 * limit at once still fits in a browser tab. Counts of arrays are checked before
 * anything else, so a document over a count limit is told only about the counts.
 */
export const SCENE_LIMITS = {
  /** Canvas width and height: integers, px. */
  minCanvasSize: 1,
  maxCanvasSize: 8192,
  /** Playback and export rate, frames per second (need not be an integer: 29.97). */
  minFps: 1,
  maxFps: 240,
  /** The seed is a 32-bit unsigned integer, what the PRNG takes. */
  maxSeed: 0xffff_ffff,
  /** Characters of the `$schema` reference (a URL or path). */
  maxSchemaReference: 2048,

  maxLayers: 64,
  maxStrokesPerLayer: 10_000,
  maxBrushesPerLayer: 1_000,
  maxForcesPerLayer: 100,
  /** |strength| of a static force, px per unit time. */
  maxForceStrength: 10_000,
  /** Reach of a static force, px. */
  maxForceSize: 8_192,
  /** Colour stops of a particle's tint. */
  maxTintStops: 8,
  /** Custom flow particles in the scene. */
  maxParticles: 64,

  /** Drawn points of one stroke (at least one: a dot). */
  minPointsPerStroke: 1,
  maxPointsPerStroke: 20_000,
  /** Anchor ranges and rigid ranges, each, per stroke. */
  maxRangesPerStroke: 1_000,
  /**
   * Samples the simulation starts with, over all strokes of the scene. Strokes are
   * sampled every `sampleSpacing` px of arc length, so this bounds the drawn length:
   * the loader estimates round(length / sampleSpacing) + 1 samples per stroke from the
   * polyline and refuses, without allocating, a scene whose strokes need more.
   */
  maxSamples: 200_000,
  sampleSpacing: SAMPLE_SPACING,
  /** Energy brush path points. */
  minBrushPathPoints: 2,
  maxBrushPathPoints: 10_000,
  /** Recorded motion-script points of one layer. */
  maxMotionPoints: 100_000,
  /** Points of all strokes, brush paths and motion scripts together. */
  maxTotalPoints: 2_000_000,

  /** Custom particle resolution n (its field is an n×n grid). */
  minResolution: 2,
  maxResolution: 64,
  minKeyframes: 1,
  maxKeyframes: 64,
  /** Frames one keyframe plays. */
  minLifetime: 1,
  maxLifetime: 1_000_000,
  /** Numbers of all keyframe fields together (each has exactly 2·n·n). */
  maxTotalFieldValues: 2_000_000,
  /** |v| of a custom field component; fields are normalised, this only keeps them finite. */
  maxFieldValue: 1e6,

  /** Length of one texture's data URL, in characters (16 MiB). */
  maxImageChars: 16 * 1024 * 1024,
  /** All textures' data URLs together (64 MiB). */
  maxTotalImageChars: 64 * 1024 * 1024,
  /** Ids, names, colours, particle references. */
  maxStringChars: 1_000,

  /** |x| and |y| of every coordinate, px. */
  maxCoordinate: 1e6,
  /** Stroke width, px (> 0). */
  maxStrokeWidth: 1_000,
  /** Brush emission interval, frames (≥ 1). */
  minBrushInterval: 1,
  maxBrushInterval: 100_000,
  /** Brush particle speed, px per frame (> 0). */
  maxBrushSpeed: 1_000,
  /** Brush particle size (radius), px (> 0). */
  maxBrushSize: 4_096,
  /** |strength| of a brush (negative pushes the other way). */
  maxBrushStrength: 1_000,
  /** Stretch iterations per step, an integer. */
  maxStretch: 100,
  /** Motion-script frame numbers (≥ 0, non-decreasing) and time scale (> 0). */
  maxMotionFrame: 1e7,
  maxMotionSpeed: 1_000,
  /** Texture placement width and height, px (> 0). */
  maxTextureSize: 1e6,
  /**
   * Decoded size of a texture image, read from its header before anything decodes
   * it: a 1 MB PNG can hold 30000×30000 pixels (3.6 GB decoded). Per image 4096×4096
   * (64 MiB as RGBA), at most 16384 on a side (what canvases take), and all the
   * scene's distinct images together 64 Mpx (256 MiB).
   */
  maxImagePixels: 4096 * 4096,
  maxImageSide: 16_384,
  maxTotalImagePixels: 64 * 1024 * 1024,

  /**
   * The cost model's bounds (sceneCost.ts), from what a browser tab and a CLI run can
   * bear (issue 15 found accepted scenes of 65 M live particles, 4.9 GB and still
   * growing). Refused: a step estimated over `maxStepSeconds` as drawn, or over
   * `maxGrownStepSeconds` once every line of a layer with brushes or forces has grown
   * to its capacity (lines under a swirl do, within tens of frames), or a world over
   * `maxWorldBytes`. The estimates carry a margin of about 1.5× over this
   * project's machines, so the worst accepted scene of each kind steps in 0.1–1 s
   * here (scripts/cost-calibration.ts); the grown bound is a quarter higher, as few
   * scenes grow every line to its cap, and so that the bench's stress scene, whose
   * weak brushes hardly grow its lines, loads (bench/NOTES.md). Over the soft bounds,
   * a scene loads with a warning naming the layer and what makes it heavy.
   */
  maxStepSeconds: 1,
  maxGrownStepSeconds: 1.25,
  maxWorldBytes: 1024 * 1024 * 1024,
  softStepSeconds: 0.1,
  softGrownStepSeconds: 0.25,
  softWorldBytes: 256 * 1024 * 1024,

  /** Nesting depth of the values of unknown fields (kept and written back). */
  maxExtraDepth: 64,
  /**
   * Size of all unknown fields' values together, counted as characters of text
   * (a string counts its length, a number 8, any other value 4): 16 Mi.
   */
  maxExtraSize: 16 * 1024 * 1024,

  /** Errors reported; the rest are summed up in one last "…and N more". */
  maxErrors: 100,
} as const;
