/**
 * Colour-change settings as the panels edit them: presets, stop edits and the CSS
 * gradient that previews a tint. Plain functions over immutable values.
 */
import type { Tint, TintStop } from '../../core/index.ts';

export interface TintPreset {
  name: string;
  hint: string;
  tint: Tint;
}

export const TINT_PRESETS: readonly TintPreset[] = [
  {
    name: 'Fire',
    hint: 'Yellow, then red, then dark smoke as the particles rise',
    tint: {
      stops: [
        { at: 0, color: '#ffd23f', opacity: 1 },
        { at: 0.45, color: '#e4572e', opacity: 1 },
        { at: 1, color: '#2b1d1a', opacity: 0.85 },
      ],
      amount: 0.25,
      recovery: 0.02,
    },
  },
  {
    name: 'Thin out',
    hint: 'The stroke keeps its colour and fades as the particles pass: smoke thinning',
    tint: {
      stops: [
        { at: 0, color: null, opacity: 1 },
        { at: 1, color: null, opacity: 0.1 },
      ],
      amount: 0.08,
      recovery: 0.01,
    },
  },
  {
    name: 'Glow',
    hint: 'A warm glow where the particles pass, back to its colour after',
    tint: {
      stops: [{ at: 0, color: '#fff1a8', opacity: 1 }],
      amount: 0.3,
      recovery: 0.06,
    },
  },
  {
    name: 'Frost',
    hint: 'Pale blue turning white along the brush',
    tint: {
      stops: [
        { at: 0, color: '#93c5fd', opacity: 1 },
        { at: 1, color: '#ffffff', opacity: 1 },
      ],
      amount: 0.15,
      recovery: 0.01,
    },
  },
];

/** The first preset: what switching colour change on starts from. */
export const DEFAULT_TINT: Tint = TINT_PRESETS[0].tint;

export function copyTint(t: Tint): Tint {
  return { ...t, stops: t.stops.map((s) => ({ ...s })) };
}

export function setStop(t: Tint, index: number, patch: Partial<TintStop>): Tint {
  return { ...t, stops: t.stops.map((s, i) => (i === index ? { ...s, ...patch } : s)) };
}

/** A stop in the middle of the widest gap (or after the last), its colour blended from its neighbours' side. */
export function addStop(t: Tint): Tint {
  const stops = t.stops;
  let at = 1;
  let after = stops.length - 1;
  let widest = stops.length > 0 ? 1 - stops[stops.length - 1].at : 1;
  if (stops.length > 0 && stops[0].at > widest) {
    widest = stops[0].at;
    at = stops[0].at / 2;
    after = -1;
  }
  for (let i = 0; i + 1 < stops.length; i++) {
    const gap = stops[i + 1].at - stops[i].at;
    if (gap > widest) {
      widest = gap;
      at = (stops[i].at + stops[i + 1].at) / 2;
      after = i;
    }
  }
  if (after === stops.length - 1 && stops.length > 0) at = Math.min(1, (stops[after].at + 1) / 2);
  const from = stops[Math.max(0, after)] ?? { at, color: '#ffffff', opacity: 1 };
  const stop: TintStop = { at: round(at), color: from.color, opacity: from.opacity };
  const next = [...stops];
  next.splice(after + 1, 0, stop);
  return { ...t, stops: next };
}

export function removeStop(t: Tint, index: number): Tint {
  if (t.stops.length <= 1) return t;
  return { ...t, stops: t.stops.filter((_, i) => i !== index) };
}

/** Moves a stop along the path, kept between its neighbours so the stops stay in order. */
export function moveStop(t: Tint, index: number, at: number): Tint {
  const lo = index > 0 ? t.stops[index - 1].at : 0;
  const hi = index + 1 < t.stops.length ? t.stops[index + 1].at : 1;
  return setStop(t, index, { at: round(Math.min(hi, Math.max(lo, at))) });
}

/**
 * A CSS gradient showing the tint over the path, for a stroke of colour `own`: a
 * stop without a colour shows `own`; opacity shows over the checkerboard behind.
 */
export function tintGradientCss(t: Tint, own = '#475569'): string {
  if (t.stops.length === 0) return own;
  const parts = t.stops.map((s) => {
    const c = s.color ?? own;
    const pct = Math.round(s.opacity * 100);
    return `color-mix(in srgb, ${c} ${pct}%, transparent) ${round(s.at * 100)}%`;
  });
  if (parts.length === 1) parts.push(parts[0].replace(/ [\d.]+%$/, ' 100%'));
  return `linear-gradient(to right, ${parts.join(', ')})`;
}

function round(v: number): number {
  return Math.round(v * 1000) / 1000;
}
