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
  'interval' | 'speed' | 'size' | 'strength' | 'clockwise' | 'randomness' | 'fade'
>;

function initialSettings(): BrushSettings {
  const { interval, speed, size, strength, clockwise, randomness, fade } = defaultBrush('', []);
  return { interval, speed, size, strength, clockwise, randomness, fade };
}

/** Replaced immutably (never mutated), so a brush made from it shares nothing it could change. */
export const brushDefaults = createStore<BrushSettings>()(() => initialSettings());

/** A deep copy of the current settings, for a brush that is about to be created. */
export function newBrushSettings(): BrushSettings {
  return structuredClone(brushDefaults.getState());
}
