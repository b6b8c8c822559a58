/**
 * The scene format's JSON Schema, generated from the validator's zod schema. A module
 * of its own, so that code that only loads scenes (the player) does not carry zod's
 * JSON Schema converter.
 */
import { toJSONSchema, type ZodType } from 'zod';
import { SCENE_VERSION } from './scene.ts';
import { NUMBER_LISTS, SceneSchema } from './sceneSchema.ts';

/**
 * The published JSON Schema (draft 2020-12) of the input format. It allows additional
 * properties everywhere, since unknown fields are kept. Cross-object rules (unique ids,
 * particle references, field length 2·n·n, the sample budget) are beyond it.
 */
export function sceneJsonSchema(): Record<string, unknown> {
  const byList = new Map<unknown, ZodType>(NUMBER_LISTS.map((l) => [l.schema, l.reference]));
  // `.check()` clones the bare z.custom(); the clone is what the scene schema holds.
  const bare = new Set(NUMBER_LISTS.map((l) => l.schema._zod.parent));
  const body = toJSONSchema(SceneSchema, {
    target: 'draft-2020-12',
    io: 'input',
    unrepresentable: 'any',
    override: (ctx) => {
      const ref = byList.get(ctx.zodSchema);
      if (ref) {
        const { $schema: _drop, ...fragment } = toJSONSchema(ref, { io: 'input' });
        Object.assign(ctx.jsonSchema, fragment);
      } else if (ctx.zodSchema._zod.def.type === 'custom' && !bare.has(ctx.zodSchema)) {
        throw new Error('sceneJsonSchema: a custom schema without a JSON Schema');
      }
    },
  });
  const { $schema, ...rest } = body;
  return {
    $schema,
    title: `Energy Brushes scene, version ${SCENE_VERSION}`,
    description:
      'A scene file of Energy Brushes (docs/ARCHITECTURE.md §3 in its repository). ' +
      'Units: canvas pixels, y down; time in frames. ' +
      'Unknown fields are allowed and kept.',
    ...rest,
  };
}
