import type {
  CustomParticle,
  EnergyBrush,
  ForceKind,
  Layer,
  Point,
  Scene,
  StaticForce,
  Stroke,
} from './scene.ts';
import { SCENE_FORMAT, SCENE_VERSION } from './scene.ts';

/*
 * New objects for the editor, with the same defaults the loader fills in for missing
 * fields (a test holds the two together). Each call returns fresh arrays and objects.
 */

/** A stroke with default style: black, 3 px, dynamic, open, unfilled, unconstrained. */
export function defaultStroke(id: string, points: Point[]): Stroke {
  return {
    id,
    points,
    closed: false,
    fill: null,
    dynamic: true,
    color: '#000000',
    width: 3,
    opacity: 1,
    texture: null,
    anchors: [],
    rigid: [],
    rigidBody: false,
  };
}

/** An energy brush emitting every 12 frames at 3 px/frame, size 60, no randomness or fade. */
export function defaultBrush(
  id: string,
  path: [number, number][],
  particle: string = 'wind',
): EnergyBrush {
  return {
    id,
    particle,
    path,
    interval: 12,
    speed: 3,
    strength: 1,
    size: 60,
    clockwise: true,
    randomness: { interval: 0, speed: 0, strength: 0, size: 0 },
    gust: 0,
    fade: {},
    tint: null,
  };
}

/** A static force of strength 10 (1 px a step at full effect), reach 80 px; gravity pulls down. */
export function defaultForce(
  id: string,
  kind: ForceKind,
  path: [number, number][] = [],
): StaticForce {
  return { id, kind, strength: 10, direction: [0, 1], path, size: 80 };
}

/**
 * The elastic pull a layer gets unless it says otherwise: enough that a stroke pushed
 * out of a brush's path swings back into the next particle's (so a scene that emits
 * periodically keeps moving in a repeating pattern), small beside a particle's push.
 */
export const DEFAULT_ELASTICITY = 0.02;

/**
 * An empty, visible, running layer: 4 stretch iterations, rigidity 0.97 (strength
 * 0.62: version 1's default 0.6 on the even scale), the default elastic pull, no motion.
 */
export function defaultLayer(id: string, name: string): Layer {
  return {
    id,
    name,
    visible: true,
    running: true,
    stretch: 4,
    rigidity: 0.97,
    elasticity: DEFAULT_ELASTICITY,
    flutter: 0,
    swing: 0,
    fold: 0,
    material: 'custom',
    motion: null,
    strokes: [],
    brushes: [],
    forces: [],
  };
}

/** A custom particle of one keyframe whose field is still zero, to be sketched. */
export function defaultParticle(id: string, resolution = 32): CustomParticle {
  return {
    id,
    name: id,
    color: '#000000',
    resolution,
    keyframes: [{ lifetime: 1, field: new Array<number>(2 * resolution * resolution).fill(0) }],
    tint: null,
  };
}

/** A 1280×720 white scene at 60 fps, seed 1, with no layers. */
export function emptyScene(): Scene {
  return {
    format: SCENE_FORMAT,
    version: SCENE_VERSION,
    width: 1280,
    height: 720,
    background: '#ffffff',
    fps: 60,
    seed: 1,
    particles: [],
    layers: [],
  };
}
