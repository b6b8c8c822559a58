/** The `energy-brushes` command (bin/energy-brushes.mjs runs it, built, from lib/cli/main.js). */
import { runCli } from './runCli.ts';
import { removePendingOutputs } from './safeOutput.ts';

// Output piped into a reader that stops early (`… | head`) ends the program quietly;
// without a listener Node would crash on the unhandled 'error' event.
process.stdout.on('error', (e: NodeJS.ErrnoException) => {
  if (e.code === 'EPIPE') process.exit(0);
  throw e;
});

// Ctrl+C or a kill in the middle of a write: the temporary file goes, the previous
// output stays, and the process then dies of the same signal so the shell sees it.
for (const signal of ['SIGINT', 'SIGTERM', 'SIGHUP'] as const) {
  process.once(signal, () => {
    removePendingOutputs();
    process.kill(process.pid, signal);
  });
}

process.exitCode = await runCli(process.argv.slice(2), {
  stdout: process.stdout,
  stderr: process.stderr,
  env: process.env,
});
