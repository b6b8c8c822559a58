#!/usr/bin/env node
/**
 * `npm start`: installs the dependencies if they are missing, builds the page and
 * serves it on 127.0.0.1, where the default example plays: on PORT if it is set
 * (and then only there), else on 5173 or the next free port after it. Then it builds
 * lib/, the command line's JavaScript, behind the server if it is stale.
 */
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
process.chdir(root);

const HOST = '127.0.0.1';
const portAsked = process.env.PORT !== undefined && process.env.PORT !== '';
const port = Number(portAsked ? process.env.PORT : 5173);
if (!Number.isInteger(port) || port <= 0 || port > 65535) {
  console.error(`PORT must be a port number, not "${process.env.PORT}".`);
  process.exit(1);
}

/** node_modules is missing, or older than the lock file (someone added a package). */
function needsInstall() {
  const installed = join('node_modules', '.package-lock.json');
  if (!existsSync(installed) || !existsSync(join('node_modules', 'vite'))) return true;
  return (
    existsSync('package-lock.json') &&
    statSync('package-lock.json').mtimeMs > statSync(installed).mtimeMs
  );
}

if (needsInstall()) {
  console.log('Installing dependencies (npm ci)…');
  const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
  // The lock lists every platform's optional packages, so npm ci installs cleanly.
  // Should a registry mirror still refuse it, its usage text stays out of sight and
  // npm install, which honours the lock for everything it can, does the job.
  let install = spawnSync(npm, ['ci', '--no-audit', '--no-fund'], { encoding: 'utf8' });
  if (install.status === 0) {
    console.log(/^added .*/m.exec(install.stdout)?.[0] ?? 'Installed.');
  } else {
    const why = /Missing: \S+/.exec(install.stderr + install.stdout)?.[0] ?? 'see npm ci';
    console.log(`npm ci refused the lock (${why}); trying npm install.`);
    install = spawnSync(npm, ['install', '--no-audit', '--no-fund'], { stdio: 'inherit' });
  }
  if (install.status !== 0) {
    console.error('Installing dependencies failed; see above.');
    process.exit(install.status ?? 1);
  }
}

// Imported only now: before the install there may be no vite to import.
const vite = await import('vite');

try {
  console.log('Building the page…');
  await vite.build({ logLevel: 'warn' });
  const server = await vite.preview({
    preview: { host: HOST, port, strictPort: portAsked, open: false },
    logLevel: 'warn',
  });
  const url = server.resolvedUrls?.local[0] ?? `http://${HOST}:${port}/`;
  console.log('');
  console.log(`Energy Brushes is running at ${url}`);
  console.log('Open it in a browser; press Ctrl+C to stop.');
  // The command line runs the built lib/ (bin/energy-brushes.mjs; from the sources
  // through tsx, slower to start, until then): built behind the server when stale.
  spawn(process.execPath, ['scripts/build-package.mjs', '--if-stale', '--lib-only'], {
    stdio: 'ignore',
  }).unref();
  const stop = () => {
    server.httpServer.close();
    process.exit(0);
  };
  process.on('SIGINT', stop);
  process.on('SIGTERM', stop);
} catch (e) {
  const message = e instanceof Error ? e.message : String(e);
  if (/EADDRINUSE|already in use/i.test(message)) {
    console.error(
      `Port ${port} (PORT) is taken; choose another, or leave PORT unset for any free one.`,
    );
  } else {
    console.error(`Could not start: ${message}`);
  }
  process.exit(1);
}
