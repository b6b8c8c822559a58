/** The public face of the core: documents in, frames out. */
export * from './format/scene.ts';
export type * from './sim/frame.ts';
export {
  loadScene,
  parseSceneText,
  saveScene,
  formatSceneError,
  SCENE_LIMITS,
} from './load/loadScene.ts';
export type { SceneError, LoadResult } from './load/loadScene.ts';
export {
  defaultStroke,
  defaultBrush,
  defaultLayer,
  defaultParticle,
  defaultForce,
  emptyScene,
  DEFAULT_ELASTICITY,
} from './format/sceneDefaults.ts';
export { MIGRATIONS, migrateScene } from './format/migrations.ts';
export type { Migration } from './format/migrations.ts';
export { sceneJsonSchema } from './format/sceneJsonSchema.ts';
export { isCssColor } from './format/isCssColor.ts';
export { printable } from './format/printable.ts';
export { readImageHeader } from './load/imageHeader.ts';
export type { ImageHeaderResult, ImageKind } from './load/imageHeader.ts';
export { checkTextureImage } from './load/checkSceneConsistency.ts';
export { findJsonSyntaxError, looksLikeUtf16 } from './load/jsonSyntaxError.ts';
export type { JsonSyntaxError } from './load/jsonSyntaxError.ts';
export { parseHexColor, HEX_COLOR } from './math/parseColor.ts';
export type { Rgba } from './math/parseColor.ts';
export { TINT_STRIDE } from './strokes/sampleTint.ts';
export { compile, step, reset, frameOf, sampleCount, particleCount, STAGES } from './sim/world.ts';
export { patchWorld } from './sim/patchWorld.ts';
export { cloneWorld } from './sim/cloneWorld.ts';
export type { World, Stage } from './sim/world.ts';
export {
  projectDivergenceFree,
  gridDivergence,
  divergenceNorm,
} from './math/projectDivergenceFree.ts';
export { GUST_CYCLE_SECONDS } from './particles/energyBrush.ts';
export { PARTICLE_KINDS, PARTICLE_COLORS, particleKind } from './format/particleKinds.ts';
export type { ParticleKindEntry } from './format/particleKinds.ts';
export { SAMPLE_SPACING } from './strokes/sampleStroke.ts';
export { TIME_STEP } from './particles/influence.ts';
export { compileForces, addForceVelocity } from './sim/staticForces.ts';
export type { CompiledForce } from './sim/staticForces.ts';
export {
  loadParticleFile,
  parseParticleFileText,
  saveParticleFile,
  PARTICLE_FILE_FORMAT,
  PARTICLE_FILE_VERSION,
} from './load/particleFile.ts';
export type { ParticleLoadResult } from './load/particleFile.ts';
export {
  PARTICLE_PRESETS,
  presetSketch,
  presetParticle,
  roundField,
} from './particles/particlePresets.ts';
export type { ParticlePreset } from './particles/particlePresets.ts';
export { depositSegment, eraseSegment, depositStroke } from './particles/sketchField.ts';
export { motionOffset } from './sim/motion.ts';
export { MATERIALS, MATERIAL_NAMES, meshesFills } from './format/materials.ts';
export type { MaterialName, MaterialSettings } from './format/materials.ts';
