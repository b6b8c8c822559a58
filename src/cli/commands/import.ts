import { open, stat } from 'node:fs/promises';
import { loadScene, formatSceneError, saveScene } from '../../core/index.ts';
import { importSvg, SvgError } from '../../import/importSvg.ts';
import { SVG_LIMITS } from '../../import/svgTree.ts';
import { writeAll, type Io } from '../Io.ts';
import { refuseDestructiveOutput, writeFileSafely } from '../safeOutput.ts';
import { fileErrorMessage, UserError } from '../UserError.ts';

export interface ImportOptions {
  /** Scene file; stdout when null. */
  out: string | null;
  width: number | null;
  height: number | null;
  spacing: number | null;
  force: boolean;
}

/**
 * `import drawing.svg [--out scene.json] [--width W] [--height H] [--spacing S]`:
 * an SVG drawing as a scene (see import/importSvg.ts), each conversion or omission
 * said on stderr. The scene goes through the loader before it is written, so what
 * is written is a scene every part opens.
 */
export async function importCommand(io: Io, file: string, options: ImportOptions): Promise<void> {
  const text = await readText(file);
  let result;
  try {
    result = importSvg(text, {
      width: options.width ?? undefined,
      height: options.height ?? undefined,
      spacing: options.spacing ?? undefined,
    });
  } catch (e) {
    if (e instanceof SvgError) throw new UserError(`${file}: not imported: ${e.message}`);
    throw e;
  }
  const loaded = loadScene(JSON.parse(JSON.stringify(result.scene)));
  if (!loaded.ok)
    throw new Error(`imported scene does not load: ${formatSceneError(loaded.errors[0])}`);
  for (const w of result.warnings) io.stderr.write(`warning: ${file}: ${w}\n`);
  const json = saveScene(loaded.scene);
  const strokes = loaded.scene.layers.reduce((n, l) => n + l.strokes.length, 0);
  const summary = `${loaded.scene.layers.length} layers, ${strokes} strokes, ${loaded.scene.width}×${loaded.scene.height}`;
  if (!options.out) {
    await writeAll(io.stdout, json);
    io.stderr.write(`imported ${file}: ${summary}\n`);
    return;
  }
  await refuseDestructiveOutput({
    input: file,
    out: options.out,
    targets: [options.out],
    what: 'the imported scene',
    force: options.force,
  });
  await writeFileSafely(options.out, new TextEncoder().encode(json));
  io.stderr.write(`wrote ${options.out}: ${summary}\n`);
}

/** The file's text, refused past the import's size limit before it is read. */
async function readText(file: string): Promise<string> {
  const cannot = (e: unknown) =>
    new UserError(fileErrorMessage(e, file) ?? `${file}: cannot read (${(e as Error).message})`);
  const info = await stat(file).catch((e) => Promise.reject(cannot(e)));
  if (info.size > SVG_LIMITS.maxChars * 4)
    throw new UserError(
      `${file}: not imported: the file is ${(info.size / 1024 / 1024).toFixed(1)} MB; SVG import reads at most ${SVG_LIMITS.maxChars / 1024 / 1024} MB`,
    );
  const handle = await open(file, 'r').catch((e) => Promise.reject(cannot(e)));
  try {
    return await handle.readFile('utf8');
  } finally {
    await handle.close();
  }
}
