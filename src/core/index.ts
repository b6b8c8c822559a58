/** The public face of the core: documents in, frames out. */
export * from './scene.ts';
export type * from './frame.ts';
export {
  loadScene,
  parseSceneText,
  saveScene,
  formatSceneError,
  SCENE_LIMITS,
} from './loadScene.ts';
export type { SceneError, LoadResult } from './loadScene.ts';
export {
  defaultStroke,
  defaultBrush,
  defaultLayer,
  defaultParticle,
  defaultForce,
  emptyScene,
  DEFAULT_ELASTICITY,
} from './sceneDefaults.ts';
export { MIGRATIONS, migrateScene } from './migrations.ts';
export type { Migration } from './migrations.ts';
export { sceneJsonSchema } from './sceneJsonSchema.ts';
export { isCssColor } from './isCssColor.ts';
export { printable } from './printable.ts';
export { readImageHeader } from './imageHeader.ts';
export type { ImageHeaderResult, ImageKind } from './imageHeader.ts';
export { checkTextureImage } from './checkSceneConsistency.ts';
export { findJsonSyntaxError, looksLikeUtf16 } from './jsonSyntaxError.ts';
export type { JsonSyntaxError } from './jsonSyntaxError.ts';
export { parseHexColor, HEX_COLOR } from './parseColor.ts';
export type { Rgba } from './parseColor.ts';
export { TINT_STRIDE } from './tint.ts';
export { compile, step, reset, frameOf, sampleCount, particleCount, STAGES } from './world.ts';
export { patchWorld } from './patchWorld.ts';
export { cloneWorld } from './cloneWorld.ts';
export type { World, Stage } from './world.ts';
export { projectDivergenceFree, gridDivergence, divergenceNorm } from './projectDivergenceFree.ts';
export { GUST_CYCLE_SECONDS } from './energyBrush.ts';
export { PARTICLE_KINDS, PARTICLE_COLORS, particleKind } from './particleKinds.ts';
export type { ParticleKindEntry } from './particleKinds.ts';
export { SAMPLE_SPACING } from './sampleStroke.ts';
export { TIME_STEP } from './influence.ts';
export { compileForces, addForceVelocity } from './staticForces.ts';
export type { CompiledForce } from './staticForces.ts';
export {
  loadParticleFile,
  parseParticleFileText,
  saveParticleFile,
  PARTICLE_FILE_FORMAT,
  PARTICLE_FILE_VERSION,
} from './particleFile.ts';
export type { ParticleLoadResult } from './particleFile.ts';
export { PARTICLE_PRESETS, presetSketch, presetParticle, roundField } from './particlePresets.ts';
export type { ParticlePreset } from './particlePresets.ts';
export { depositSegment, eraseSegment, depositStroke } from './sketchField.ts';
export { motionOffset } from './motion.ts';
export { MATERIALS, MATERIAL_NAMES, meshesFills } from './materials.ts';
export type { MaterialName, MaterialSettings } from './materials.ts';
