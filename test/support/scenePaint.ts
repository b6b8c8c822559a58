import type { ScenePaint } from '../../src/editor/live/paintScene.ts';

/** Paint settings for the live-scene tests: everything shown, at zoom 1. */
export const TEST_PAINT: ScenePaint = {
  view: { zoom: 1, x: 0, y: 0 },
  dpr: 1,
  showFill: true,
  showParticles: true,
  showField: false,
  showBrushes: true,
  showConstraints: true,
  constraintAlpha: 1,
  selectedBrush: null,
  selectedForce: null,
};
