import type { Layer } from './scene.ts';

/** The settings a material stands for: a layer's stretch, rigidity, elastic pull and flutter. */
export interface MaterialSettings {
  stretch: number;
  rigidity: number;
  elasticity: number;
  flutter: number;
}

export type MaterialName = 'cloth' | 'strand' | 'smoke' | 'water' | 'fire';

/**
 * Recipes for a layer's material, so that a new user makes a waving flag without
 * knowing which numbers do it. Each sets the four motion settings of the layer
 * in one edit and is remembered on the layer (`material`); the values stay editable.
 * - Cloth: many stretch iterations keep the mesh's edges (and so its area) and a light
 *   rigidity its form, while the free edge and sides ripple. (Rigidity pulls a mesh
 *   toward its drawn form, as its anchors place it, by this much every frame: 0.3
 *   already stills a flag.) Flutter tilts the particles' pushes from side to side,
 *   so that a wind along the cloth makes it wave instead of only stretching it.
 * - Strand (hair, rope): lines that keep their length and swing back.
 * - Smoke: little stretch, so it thins and curls; a weak pull.
 * - Water: keeps its length loosely; springs back into the stream.
 * - Fire: short-lived tongues that snap back to the flame's base shape.
 */
export const MATERIALS: Record<MaterialName, { label: string } & MaterialSettings> = {
  cloth: { label: 'Cloth', stretch: 14, rigidity: 0.1, elasticity: 0.005, flutter: 0.8 },
  strand: { label: 'Strand', stretch: 20, rigidity: 0, elasticity: 0.02, flutter: 0 },
  smoke: { label: 'Smoke', stretch: 2, rigidity: 0, elasticity: 0.01, flutter: 0 },
  water: { label: 'Water', stretch: 4, rigidity: 0, elasticity: 0.02, flutter: 0 },
  fire: { label: 'Fire', stretch: 3, rigidity: 0, elasticity: 0.04, flutter: 0 },
};

export const MATERIAL_NAMES = Object.keys(MATERIALS) as MaterialName[];

/** Materials whose filled strokes are fluid: outlines that flow and are resampled, not meshes. */
const FLUID: readonly string[] = ['smoke', 'water', 'fire'];

/**
 * Whether a layer's filled strokes are meshes (cloth, a banner: they keep their form)
 * rather than fluid outlines (a flame, a puff: they flow). Textured strokes are always
 * meshes, so that the picture stays pinned to them.
 */
export function meshesFills(layer: Pick<Layer, 'material'>): boolean {
  return !FLUID.includes(layer.material ?? 'custom');
}
