/**
 * Particle files: custom flow particles saved on their own, so a library of designs
 * (explosion, flicker, ripple) can be reused across scenes (paper: "once designed,
 * it could be reused later"). The format is the scene's `particles` array with a
 * head of its own:
 *
 *   { "format": "energy-brushes-particle", "version": 1,
 *     "particles": [ { "id": …, "name": …, "color": …, "resolution": n,
 *                      "keyframes": [ { "lifetime": …, "field": [2·n·n numbers] } ] } ] }
 *
 * Each particle is validated by the scene loader itself (the same schema, limits and
 * consistency checks, unknown fields kept), so a particle that loads from a particle
 * file also loads in a scene; errors carry the JSON path within the particle file,
 * such as `particles[0].keyframes[1].lifetime`. Nothing throws, whatever the input.
 * Unknown fields of the file's head are not kept: the head is only an envelope.
 */
import { describeJsonError } from './jsonSyntaxError.ts';
import { SCENE_FORMAT, SCENE_VERSION, type CustomParticle, type Scene } from '../format/scene.ts';
import { describeValue, type SceneError } from '../format/sceneError.ts';
import { isPlainObject } from './preflightScene.ts';
import { loadScene, saveScene } from './loadScene.ts';

export const PARTICLE_FILE_FORMAT = 'energy-brushes-particle';
export const PARTICLE_FILE_VERSION = 1;

export type ParticleLoadResult =
  | { ok: true; particles: CustomParticle[]; warnings: SceneError[] }
  | { ok: false; errors: SceneError[] };

/** Validate an unknown value as a particle file; never throws. */
export function loadParticleFile(input: unknown): ParticleLoadResult {
  try {
    return load(input);
  } catch (e) {
    // Only hostile JS objects get here (a getter or Proxy that throws); JSON cannot.
    return refuse('', `could not be read: ${e instanceof Error ? e.message : 'unknown error'}`);
  }
}

/** The text of a particle file → loadParticleFile; a syntax error is an error at path ''. */
export function parseParticleFileText(text: string): ParticleLoadResult {
  if (typeof text !== 'string')
    return refuse('', `expected the text of a file, not ${describeValue(text)}`);
  let value: unknown;
  try {
    value = JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
  } catch (e) {
    return refuse('', describeJsonError(text, e));
  }
  return loadParticleFile(value);
}

/** The particles as the text of a particle file, laid out as scene files are (a field on one line). */
export function saveParticleFile(particles: readonly CustomParticle[]): string {
  const file = { format: PARTICLE_FILE_FORMAT, version: PARTICLE_FILE_VERSION, particles };
  // saveScene only lays out JSON; the envelope is not a scene, but it is plain data.
  return saveScene(file as unknown as Scene);
}

function load(input: unknown): ParticleLoadResult {
  if (!isPlainObject(input))
    return refuse('', `a particle file must be a JSON object, not ${describeValue(input)}`);
  if (input.format !== PARTICLE_FILE_FORMAT) {
    const hint =
      input.format === SCENE_FORMAT
        ? 'this is a scene file; open it with Open instead'
        : `this is not an Energy Brushes particle file (it must say "format": "${PARTICLE_FILE_FORMAT}")`;
    return refuse('format', `${input.format === undefined ? 'is missing' : 'is wrong'}: ${hint}`);
  }
  const version = input.version;
  if (typeof version !== 'number' || !Number.isInteger(version))
    return refuse('version', `must be a whole number, not ${describeValue(version)}`);
  if (version > PARTICLE_FILE_VERSION)
    return refuse(
      'version',
      `made by a newer version of Energy Brushes (version ${version}); this one reads up to version ${PARTICLE_FILE_VERSION}`,
    );
  if (version < 1) return refuse('version', 'must be at least 1');
  const particles = input.particles;
  if (!Array.isArray(particles))
    return refuse('particles', `must be an array of particles, not ${describeValue(particles)}`);
  if (particles.length === 0) return refuse('particles', 'holds no particle');

  // The particles inside an empty scene: the scene loader's paths are then the file's own.
  const result = loadScene({
    format: SCENE_FORMAT,
    version: SCENE_VERSION,
    particles,
    layers: [],
  });
  if (!result.ok) return { ok: false, errors: result.errors };
  return { ok: true, particles: result.scene.particles, warnings: result.warnings };
}

function refuse(path: string, message: string): ParticleLoadResult {
  return { ok: false, errors: [{ path, message }] };
}
