/** The `energy-brushes` command (bin/energy-brushes.mjs runs this through tsx). */
import { runCli } from './runCli.ts';

// Output piped into a reader that stops early (`… | head`) ends the program quietly;
// without a listener Node would crash on the unhandled 'error' event.
process.stdout.on('error', (e: NodeJS.ErrnoException) => {
  if (e.code === 'EPIPE') process.exit(0);
  throw e;
});

process.exitCode = await runCli(process.argv.slice(2), {
  stdout: process.stdout,
  stderr: process.stderr,
  env: process.env,
});
