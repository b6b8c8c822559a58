// Whether lib/ (the package's built JavaScript, scripts/build-package.mjs) is up to date
// with the sources in a clone. The bin runs lib/ when it is, the TypeScript through tsx
// when it is not; `npm test` and `npm start` build it when it is not.
import { readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
/** Written last by the build: its time is the build's. */
export const STAMP = join(ROOT, 'lib', '.build-stamp');
/** What the build reads besides src/ (the editor is not built into lib/). */
const INPUTS = [
  'tsconfig.json',
  'tsconfig.build.json',
  'vite.cli.config.ts',
  'vite.player.config.ts',
];

/** The newest modification time among the build's inputs, ms. */
function newestInput() {
  let newest = 0;
  const walk = (dir) => {
    for (const entry of readdirSync(dir, { withFileTypes: true })) {
      if (entry.name === 'editor' && dir.endsWith('src')) continue;
      const path = join(dir, entry.name);
      if (entry.isDirectory()) walk(path);
      else newest = Math.max(newest, statSync(path).mtimeMs);
    }
  };
  walk(join(ROOT, 'src'));
  for (const file of INPUTS) newest = Math.max(newest, statSync(join(ROOT, file)).mtimeMs);
  return newest;
}

/** 'fresh', 'stale' (sources changed since the build) or 'missing'. */
export function libState() {
  let built;
  try {
    built = statSync(STAMP).mtimeMs;
  } catch {
    return 'missing';
  }
  return built >= newestInput() ? 'fresh' : 'stale';
}
