import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';

// Two pages, one static site: the editor (index.html → src/editor/main.tsx) and the
// player (player.html → src/player/main.ts). `vite build` writes both to dist/,
// `vite preview` serves them. Both servers listen on 127.0.0.1 only.
export default defineConfig({
  plugins: [react()],
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    // Bundled examples become their own chunks (loaded when picked); some are large.
    chunkSizeWarningLimit: 2048,
    // Vite 8 bundles with Rolldown; every page is an entry of its own.
    rolldownOptions: {
      input: { main: 'index.html', player: 'player.html', demo: 'demo.html' },
    },
  },
});
