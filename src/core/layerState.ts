import type { Layer } from './scene.ts';
import type { StrokeState } from './strokeState.ts';
import type { BrushState } from './energyBrush.ts';
import type { FlowParticles } from './flowParticles.ts';
import type { ParticleGrid } from './particleGrid.ts';
import type { CompiledForce } from './staticForces.ts';
import type { Vec } from './fields.ts';

/** Runtime state of one layer: its strokes, brushes and live flow particles. */
export interface LayerState {
  doc: Layer;
  strokes: StrokeState[];
  brushes: BrushState[];
  particles: FlowParticles;
  grid: ParticleGrid;
  forces: CompiledForce[];
  /** The motion-script offset of the current frame. */
  offset: Vec;
}
