/** The renderer: one `draw` for the editor, the player and the command line. */
export { draw, DEFAULT_DRAW_OPTIONS } from './draw.ts';
export type { DrawOptions } from './draw.ts';
export type { Canvas2D, DrawableImage, ImageLookup } from './Canvas2D.ts';
export { PARTICLE_COLORS, particleColor } from './particleColor.ts';
export { ANCHOR_COLOR, RIGID_COLOR } from './drawConstraints.ts';
export { FORCE_COLORS, forceHandle } from './drawForces.ts';
