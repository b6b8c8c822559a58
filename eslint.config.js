import js from '@eslint/js';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  {
    ignores: ['node_modules', 'dist', 'dist-*', 'out', 'test-results', 'playwright-report', '.tmp'],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    rules: {
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_' },
      ],
    },
  },
  {
    files: ['**/*.{js,mjs}'],
    languageOptions: { globals: { process: 'readonly', console: 'readonly', URL: 'readonly' } },
  },
  {
    // The core is pure: no DOM, no Node, nothing of the app's other layers.
    files: ['src/core/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['../*', '!./*'], message: 'src/core may import only from src/core.' },
            {
              group: ['node:*', 'fs', 'path', 'os', 'child_process'],
              message: 'src/core may not use Node APIs.',
            },
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        'window',
        'document',
        'process',
        'performance',
        'Date',
        'Math.random',
      ],
    },
  },
  {
    // The player is a leaf: what the editor shares with it lives in src/playback.
    files: [
      'src/editor/**/*.{ts,tsx}',
      'src/playback/**/*.ts',
      'src/render/**/*.ts',
      'src/export/**/*.ts',
      'src/clip/**/*.ts',
    ],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['**/player/*'],
              message: 'src/player is a leaf; move what is shared to src/playback.',
            },
          ],
        },
      ],
    },
  },
  {
    // A clip runs the simulation; an encoder takes the frames it is given. Neither
    // knows the other, nor the apps that use both (the CLI and the editor).
    files: ['src/clip/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['**/export/*', '**/render/*', '**/editor/*', '**/cli/*', '**/player/*'],
              message: 'src/clip imports only src/core.',
            },
          ],
        },
      ],
    },
  },
  {
    files: ['src/export/**/*.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['**/clip/*', '**/editor/*', '**/cli/*', '**/player/*'],
              message:
                'src/export encodes the frames it is given: it imports only core and render.',
            },
          ],
        },
      ],
    },
  },
);
