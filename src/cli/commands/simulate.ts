import { compile, frameOf, step } from '../../core/index.ts';
import { writeAll, type Io } from '../Io.ts';
import { progressBar } from '../progressBar.ts';
import { readScene } from '../readScene.ts';
import { openSafely, refuseDestructiveOutput } from '../safeOutput.ts';
import { traceFrame } from '../traceFrame.ts';

export interface SimulateOptions {
  frames: number;
  every: number;
  /** Trace file; stdout when null. */
  out: string | null;
  /** Overwrite a scene file given as --out. */
  force: boolean;
}

/**
 * `simulate FILE --frames N [--every K] [--out trace.json]`: frame 0 (before the
 * first step) and every K-th frame up to N, as JSON with one frame per line so
 * traces stream out and diff line by line. A trace file replaces the previous
 * one only when complete.
 */
export async function simulate(io: Io, file: string, options: SimulateOptions): Promise<void> {
  const { scene, warnings } = await readScene(file);
  for (const w of warnings) io.stderr.write(`warning: ${w}\n`);
  const { out } = options;
  if (out) {
    await refuseDestructiveOutput({
      input: file,
      out,
      targets: [out],
      what: 'a trace',
      force: options.force,
    });
  }
  const sink = out ? await openSafely(out) : null;
  const write = (chunk: string) => (sink ? sink.write(chunk) : writeAll(io.stdout, chunk));
  const progress = progressBar(io.stderr, 'simulate', options.frames);
  try {
    const world = compile(scene);
    await write('{"frames":[\n');
    await write(JSON.stringify(traceFrame(frameOf(world), 0)));
    for (let f = 1; f <= options.frames; f++) {
      step(world);
      if (f % options.every === 0) {
        await write(',\n' + JSON.stringify(traceFrame(frameOf(world), f)));
      }
      progress.update(f);
    }
    await write('\n]}\n');
    await sink?.commit();
  } catch (e) {
    await sink?.abort();
    throw e;
  } finally {
    progress.end();
  }
  if (out) {
    io.stderr.write(`wrote ${out}: frames 0 to ${options.frames}, every ${options.every}\n`);
  }
}
