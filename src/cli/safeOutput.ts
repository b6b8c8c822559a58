import { randomBytes } from 'node:crypto';
import { createWriteStream, unlinkSync, type Stats } from 'node:fs';
import { open, readFile, realpath, rename, stat, unlink } from 'node:fs/promises';
import { once } from 'node:events';
import { basename, dirname, join } from 'node:path';
import { finished } from 'node:stream/promises';
import { SCENE_FORMAT } from '../core/format/scene.ts';
import { fileErrorMessage, UserError } from './UserError.ts';

/**
 * Outputs are written to a temporary file beside the target and renamed over it
 * when complete, so a command that fails or is interrupted leaves the previous
 * file whole. These are the temporary files being written right now.
 */
const pending = new Set<string>();

/** Deletes the temporary files of unfinished writes; the signal handlers call it. */
export function removePendingOutputs(): void {
  for (const temp of pending) {
    try {
      unlinkSync(temp);
    } catch {
      // Already renamed into place or never created: nothing left behind.
    }
  }
  pending.clear();
}

/** `.trace.json.1f2e3d4c.tmp`: hidden, in the same folder (a rename across file systems is a copy). */
function tempPathFor(target: string): string {
  return join(dirname(target), `.${basename(target)}.${randomBytes(4).toString('hex')}.tmp`);
}

/** Where the bytes go: a symlink's target, so renaming into place keeps the link. */
async function targetOf(out: string): Promise<{ target: string; info: Stats | null }> {
  const target = await realpath(out).catch(() => out);
  return { target, info: await stat(target).catch(() => null) };
}

function userFileError(e: unknown, out: string): UserError {
  if (e instanceof UserError) return e;
  return new UserError(
    fileErrorMessage(e, out) ?? `${out}: cannot write (${(e as Error).message})`,
  );
}

/**
 * Writes `bytes` to `out` through a temporary file renamed into place. A device
 * or pipe (`/dev/stdout`) is written directly: it cannot be renamed over, and
 * has no previous content to keep. Errors name `out`, not the temporary file.
 */
export async function writeFileSafely(out: string, bytes: Uint8Array): Promise<void> {
  const { target, info } = await targetOf(out);
  if (info && !info.isFile()) {
    const file = await open(target, 'w').catch((e) => Promise.reject(userFileError(e, out)));
    try {
      await file.writeFile(bytes);
    } catch (e) {
      throw userFileError(e, out);
    } finally {
      await file.close().catch(() => {});
    }
    return;
  }
  const temp = tempPathFor(target);
  pending.add(temp);
  try {
    // The replacement keeps the permissions of the file it replaces.
    const file = await open(temp, 'wx', info ? info.mode & 0o777 : 0o666);
    try {
      await file.writeFile(bytes);
      // On disk before the rename, so a crash cannot leave an empty file in its place.
      await file.datasync();
    } finally {
      await file.close();
    }
    await rename(temp, target);
  } catch (e) {
    await unlink(temp).catch(() => {});
    throw userFileError(e, out);
  } finally {
    pending.delete(temp);
  }
}

/** A file written piece by piece (a trace); nothing replaces `out` until `commit`. */
export interface SafeStream {
  write(chunk: string | Uint8Array): Promise<void>;
  /** Finishes the file and renames it into place. */
  commit(): Promise<void>;
  /** Drops the unfinished file; the previous one stays. */
  abort(): Promise<void>;
}

/** Opens `out` for streaming through a temporary file, failing now if it cannot be written. */
export async function openSafely(out: string): Promise<SafeStream> {
  const { target, info } = await targetOf(out);
  const direct = info !== null && !info.isFile();
  const temp = direct ? target : tempPathFor(target);
  if (!direct) pending.add(temp);
  const stream = createWriteStream(temp, {
    flags: direct ? 'w' : 'wx',
    mode: info ? info.mode & 0o777 : 0o666,
  });
  // Kept for the next write: an error between writes has no other listener.
  let failure: unknown = null;
  stream.on('error', (e) => (failure ??= e));
  const drop = async () => {
    stream.destroy();
    if (!direct) {
      await unlink(temp).catch(() => {});
      pending.delete(temp);
    }
  };
  try {
    await once(stream, 'open');
  } catch (e) {
    await drop();
    throw userFileError(e, out);
  }
  return {
    async write(chunk) {
      try {
        if (failure) throw failure;
        if (!stream.write(chunk)) await once(stream, 'drain');
      } catch (e) {
        await drop();
        throw userFileError(e, out);
      }
    },
    async commit() {
      try {
        if (failure) throw failure;
        stream.end();
        await finished(stream);
        if (!direct) await rename(temp, target);
      } catch (e) {
        await drop();
        throw userFileError(e, out);
      }
      pending.delete(temp);
    },
    abort: drop,
  };
}

/** What a command writes, for the messages: "a trace", "a GIF". */
export interface OutputCheck {
  input: string;
  out: string;
  /** Paths that will be written: `out`, or the frames of a PNG sequence in it. */
  targets: readonly string[];
  what: string;
  force: boolean;
}

/**
 * Refuses, before any work, an output that would destroy the user's scene: the
 * input file itself (the same file however named: symlinks and hard links too),
 * or, without --force, any other scene file.
 */
export async function refuseDestructiveOutput(check: OutputCheck): Promise<void> {
  const input = await stat(check.input).catch(() => null);
  for (const path of check.targets) {
    const info = await stat(path).catch(() => null);
    if (!info?.isFile()) continue;
    if (input && info.dev === input.dev && info.ino === input.ino) {
      throw new UserError(
        `--out ${check.out}: is the input file ${check.input}; writing ${check.what} there would replace the scene. Choose another name`,
      );
    }
    if (!check.force && (await isSceneFile(path, info))) {
      throw new UserError(
        `--out ${path}: is an Energy Brushes scene; writing ${check.what} there would replace it. Choose another name, or give --force to overwrite it`,
      );
    }
  }
}

/** Larger files are not read to find out: the loader refuses scenes far smaller. */
const MAX_SCENE_BYTES = 256 << 20;

/** A file whose JSON says `"format": "energy-brushes-scene"`, valid or not. */
async function isSceneFile(path: string, info: Stats): Promise<boolean> {
  if (info.size > MAX_SCENE_BYTES) return false;
  const text = await readFile(path, 'utf8').catch(() => '');
  // Cheap test first: GIFs, videos and most traces stop here.
  if (!text.includes(SCENE_FORMAT)) return false;
  try {
    const value: unknown = JSON.parse(text.charCodeAt(0) === 0xfeff ? text.slice(1) : text);
    return (
      typeof value === 'object' &&
      value !== null &&
      (value as { format?: unknown }).format === SCENE_FORMAT
    );
  } catch {
    return false;
  }
}
