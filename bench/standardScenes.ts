/**
 * The three standard scenes kept in bench/scenes/, and the specs that made them
 * (bench/writeScenes.ts writes them; bench/run.ts loads the files and checks that the
 * specs still give the same bytes).
 */
import type { BenchSceneSpec } from './makeBenchScene.ts';

export interface StandardScene {
  name: string;
  file: string;
  spec: BenchSceneSpec;
  /** The median step must take at most this, single core (from the issue). */
  targetMs: number;
  /** Timed steps in a full run and with --quick (half bare, half probed for the stages). */
  steps: number;
  quickSteps: number;
}

export const STANDARD_SCENES: readonly StandardScene[] = [
  {
    name: 'paper-size',
    file: 'paper.json',
    spec: { samples: 2_000, particles: 50, layers: 2, seed: 1 },
    targetMs: 0.25,
    steps: 400,
    quickSteps: 40,
  },
  {
    name: 'medium',
    file: 'medium.json',
    spec: { samples: 20_000, particles: 300, layers: 4, seed: 2 },
    targetMs: 1.5,
    steps: 200,
    quickSteps: 20,
  },
  {
    name: 'stress',
    file: 'stress.json',
    spec: { samples: 100_000, particles: 2_000, layers: 6, seed: 3 },
    targetMs: 4,
    steps: 60,
    quickSteps: 6,
  },
];
