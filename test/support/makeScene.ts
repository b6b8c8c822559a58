/**
 * Build complete scene documents in tests without going through the loader, so core
 * tests do not depend on it. Every field has the DESIGN §2 default.
 */
import {
  SCENE_VERSION,
  type EnergyBrush,
  type Layer,
  type Scene,
  type Stroke,
} from '../../src/core/format/scene.ts';

export function stroke(over: Partial<Stroke> & Pick<Stroke, 'points'>): Stroke {
  return {
    id: 's1',
    closed: false,
    fill: null,
    dynamic: true,
    color: '#1d4ed8',
    width: 3,
    opacity: 1,
    texture: null,
    anchors: [],
    rigid: [],
    ...over,
  };
}

export function brush(over: Partial<EnergyBrush> & Pick<EnergyBrush, 'path'>): EnergyBrush {
  return {
    id: 'b1',
    particle: 'wind',
    interval: 12,
    speed: 3,
    strength: 1,
    size: 60,
    clockwise: true,
    randomness: { interval: 0, speed: 0, strength: 0, size: 0 },
    fade: {},
    tint: null,
    ...over,
  };
}

export function layer(over: Partial<Layer> = {}): Layer {
  return {
    id: 'l1',
    name: 'Layer',
    visible: true,
    running: true,
    stretch: 4,
    rigidity: 0.6,
    motion: null,
    strokes: [],
    brushes: [],
    ...over,
  };
}

export function scene(over: Partial<Scene> = {}): Scene {
  return {
    format: 'energy-brushes-scene',
    version: SCENE_VERSION,
    width: 640,
    height: 480,
    background: '#ffffff',
    fps: 60,
    seed: 1,
    particles: [],
    layers: [],
    ...over,
  };
}

/** A horizontal line from (x0, y) to (x1, y) drawn with a point every `step` px. */
export function line(x0: number, x1: number, y: number, step = 10): [number, number][] {
  const pts: [number, number][] = [];
  for (let x = x0; x <= x1 + 1e-9; x += step) pts.push([x, y]);
  return pts;
}
