import { readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';

/**
 * zod's JSON Schema generation (about 16 kB minified), which every zod schema holds
 * a reference to but the player never calls (the scene's JSON Schema is made by
 * `npm run schema`): in the player's build its modules are stand-ins that say so
 * if they are ever called.
 */
function withoutZodJsonSchema(): Plugin {
  const FILES = ['to-json-schema.js', 'json-schema-processors.js', 'json-schema-generator.js'];
  const PREFIX = '\0zod-json-schema-stub:';
  const NONE =
    'const none = () => { throw new Error("JSON Schema generation is not in the player"); };';
  return {
    name: 'without-zod-json-schema',
    enforce: 'pre',
    async resolveId(source, importer) {
      const file = source.split('/').pop() ?? '';
      if (!importer?.includes('/zod/') || !FILES.includes(file)) return null;
      const real = await this.resolve(source, importer, { skipSelf: true });
      return real ? PREFIX + real.id : null;
    },
    load(id) {
      if (!id.startsWith(PREFIX)) return null;
      // The same names as the real module, each a stand-in that throws if called.
      const text = readFileSync(id.slice(PREFIX.length), 'utf8');
      const names = new Set<string>();
      for (const m of text.matchAll(/export (?:const|function|class) (\w+)/g)) names.add(m[1]);
      for (const m of text.matchAll(/export \{([^}]*)\}/g)) {
        for (const part of m[1].split(',')) {
          const name = part
            .trim()
            .split(/\s+as\s+/)
            .pop();
          if (name) names.add(name);
        }
      }
      const lines = [...names].map((n) =>
        n === 'JSONSchemaGenerator' ? `export class ${n} {}` : `export const ${n} = () => none;`,
      );
      return [NONE, ...lines].join('\n');
    },
  };
}

export default defineConfig({
  plugins: [withoutZodJsonSchema()],
  publicDir: false,
  build: {
    outDir: 'dist-player',
    emptyOutDir: true,
    target: 'es2022',
    modulePreload: false,
    rolldownOptions: {
      input: { 'energy-brushes-player': 'src/player-element/index.ts' },
      // The entry's exports are the module's (the element class, TAG_NAME).
      preserveEntrySignatures: 'exports-only',
      output: { format: 'es', entryFileNames: '[name].js', codeSplitting: false },
    },
  },
});
