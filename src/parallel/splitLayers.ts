import type { Scene } from '../core/index.ts';
import { sceneCost } from '../core/load/sceneCost.ts';

/**
 * The scene's layers in two groups of about equal estimated step time (core's
 * sceneCost of each layer alone), heaviest first into the lighter group; each
 * group keeps the layers' order. Layers are independent within a step (particles
 * never reach another layer), so the groups can step on two threads.
 */
export function splitLayers(scene: Scene): [number[], number[]] {
  const cost = scene.layers.map((layer, i) => ({
    i,
    seconds: layer.running ? sceneCost({ ...scene, layers: [layer] }).worstSeconds : 0,
  }));
  const groups: [number[], number[]] = [[], []];
  const load = [0, 0];
  for (const { i, seconds } of [...cost].sort((a, b) => b.seconds - a.seconds || a.i - b.i)) {
    const g = load[0] <= load[1] ? 0 : 1;
    groups[g].push(i);
    load[g] += seconds;
  }
  for (const g of groups) g.sort((a, b) => a - b);
  return groups;
}

/** The scene with only the given layers (a world compiled from it steps just those). */
export function withLayers(scene: Scene, layers: readonly number[]): Scene {
  return { ...scene, layers: layers.map((i) => scene.layers[i]) };
}
