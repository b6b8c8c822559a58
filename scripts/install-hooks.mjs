// npm's `prepare`: installs the git hooks of package.json's "simple-git-hooks" in a
// clone. Elsewhere (a tarball, an install from the registry) there is nothing to do,
// and an install must never fail on it.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';

if (existsSync('.git') && existsSync('node_modules/simple-git-hooks')) {
  const r = spawnSync(process.execPath, ['node_modules/simple-git-hooks/cli.js'], {
    stdio: 'inherit',
  });
  if (r.status !== 0)
    console.warn('git hooks not installed (simple-git-hooks failed); commits work without them');
}
