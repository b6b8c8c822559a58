/**
 * `npm start` as a user meets it: with the usual port taken by something else, it
 * serves on the next free one and says where; and it prints nothing they cannot act
 * on (a bundler's warnings about our own chunks).
 */
import { spawn } from 'node:child_process';
import { createServer, type Server } from 'node:net';
import { describe, expect, it } from 'vitest';

/** Holds port 5173 if it is free; if something else holds it, the test is the same. */
function holdDefaultPort(): Promise<Server | null> {
  return new Promise((resolve) => {
    const server = createServer();
    server.once('error', () => resolve(null));
    server.listen(5173, '127.0.0.1', () => resolve(server));
  });
}

describe('npm start (scripts/start.mjs)', () => {
  it('takes the next free port when 5173 is taken, and warns of nothing', async () => {
    const held = await holdDefaultPort();
    const env = { ...process.env };
    delete env.PORT;
    const child = spawn(process.execPath, ['scripts/start.mjs'], { env });
    let out = '';
    child.stdout.on('data', (d: Buffer) => (out += d.toString()));
    child.stderr.on('data', (d: Buffer) => (out += d.toString()));
    try {
      const url = await new Promise<string>((resolve, reject) => {
        const look = () => {
          const m = /running at (http:\/\/\S+)/.exec(out);
          if (m) resolve(m[1]!);
        };
        child.stdout.on('data', look);
        child.once('exit', (code) => reject(new Error(`exited with ${code}:\n${out}`)));
      });
      expect(new URL(url).port).not.toBe('5173');
      const page = await fetch(url);
      expect(page.status).toBe(200);
      expect(await page.text()).toMatch(/<div id="root">/);
      expect(out).not.toMatch(/INEFFECTIVE_DYNAMIC_IMPORT|\[plugin|warning/i);
    } finally {
      child.kill('SIGTERM');
      held?.close();
    }
  }, 180_000);
});
