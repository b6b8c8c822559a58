/**
 * The command line as the CLI tests run it: the package's `bin` in a child process,
 * in a folder of the test's, with the exit code and both streams collected.
 */
import { execFile } from 'node:child_process';
import { fileURLToPath } from 'node:url';

/** The package's `bin`. */
export const BIN = fileURLToPath(new URL('../../bin/energy-brushes.mjs', import.meta.url));

export interface CliRun {
  code: number;
  stdout: string;
  stderr: string;
}

/** Runs `energy-brushes ...args` in `cwd`, with `env` added to the process's own. */
export function runCliIn(
  cwd: string,
  args: string[],
  env: Record<string, string> = {},
): Promise<CliRun> {
  return new Promise((resolve) => {
    execFile(
      process.execPath,
      [BIN, ...args],
      { cwd, env: { ...process.env, ...env }, maxBuffer: 64 << 20 },
      (error, stdout, stderr) => {
        const code = error ? (typeof error.code === 'number' ? error.code : 1) : 0;
        resolve({ code, stdout, stderr });
      },
    );
  });
}

/** A layer with one dynamic stroke anchored at its root and a wind brush across it: cheap to step. */
export const GRASS_SCENE = {
  format: 'energy-brushes-scene',
  version: 1,
  width: 160,
  height: 120,
  background: '#ffffff',
  fps: 20,
  seed: 1,
  layers: [
    {
      id: 'l1',
      name: 'Grass',
      strokes: [
        {
          id: 's1',
          points: [
            [80, 110],
            [80, 30],
          ],
          color: '#15803d',
          width: 4,
          anchors: [[0, 0.1]],
        },
      ],
      brushes: [
        {
          id: 'b1',
          particle: 'wind',
          path: [
            [10, 60],
            [150, 60],
          ],
          interval: 4,
          speed: 4,
          strength: 1,
          size: 40,
        },
      ],
    },
  ],
};
