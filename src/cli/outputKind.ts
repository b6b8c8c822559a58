import { stat } from 'node:fs/promises';
import { extname } from 'node:path';
import { UserError } from './UserError.ts';

export type OutputKind = 'gif' | 'webm' | 'mp4' | 'png' | 'svg' | 'png-sequence' | 'lottie';

/** What `render --out OUT` writes: by extension, or a PNG sequence for a folder. */
export async function outputKind(out: string): Promise<OutputKind> {
  if (out.endsWith('/') || out.endsWith('\\')) return 'png-sequence';
  const info = await stat(out).catch(() => null);
  if (info?.isDirectory()) return 'png-sequence';
  const ext = extname(out).toLowerCase();
  switch (ext) {
    case '.gif':
    case '.webm':
    case '.mp4':
    case '.png':
    case '.svg':
      return ext.slice(1) as OutputKind;
    case '.json':
      return 'lottie';
    default:
      throw new UserError(
        `--out ${out}: unknown kind of output; use a .gif, .webm, .mp4, .png, .svg or .json (Lottie) file, or a folder/ for a PNG sequence`,
      );
  }
}
