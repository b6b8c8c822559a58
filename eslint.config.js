import js from '@eslint/js';
import { createNodeResolver, importX } from 'eslint-plugin-import-x';
import reactHooks from 'eslint-plugin-react-hooks';
import tseslint from 'typescript-eslint';

/**
 * The layers (docs/ARCHITECTURE.md §1): what each area of src/ may import. An import
 * of any other area is a lint error, so the arrows between areas only run one way.
 */
const LAYERS = {
  core: [],
  render: ['core'],
  playback: ['core'],
  import: ['core'],
  parallel: ['core'],
  clip: ['core'],
  export: ['core', 'render'],
  player: ['core', 'render', 'playback'],
  'player-element': ['core', 'render', 'playback', 'player'],
  cli: ['core', 'render', 'clip', 'export', 'import', 'parallel'],
  editor: ['core', 'render', 'clip', 'export', 'import', 'playback'],
  // The package's entry points (package.json "exports"): the engine and the node parts.
  package: ['core', 'render', 'clip', 'export', 'import'],
  types: [],
};

const layerZones = Object.entries(LAYERS).flatMap(([area, allowed]) =>
  Object.keys(LAYERS)
    .filter((other) => other !== area && other !== 'types' && !allowed.includes(other))
    .map((other) => ({
      target: `./src/${area}`,
      from: `./src/${other}`,
      message: `src/${area} may import only ${allowed.length ? allowed.map((a) => `src/${a}`).join(', ') : 'itself'} (docs/ARCHITECTURE.md §1).`,
    })),
);

/**
 * The core's floors (docs/ARCHITECTURE.md §1), bottom up: each folder of src/core may
 * import only the floors below it and itself, so the arrows inside the core run one way
 * too. `index.ts`, the public face, sits above them all and no floor imports it.
 */
const CORE_FLOORS = ['math', 'format', 'strokes', 'particles', 'sim', 'load'];

const floorZones = CORE_FLOORS.flatMap((floor, i) => {
  const below = CORE_FLOORS.slice(0, i);
  const message = `src/core/${floor} may import only ${[...below, floor].map((f) => `src/core/${f}`).join(', ')} (docs/ARCHITECTURE.md §1).`;
  return [...CORE_FLOORS.slice(i + 1), 'index.ts'].map((above) => ({
    target: `./src/core/${floor}`,
    from: `./src/core/${above}`,
    message,
  }));
});

/**
 * The editor's floors (docs/ARCHITECTURE.md §1), bottom up: each folder of src/editor
 * may import only the folders on the floors below it and itself, not a folder on its
 * own floor, and none imports `main.tsx`, the entry on top. As in the core, a type
 * import counts too.
 */
const EDITOR_FLOORS = [
  ['state', 'controls'],
  ['live', 'persistence', 'designer'],
  ['tools', 'export'],
  ['keys'],
  ['canvas', 'timeline'],
  ['ui'],
];

const editorZones = EDITOR_FLOORS.flatMap((floor, i) => {
  const below = EDITOR_FLOORS.slice(0, i).flat();
  const above = EDITOR_FLOORS.slice(i + 1).flat();
  return floor.flatMap((folder) => {
    const allowed = [...below, folder].map((f) => `src/editor/${f}`).join(', ');
    const message = `src/editor/${folder} may import only ${allowed} (docs/ARCHITECTURE.md §1).`;
    return [...floor.filter((f) => f !== folder), ...above, 'main.tsx'].map((other) => ({
      target: `./src/editor/${folder}`,
      from: `./src/editor/${other}`,
      message,
    }));
  });
});

export default tseslint.config(
  {
    ignores: [
      'node_modules',
      'dist',
      'dist-*',
      'lib',
      'docs/api',
      'out',
      'test-results',
      'playwright-report',
      '.tmp',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    files: ['src/**/*.{ts,tsx}'],
    plugins: { 'import-x': importX },
    settings: { 'import-x/resolver-next': [createNodeResolver()] },
    rules: {
      'import-x/no-restricted-paths': [
        'error',
        { zones: [...layerZones, ...floorZones, ...editorZones] },
      ],
      'import-x/no-cycle': 'error',
    },
  },
  {
    rules: {
      '@typescript-eslint/no-unused-vars': [
        'error',
        { argsIgnorePattern: '^_', varsIgnorePattern: '^_' },
      ],
    },
  },
  {
    files: ['src/editor/**/*.{ts,tsx}'],
    ...reactHooks.configs.flat['recommended-latest'],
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
            {
              group: ['node:*', 'fs', 'path', 'os', 'child_process'],
              message: 'src/core may not use Node APIs.',
            },
          ],
        },
      ],
      'no-restricted-globals': ['error', 'window', 'document', 'process', 'performance', 'Date'],
      // Randomness comes from rng.ts: seeded streams, so that runs repeat.
      'no-restricted-properties': [
        'error',
        { object: 'Math', property: 'random', message: 'src/core draws randomness from rng.ts.' },
      ],
    },
  },
);
