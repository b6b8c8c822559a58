/**
 * A mistake of the user's (bad file, bad flag): reported as its lines on stderr
 * with exit code 1, never with a stack trace.
 */
export class UserError extends Error {
  readonly lines: readonly string[];

  constructor(lines: string | readonly string[]) {
    const all = typeof lines === 'string' ? [lines] : lines;
    super(all.join('\n'));
    this.name = 'UserError';
    this.lines = all;
  }
}

/** Turns a file system error into a user-facing one-liner, or null if it is not one. */
export function fileErrorMessage(error: unknown, path: string): string | null {
  const code = (error as { code?: unknown } | null)?.code;
  switch (code) {
    case 'ENOENT':
      return `${path}: no such file or folder`;
    case 'EACCES':
    case 'EPERM':
      return `${path}: permission denied`;
    case 'EISDIR':
      return `${path}: is a folder, expected a file`;
    case 'ENOTDIR':
      return `${path}: a part of the path is not a folder`;
    case 'ENOSPC':
      return `${path}: no space left on the device`;
    case 'EROFS':
      return `${path}: read-only file system`;
    default:
      return null;
  }
}
