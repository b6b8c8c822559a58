import type { Layer } from './scene.ts';

/** The constraint settings a material stands for: a layer's stretch, rigidity and elastic pull. */
export interface MaterialSettings {
  stretch: number;
  rigidity: number;
  elasticity: number;
}

export type MaterialName = 'cloth' | 'strand' | 'smoke' | 'water' | 'fire';

/**
 * Recipes for a layer's material, so that a new user makes a waving flag without
 * knowing which numbers do it. Each sets the three constraint settings of the layer
 * in one edit; the values stay editable (a layer whose values match no recipe is
 * "Custom").
 * - Cloth: many stretch iterations keep the mesh's edges (and so its area) and a
 *   moderate rigidity keeps its form, while the free edge and sides ripple.
 * - Strand (hair, rope): lines that keep their length and swing back.
 * - Smoke: little stretch, so it thins and curls; a weak pull.
 * - Water: keeps its length loosely; springs back into the stream.
 * - Fire: short-lived tongues that snap back to the flame's base shape.
 */
export const MATERIALS: Record<MaterialName, { label: string } & MaterialSettings> = {
  cloth: { label: 'Cloth', stretch: 12, rigidity: 0.3, elasticity: 0.03 },
  strand: { label: 'Strand', stretch: 20, rigidity: 0, elasticity: 0.02 },
  smoke: { label: 'Smoke', stretch: 2, rigidity: 0, elasticity: 0.01 },
  water: { label: 'Water', stretch: 4, rigidity: 0, elasticity: 0.02 },
  fire: { label: 'Fire', stretch: 3, rigidity: 0, elasticity: 0.04 },
};

export const MATERIAL_NAMES = Object.keys(MATERIALS) as MaterialName[];

/** The material whose recipe a layer's settings match, or null (custom). */
export function materialOf(
  layer: Pick<Layer, 'stretch' | 'rigidity' | 'elasticity'>,
): MaterialName | null {
  for (const name of MATERIAL_NAMES) {
    const m = MATERIALS[name];
    if (
      m.stretch === layer.stretch &&
      m.rigidity === layer.rigidity &&
      m.elasticity === (layer.elasticity ?? 0)
    )
      return name;
  }
  return null;
}
