// SKELETON: the core author (lead) is filling this in; signatures are the contract.
import type { Scene } from './scene.ts';
import type { Frame } from './frame.ts';

/** Runtime state compiled from a scene: typed arrays of samples, live particles, RNG state. */
export interface World {
  scene: Scene;
  frame: number;
}

/** Build the world for a validated scene (the document's initial shapes, frame 0). */
export function compile(scene: Scene): World {
  return { scene, frame: 0 };
}

/** Advance one frame (DESIGN §3). */
export function step(world: World): void {
  world.frame++;
}

/** The recovery tool: back to the document's initial shapes. */
export function reset(world: World): void {
  world.frame = 0;
}

/** A read-only view of the world for renderers. */
export function frameOf(world: World): Frame {
  const s = world.scene;
  return {
    frame: world.frame,
    width: s.width,
    height: s.height,
    background: s.background,
    layers: [],
    velocityAt: (_l, _x, _y, out) => {
      out.x = 0;
      out.y = 0;
    },
  };
}
