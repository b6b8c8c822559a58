import { defineConfig } from 'vite';

/**
 * The embeddable player as one standalone ES module:
 * `npx vite build -c vite.player.config.ts` → dist-player/energy-brushes-player.js
 * (core + renderer + the element; nothing of the editor). A page uses it with
 * `<script type="module" src="energy-brushes-player.js"></script>`. Vite's report
 * prints its gzipped size (README: target ≤ 60 kB).
 *
 * Not Vite's library mode: that keeps the whitespace of ES output; an app build of
 * one script entry minifies it fully.
 */
export default defineConfig({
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
