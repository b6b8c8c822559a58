#!/usr/bin/env node
// The `energy-brushes` command. It runs the built JavaScript in lib/ (an installed
// package has only that). In a clone whose lib/ is missing or older than src/, it runs
// the TypeScript sources through tsx instead, as fast to change and slower to start
// (about 1 s; `npm run build:lib` builds lib/, `npm test` and `npm start` do too);
// ENERGY_BRUSHES_FROM_SOURCE=1 asks for the sources whatever the state of lib/.
import { existsSync } from 'node:fs';

const inClone = existsSync(new URL('../src/cli/main.ts', import.meta.url));
let fromSource = false;
if (inClone) {
  const { libState } = await import('../scripts/lib-state.mjs');
  const state = process.env.ENERGY_BRUSHES_FROM_SOURCE === '1' ? 'skipped' : libState();
  fromSource = state !== 'fresh';
  // Said to a person at a terminal only: scripts and tests read stderr for the command's own lines.
  if (fromSource && state !== 'skipped' && process.stderr.isTTY) {
    process.stderr.write(
      `energy-brushes: lib/ is ${state}; running the sources through tsx (npm run build:lib to build)\n`,
    );
  }
}

if (fromSource) {
  const { register } = await import('tsx/esm/api');
  register();
  await import('../src/cli/main.ts');
} else {
  await import('../lib/cli/bundled/main.js');
}
