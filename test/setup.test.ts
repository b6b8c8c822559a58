/**
 * Issue 12 item 8: on a fresh clone the README's commands install with `npm ci`,
 * which refuses a lock that is out of step with package.json (it printed ~40 lines
 * of usage text before the fallback). The lock must list every platform's optional
 * packages; `npm ci --dry-run` checks that without installing anything.
 */
import { spawnSync } from 'node:child_process';
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';

const dir = mkdtempSync(join(tmpdir(), 'eb-lock-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('the lock file', () => {
  it('is in step with package.json, so npm ci accepts it', () => {
    copyFileSync('package.json', join(dir, 'package.json'));
    copyFileSync('package-lock.json', join(dir, 'package-lock.json'));
    const npm = spawnSync('npm', ['ci', '--dry-run', '--no-audit', '--no-fund', '--offline'], {
      cwd: dir,
      encoding: 'utf8',
    });
    expect(npm.stderr).not.toContain('EUSAGE');
    expect(npm.status).toBe(0);
  }, 60_000);
});
