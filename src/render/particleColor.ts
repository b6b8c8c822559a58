import type { ParticleKind } from '../core/index.ts';

/** Overlay colours of the built-in particle types; custom particles bring their own. */
export const PARTICLE_COLORS: Readonly<Record<Exclude<ParticleKind, 'custom'>, string>> = {
  wind: '#16a34a',
  swirl: '#ea580c',
  smoke: '#2563eb',
};

/** The colour an overlay uses for a particle or brush of this kind. */
export function particleColor(kind: ParticleKind, ownColor: string): string {
  return kind === 'custom' ? ownColor : PARTICLE_COLORS[kind];
}
