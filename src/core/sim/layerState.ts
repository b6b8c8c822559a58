import type { Layer } from '../format/scene.ts';
import type { StrokeState } from '../strokes/strokeState.ts';
import type { BrushState } from '../particles/energyBrush.ts';
import type { FlowParticles } from '../particles/flowParticles.ts';
import type { ParticleGrid } from '../particles/particleGrid.ts';
import type { CompiledForce } from './staticForces.ts';
import type { Vec } from '../math/fields.ts';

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
