import { writeFile } from 'node:fs/promises';
import { join } from 'node:path';

/** frame-0000.png, frame-0001.png, …: zero-padded so names sort in frame order. */
export function pngSequenceName(index: number): string {
  return `frame-${String(index).padStart(4, '0')}.png`;
}

/** Writes one PNG of a sequence into an existing folder; returns its path. */
export async function writePngSequence(
  dir: string,
  index: number,
  png: Uint8Array,
): Promise<string> {
  const path = join(dir, pngSequenceName(index));
  await writeFile(path, png);
  return path;
}
