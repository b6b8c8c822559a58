import { stat } from 'node:fs/promises';
import { extname } from 'node:path';
import { OUTPUT_FORMAT_IDS, OUTPUT_FORMATS, type OutputFormat } from '../export/formats.ts';
import { UserError } from './UserError.ts';

/** The format written to a folder (there is one: a PNG sequence). */
const FOLDER_FORMAT = OUTPUT_FORMAT_IDS.find((f) => OUTPUT_FORMATS[f].cliOut === 'folder')!;

/** What `render --out OUT` writes: by extension, or a PNG sequence for a folder. */
export async function outputKind(out: string): Promise<OutputFormat> {
  if (out.endsWith('/') || out.endsWith('\\')) return FOLDER_FORMAT;
  const info = await stat(out).catch(() => null);
  if (info?.isDirectory()) return FOLDER_FORMAT;
  const ext = extname(out).toLowerCase();
  const format = OUTPUT_FORMAT_IDS.find((f) => OUTPUT_FORMATS[f].cliOut === ext);
  if (format) return format;
  throw new UserError(`--out ${out}: unknown kind of output; use ${outputChoices()}`);
}

/**
 * `a .gif, .mp4, .webm, .json (Lottie), .png or .svg file, or a folder/ for a PNG
 * sequence`; an extension that does not name its format is followed by the format.
 */
function outputChoices(): string {
  const files = OUTPUT_FORMAT_IDS.flatMap((f) => {
    const { cliOut, label } = OUTPUT_FORMATS[f];
    if (cliOut === 'folder') return [];
    return [cliOut === `.${f}` ? cliOut : `${cliOut} (${label})`];
  });
  const list = `${files.slice(0, -1).join(', ')} or ${files[files.length - 1]}`;
  return `a ${list} file, or a folder/ for a ${OUTPUT_FORMATS[FOLDER_FORMAT].label}`;
}
