/**
 * The built-in flow particle kinds (paper, "Different Flow Particles"), one entry
 * each: what the rest of the program knows of a kind derives from this table (its
 * types, the loader's list, the schema's text, the editor's buttons, the colours).
 * The two influence kernels (influence.ts and wasm/influence.ts) branch on copies of
 * the field codes, folded into their loops; test/particleKinds.test.ts holds those
 * copies equal to the table. Render draws each kind's icon from its own table keyed
 * by kind (drawParticles.ts), so the core stays free of drawing.
 */
import { smokeField, swirlField, windField, type Vec } from '../math/fields.ts';

/** A normalized field f(x, y) on the unit disk, written to `out` (see fields.ts). */
export type NormalizedField = (x: number, y: number, out: Vec) => void;

/** One field a particle can carry. */
export interface KindField {
  /** Its code in FlowParticles.field and in the kernels' grid items (fits a byte). */
  readonly code: number;
  /** The field itself: the reference the kernels' inlined branches give the bits of. */
  readonly f: NormalizedField;
}

export interface ParticleKindEntry {
  readonly id: string;
  /** Its name in the editor: the brush type's button. */
  readonly label: string;
  /** Its overlay colour (the paper colour-codes the kinds). */
  readonly color: string;
  /** The field its particles carry; a kind with a sense of turning, anticlockwise. */
  readonly field: KindField;
  /** A kind with a sense of turning: the field of a brush set to turn clockwise. */
  readonly clockwise?: KindField;
}

export const PARTICLE_KINDS = [
  { id: 'wind', label: 'Wind', color: '#16a34a', field: { code: 0, f: windField } },
  {
    id: 'swirl',
    label: 'Swirl',
    color: '#ea580c',
    field: { code: 2, f: (x, y, out) => swirlField(x, y, false, out) },
    clockwise: { code: 1, f: (x, y, out) => swirlField(x, y, true, out) },
  },
  { id: 'smoke', label: 'Smoke', color: '#2563eb', field: { code: 3, f: smokeField } },
] as const satisfies readonly ParticleKindEntry[];

/** The field code of a custom particle: its key-frame's grid (fields.ts gridField). */
export const CUSTOM_FIELD_CODE = 4;

export type BuiltinParticle = (typeof PARTICLE_KINDS)[number]['id'];

/** What a frame's particle is: a built-in kind, or a custom particle. */
export type ParticleKind = BuiltinParticle | 'custom';

export const BUILTIN_PARTICLES: readonly BuiltinParticle[] = PARTICLE_KINDS.map((k) => k.id);

/** Colours of the built-in kinds; custom particles bring their own. */
export const PARTICLE_COLORS = Object.fromEntries(
  PARTICLE_KINDS.map((k) => [k.id, k.color]),
) as Readonly<Record<BuiltinParticle, string>>;

const BY_ID: ReadonlyMap<string, ParticleKindEntry> = new Map(PARTICLE_KINDS.map((k) => [k.id, k]));

/** The built-in kind of this id, or undefined (a custom particle's id, or none). */
export function particleKind(id: string): ParticleKindEntry | undefined {
  return BY_ID.get(id);
}

/** The field a built-in kind's brush emits, turning clockwise or not. */
export function kindField(kind: ParticleKindEntry, clockwise: boolean): KindField {
  return (clockwise && kind.clockwise) || kind.field;
}
