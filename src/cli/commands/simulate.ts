import { createWriteStream } from 'node:fs';
import { finished } from 'node:stream/promises';
import { compile, frameOf, step } from '../../core/index.ts';
import { writeAll, type Io } from '../Io.ts';
import { progressBar } from '../progressBar.ts';
import { readScene } from '../readScene.ts';
import { traceFrame } from '../traceFrame.ts';
import { fileErrorMessage, UserError } from '../UserError.ts';

export interface SimulateOptions {
  frames: number;
  every: number;
  /** Trace file; stdout when null. */
  out: string | null;
}

/**
 * `simulate FILE --frames N [--every K] [--out trace.json]`: frame 0 (before the
 * first step) and every K-th frame up to N, as JSON with one frame per line so
 * traces stream out and diff line by line.
 */
export async function simulate(io: Io, file: string, options: SimulateOptions): Promise<void> {
  const { scene, warnings } = await readScene(file);
  for (const w of warnings) io.stderr.write(`warning: ${w}\n`);
  const stream = options.out ? await openForWriting(options.out) : io.stdout;
  const progress = progressBar(io.stderr, 'simulate', options.frames);
  const world = compile(scene);
  try {
    await writeAll(stream, '{"frames":[\n');
    await writeAll(stream, JSON.stringify(traceFrame(frameOf(world), 0)));
    for (let f = 1; f <= options.frames; f++) {
      step(world);
      if (f % options.every === 0) {
        await writeAll(stream, ',\n' + JSON.stringify(traceFrame(frameOf(world), f)));
      }
      progress.update(f);
    }
    await writeAll(stream, '\n]}\n');
  } finally {
    progress.end();
  }
  if (options.out) {
    stream.end();
    await finished(stream);
    io.stderr.write(
      `wrote ${options.out}: frames 0 to ${options.frames}, every ${options.every}\n`,
    );
  }
}

/** Opens a file for writing, failing now (not after the work) if it cannot be. */
async function openForWriting(path: string): Promise<NodeJS.WritableStream> {
  const stream = createWriteStream(path);
  await new Promise<void>((resolve, reject) => {
    stream.once('open', () => resolve());
    stream.once('error', (e) =>
      reject(new UserError(fileErrorMessage(e, path) ?? `${path}: ${e.message}`)),
    );
  });
  return stream;
}
