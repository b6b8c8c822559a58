import { once } from 'node:events';

/** Where a command writes; `process` in the real CLI. */
export interface Io {
  stdout: NodeJS.WritableStream;
  stderr: NodeJS.WritableStream & { isTTY?: boolean; columns?: number };
  env: Record<string, string | undefined>;
}

/** Writes and, when the stream's buffer is full, waits for it to drain (or fail). */
export async function writeAll(
  stream: NodeJS.WritableStream,
  chunk: string | Uint8Array,
): Promise<void> {
  if (!stream.write(chunk)) await once(stream, 'drain');
}
