/**
 * Issue 28: the bin runs the built JavaScript (lib/), which starts in a fraction of
 * the time tsx takes to compile the sources; from the sources only when asked or
 * when lib/ is stale. Either way the command is the same.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { runCliIn } from './support/runCli.ts';

const pkg = JSON.parse(readFileSync(new URL('../package.json', import.meta.url), 'utf8')) as {
  version: string;
};

describe('bin/energy-brushes.mjs', () => {
  it('prints the version from lib/ and from the sources alike, nothing on stderr', async () => {
    const built = await runCliIn('.', ['--version']);
    const sources = await runCliIn('.', ['--version'], { ENERGY_BRUSHES_FROM_SOURCE: '1' });
    for (const r of [built, sources]) {
      expect(r.code, r.stderr).toBe(0);
      expect(r.stdout).toBe(`${pkg.version}\n`);
      expect(r.stderr).toBe('');
    }
  });

  it('runs a command from the sources as from lib/', async () => {
    const args = ['examples'];
    const built = await runCliIn('.', args);
    const sources = await runCliIn('.', args, { ENERGY_BRUSHES_FROM_SOURCE: '1' });
    expect(sources.code, sources.stderr).toBe(0);
    expect(sources.stdout).toBe(built.stdout);
  });
});
