import { defineConfig } from 'vite';

/**
 * The command line as one ES module for Node (lib/cli/bundled/main.js, which
 * bin/energy-brushes.mjs runs), with the render worker's entry beside it and each
 * command a chunk loaded on demand. One file instead of ~430 modules: `import
 * drawing.svg` starts in about 0.3 s instead of 0.45 s, most of the difference being
 * Node resolving, reading and compiling modules (zod alone is 95, 64 of them locales
 * the CLI never uses, which bundling drops).
 *
 * It sits three folders down from the package's root because
 * src/cli/commands/examples.ts finds examples/ at `../../../examples/` from itself.
 * Native addons and what loads lazily and large stay outside: @napi-rs/canvas and
 * webcodecs, mediabunny, and gifenc (CommonJS, whose Node interop src/export/gifenc.ts handles).
 */
export default defineConfig({
  publicDir: false,
  logLevel: 'warn',
  build: {
    ssr: true,
    outDir: 'lib/cli/bundled',
    emptyOutDir: true,
    target: 'node20',
    minify: false,
    // Not minified, so a --debug stack trace reads as it is; no source maps (half the
    // tarball they would be).
    sourcemap: false,
    rolldownOptions: {
      input: { main: 'src/cli/main.ts', renderWorker: 'src/cli/renderWorker.ts' },
      external: [/^node:/, /^@napi-rs\//, 'mediabunny', 'gifenc'],
      output: { format: 'es', entryFileNames: '[name].js', chunkFileNames: '[name]-[hash].js' },
    },
  },
  ssr: { noExternal: true },
});
