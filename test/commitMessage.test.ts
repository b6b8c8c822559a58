/** The commit-msg hook: short subjects, a blank line before the body. */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

const dir = mkdtempSync(join(tmpdir(), 'eb-commit-msg-'));

function check(message: string): { status: number | null; stderr: string } {
  const file = join(dir, 'COMMIT_EDITMSG');
  writeFileSync(file, message);
  const r = spawnSync(process.execPath, ['scripts/check-commit-msg.mjs', file], {
    encoding: 'utf8',
  });
  return { status: r.status, stderr: r.stderr };
}

describe('scripts/check-commit-msg.mjs', () => {
  it('takes a short subject, with or without a body', () => {
    expect(check('Edits reach the worker as patches\n').status).toBe(0);
    expect(check('Edits as patches\n\nThe body, as long as it likes to be.\n').status).toBe(0);
    expect(check(`Merge branch '${'x'.repeat(80)}'\n`).status).toBe(0);
  });

  it('refuses a long subject, an empty one, and a body without a blank line', () => {
    const long = check(`${'A subject that says everything at once '.repeat(3)}\n`);
    expect(long.status).toBe(1);
    expect(long.stderr).toMatch(/subject is 1\d\d characters; keep it to 72/);
    expect(check('\n\nbody only\n').status).toBe(1);
    expect(check('Subject\nbody at once\n').stderr).toMatch(/second line must be blank/);
  });

  it('ignores git’s comment lines', () => {
    expect(check('Short subject\n# Please enter the commit message\n').status).toBe(0);
  });
});
