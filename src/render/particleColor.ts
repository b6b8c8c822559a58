import { PARTICLE_COLORS, type ParticleKind } from '../core/index.ts';

/** The core's overlay colours of the built-in kinds; custom particles bring their own. */
export { PARTICLE_COLORS };

/** The colour an overlay uses for a particle or brush of this kind. */
export function particleColor(kind: ParticleKind, ownColor: string): string {
  return kind === 'custom' ? ownColor : PARTICLE_COLORS[kind];
}
