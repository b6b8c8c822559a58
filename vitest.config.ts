import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['test/**/*.test.ts'],
    // The installed-package test packs, installs and builds: a suite of its own
    // (vitest.consumer.config.ts, a stage of scripts/test-all.sh).
    exclude: ['test/consumer/**', '**/node_modules/**'],
    testTimeout: 60_000,
  },
});
