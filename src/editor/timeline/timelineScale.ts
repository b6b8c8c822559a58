/**
 * The timeline's geometry: which frames the strip spans, and where a frame sits on
 * it. Pure, so that the strip, its tests and the browser tests share one mapping.
 */

/** The strip spans at least this long. */
export const MIN_SPAN_SECONDS = 10;

/**
 * Frames the strip spans, 0 … span: at least MIN_SPAN_SECONDS, doubled until `needed`
 * (the current frame, the export range's end) fits. Doubling rather than fitting
 * exactly keeps the scale still while playing on: it changes once in a long while.
 */
export function timelineSpan(fps: number, needed: number): number {
  let span = Math.max(1, Math.round(MIN_SPAN_SECONDS * (fps > 0 ? fps : 60)));
  const want = Number.isFinite(needed) ? Math.max(0, needed) : 0;
  while (span < want) span *= 2;
  return span;
}

/** The x of `frame` on a strip `width` px wide spanning 0 … `span` (clamped to the strip). */
export function frameToX(frame: number, span: number, width: number): number {
  if (!(span > 0) || !(width > 0)) return 0;
  const f = Math.min(span, Math.max(0, Number.isFinite(frame) ? frame : 0));
  return (f / span) * width;
}

/** The frame nearest to `x` on the strip: a whole frame in 0 … span. */
export function xToFrame(x: number, span: number, width: number): number {
  if (!(span > 0) || !(width > 0) || !Number.isFinite(x)) return 0;
  return Math.min(span, Math.max(0, Math.round((x / width) * span)));
}

/** Steps between labelled ticks, in seconds: the first that leaves `minGap` px between labels. */
const TICK_SECONDS = [0.1, 0.25, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600];

export interface Tick {
  frame: number;
  /** Seconds, for the label; null for a minor tick. */
  seconds: number | null;
}

/** Labelled ticks every whole step of seconds, and a minor tick between two of them. */
export function timelineTicks(span: number, fps: number, width: number, minGap = 56): Tick[] {
  if (!(span > 0) || !(width > 0) || !(fps > 0)) return [];
  const pxPerSecond = (width / span) * fps;
  const stepSeconds =
    TICK_SECONDS.find((s) => s * pxPerSecond >= minGap) ?? TICK_SECONDS[TICK_SECONDS.length - 1];
  const ticks: Tick[] = [];
  const seconds = span / fps;
  for (let i = 0; i * stepSeconds <= seconds + 1e-9; i++) {
    const s = i * stepSeconds;
    ticks.push({ frame: s * fps, seconds: Math.round(s * 100) / 100 });
    const half = (s + stepSeconds / 2) * fps;
    if (half < span) ticks.push({ frame: half, seconds: null });
  }
  return ticks;
}

/** "2.50 s" for a frame at `fps`. */
export function formatTime(frame: number, fps: number): string {
  return `${(fps > 0 ? frame / fps : 0).toFixed(2)} s`;
}
