import type { Layer } from './scene.ts';

/** The settings a material stands for: a layer's stretch, rigidity, elastic pull, flutter, swing and fold. */
export interface MaterialSettings {
  stretch: number;
  rigidity: number;
  elasticity: number;
  flutter: number;
  swing: number;
  fold: number;
}

export type MaterialName = 'cloth' | 'strand' | 'smoke' | 'water' | 'fire';

/**
 * Recipes for a layer's material, so that a new user makes a waving flag without
 * knowing which numbers do it. Each sets the layer's motion settings in one edit and
 * is remembered on the layer (`material`); the values stay editable. Every recipe
 * swings (inertia.ts): pushed strokes carry their motion past their rest and back,
 * and the new brushes' gusts (the Energy toolbar) keep pushing them anew, so the
 * motion does not settle into one pose.
 * - Cloth: fold (strokeMesh.ts) lets the mesh fold and ripple like cloth while each
 *   triangle keeps its area and tethers keep its length; so few stretch sweeps that
 *   its parts move on their own, and waves run from the pole to the fly. No rigidity:
 *   on a mesh with nothing painted it pulls the whole cloth toward its drawn form.
 *   Flutter tilts the particles' pushes from side to side, so a wind along the cloth
 *   makes it wave instead of only stretching it.
 * - Strand (hair, rope): lines that keep their length and swing back.
 * - Smoke: little stretch, so it thins and curls; a weak pull; flutter sways the column.
 * - Water: keeps its length loosely; springs back into the stream; flutter sends
 *   ripples down it.
 * - Fire: tongues that flicker (flutter) and snap back to the flame's base shape.
 */
export const MATERIALS: Record<MaterialName, { label: string } & MaterialSettings> = {
  cloth: {
    label: 'Cloth',
    stretch: 12,
    rigidity: 0,
    elasticity: 0.005,
    flutter: 0.7,
    swing: 0.8,
    fold: 0.9,
  },
  strand: {
    label: 'Strand',
    stretch: 20,
    rigidity: 0,
    elasticity: 0.02,
    flutter: 0,
    swing: 0.8,
    fold: 0,
  },
  smoke: {
    label: 'Smoke',
    stretch: 2,
    rigidity: 0,
    elasticity: 0.01,
    flutter: 0.5,
    swing: 0.6,
    fold: 0,
  },
  water: {
    label: 'Water',
    stretch: 4,
    rigidity: 0,
    elasticity: 0.02,
    flutter: 0.3,
    swing: 0.5,
    fold: 0,
  },
  fire: {
    label: 'Fire',
    stretch: 3,
    rigidity: 0,
    elasticity: 0.04,
    flutter: 0.6,
    swing: 0.6,
    fold: 0,
  },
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
