import type { Io } from '../Io.ts';
import { readScene } from '../readScene.ts';

/** `validate FILE`: prints `ok` (warnings on stderr), or throws the errors. */
export async function validate(io: Io, file: string): Promise<void> {
  const { warnings } = await readScene(file);
  for (const w of warnings) io.stderr.write(`warning: ${w}\n`);
  io.stdout.write('ok\n');
}
