/** One usage line per command, shown by --help and in argument errors. */
export const COMMAND_USAGE = {
  validate: 'validate FILE',
  simulate: 'simulate FILE --frames N [--every K] [--out trace.json] [--force]',
  render:
    'render FILE --out OUT [--frames N] [--fps F] [--scale S] [--loop] [--threads T] [--force]',
  examples: 'examples [NAME]',
  import: 'import FILE.svg [--out scene.json] [--width W] [--height H] [--spacing S] [--force]',
} as const;

export type CommandName = keyof typeof COMMAND_USAGE;

/** How --out treats the file it replaces (both commands that write one). */
const OUTPUT_SAFETY = [
  'OUT replaces an existing file only once complete (an interrupted or failed',
  'run leaves the old one). OUT may not be FILE itself; over any other scene',
  'file it is refused unless --force is given.',
];

const DETAILS: Record<CommandName, string[]> = {
  validate: ['Checks a scene file; prints ok, or each error with its JSON path.'],
  simulate: [
    'Runs N frames and writes a JSON trace (stdout unless --out): frame 0 is the',
    'state before the first step, then every K-th frame (K defaults to 1). A',
    "stroke whose colour particles change also lists its samples' colors.",
    ...OUTPUT_SAFETY,
  ],
  render: [
    'Renders N frames (default: 2 s at the scene fps) to OUT: a .gif, .webm or',
    '.mp4 file, a .png or .svg of the last frame, a .json Lottie animation (each stroke',
    'a shape layer key-framed every frame, a texture an image layer where its',
    'mesh stays rigid), or a folder/ for frame-0000.png, ….',
    '--fps sets the playback rate, 1 to 240 (default the scene fps; a GIF keeps',
    'every k-th frame above 50), --scale the size.',
    '--loop makes a seamless loop: after a warm-up, whole periods of the brushes',
    '(N rounded up to them), the last frames blended into the first; prints the',
    'jump at the seam beside the typical frame-to-frame step.',
    '--threads 1 does all the work on one thread; with 2 a second thread simulates',
    'and draws the frames while the first encodes them. The default is 2 where the',
    'machine has two cores and one of them is idle (load average), else 1. The',
    'output is the same either way.',
    ...OUTPUT_SAFETY,
  ],
  examples: ['Lists the bundled example scenes, or prints the one called NAME.'],
  import: [
    'Turns an SVG drawing into a scene (stdout unless --out): each shape a',
    'dynamic stroke with no constraints, curves sampled every S px (default 6),',
    'transforms applied, colours, widths and opacity kept, closed shapes filled;',
    'top-level groups become layers. The viewBox fits W×H (default: the',
    "drawing's own size), centred. What is converted or skipped (text, images,",
    'gradients, clones, …) is said in one warning per kind.',
    ...OUTPUT_SAFETY,
  ],
};

/** The whole help text, or one command's. */
export function usage(command?: CommandName): string {
  if (command) {
    return [`usage: energy-brushes ${COMMAND_USAGE[command]}`, '', ...DETAILS[command], ''].join(
      '\n',
    );
  }
  const lines = ['usage: energy-brushes <command> [options]', '', 'commands:'];
  for (const name of Object.keys(COMMAND_USAGE) as CommandName[]) {
    lines.push(`  ${COMMAND_USAGE[name]}`);
    for (const d of DETAILS[name]) lines.push(`      ${d}`);
  }
  lines.push(
    '',
    'options:',
    '  --help      this text (after a command: that command)',
    '  --version   the version',
    '  --debug     stack traces for internal errors (or EB_DEBUG=1)',
    '',
  );
  return lines.join('\n');
}
