export interface Progress {
  update(done: number): void;
  /** Clears the bar (if any) so the final line starts on a clean row. */
  end(): void;
}

/** Redraw at most this often: terminals are slow, and renders fast. */
const INTERVAL_MS = 100;

/**
 * A progress bar on a terminal (`\r`-redrawn); on anything else (a log, a pipe,
 * CI) nothing at all, because partial lines only clutter files.
 */
export function progressBar(
  stream: NodeJS.WritableStream & { isTTY?: boolean; columns?: number },
  label: string,
  total: number,
): Progress {
  if (!stream.isTTY) return { update() {}, end() {} };
  let last = 0;
  let shown = false;
  return {
    update(done) {
      const now = Date.now();
      if (done < total && now - last < INTERVAL_MS) return;
      last = now;
      const count = `${done}/${total}`;
      const room = Math.max(
        10,
        Math.min(40, (stream.columns || 80) - label.length - count.length - 6),
      );
      const filled = Math.round((room * done) / Math.max(1, total));
      stream.write(`\r${label} [${'#'.repeat(filled)}${'.'.repeat(room - filled)}] ${count}`);
      shown = true;
    },
    end() {
      // Erase the bar's row: \r then "erase in line".
      if (shown) stream.write('\r\x1b[2K');
      shown = false;
    },
  };
}
