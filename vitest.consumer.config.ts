import { defineConfig } from 'vitest/config';

// The package as a user installs it (test/consumer/installed.test.ts): packed,
// installed into a fresh project, then used from there. One file, its steps in order.
export default defineConfig({
  test: {
    include: ['test/consumer/**/*.test.ts'],
    testTimeout: 180_000,
    hookTimeout: 240_000,
    fileParallelism: false,
  },
});
