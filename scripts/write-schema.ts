/**
 * Writes schema/scene.schema.json, the published JSON Schema of the scene format,
 * from the loader's zod schema. Run after changing src/core/format/sceneSchema.ts
 * (`npm run schema`); test/schema.test.ts fails while the two disagree.
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { sceneJsonSchema } from '../src/core/format/sceneJsonSchema.ts';

const out = fileURLToPath(new URL('../schema/scene.schema.json', import.meta.url));
writeFileSync(out, JSON.stringify(sceneJsonSchema(), null, 2) + '\n');
console.log(`wrote ${out}`);
