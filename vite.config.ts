import { defineConfig } from 'vite';

// The page (index.html → src/player/main.ts) is a static site: `vite build` writes
// it to dist/, `vite preview` serves it. Both servers listen on 127.0.0.1 only.
export default defineConfig({
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    // Bundled examples become their own chunks (loaded when picked); some are large.
    chunkSizeWarningLimit: 2048,
    // Bundler options, if ever needed, go under `rolldownOptions` (Vite 8 bundles with Rolldown).
  },
});
