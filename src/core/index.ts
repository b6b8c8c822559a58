/** The public face of the core: documents in, frames out. */
export * from './scene.ts';
export type * from './frame.ts';
export { loadScene, parseSceneText, saveScene, formatSceneError } from './loadScene.ts';
export type { SceneError, LoadResult } from './loadScene.ts';
export { compile, step, reset, frameOf } from './world.ts';
export type { World } from './world.ts';
