/**
 * The settings a new energy brush starts with, edited in the Energy brush toolbar
 * while no brush is selected. Not part of the document (nothing is drawn yet), so
 * they live in a store of their own; the canvas's brush tool reads them when it
 * creates a brush (`newBrush(id, particle, path, newBrushSettings())`).
 */
import { createStore } from 'zustand/vanilla';
import { defaultBrush, type EnergyBrush } from '../../core/index.ts';

export type BrushSettings = Pick<
  EnergyBrush,
  'interval' | 'speed' | 'size' | 'strength' | 'clockwise' | 'randomness' | 'gust' | 'fade' | 'tint'
>;

/**
 * A new brush starts gentler than the format's default strength (1): at size 60 a
 * strength of 1 moves a sample up to 12 px a frame, which throws a freshly drawn
 * stroke off the canvas; 0.3 bends it visibly and keeps it in view, as the examples do.
 */
const NEW_BRUSH_STRENGTH = 0.3;

/**
 * A new brush is wider than the format's default size (60): a wind of size 60 along
 * a 180 px flag pushed only its middle band, and the flag drawn as the README says
 * (its pole side anchored with the brush, so a little of its top and bottom edges
 * too) waved with a fly swing of 11 % of its length; at 80 it swings 22 %.
 */
const NEW_BRUSH_SIZE = 80;

/**
 * A new brush's strength swells and ebbs by half over a few seconds (the file's
 * default is a steady 0): a steady push settles a flag, hair or a stream into one
 * pose, while gusts keep swinging them, as wind does.
 */
const NEW_BRUSH_GUST = 0.5;

function initialSettings(): BrushSettings {
  const { interval, speed, clockwise, randomness, fade, tint } = defaultBrush('', []);
  return {
    interval,
    speed,
    size: NEW_BRUSH_SIZE,
    strength: NEW_BRUSH_STRENGTH,
    clockwise,
    randomness,
    gust: NEW_BRUSH_GUST,
    fade,
    tint,
  };
}

/** Replaced immutably (never mutated), so a brush made from it shares nothing it could change. */
export const brushDefaults = createStore<BrushSettings>()(() => initialSettings());

/** A deep copy of the current settings, for a brush that is about to be created. */
export function newBrushSettings(): BrushSettings {
  return structuredClone(brushDefaults.getState());
}
