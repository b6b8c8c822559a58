import { SCENE_LIMITS } from '../core/format/sceneLimits.ts';
import { OUTPUT_FORMAT_IDS, OUTPUT_FORMATS } from '../export/formats.ts';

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

/** The width `render`'s list of outputs is wrapped to, before the whole help's indent. */
const WIDTH = 78;

/** `render`'s outputs, one per line, from the table of formats: `  .gif     a GIF`. */
function formatLines(): string[] {
  const lines: string[] = [];
  for (const f of OUTPUT_FORMAT_IDS) {
    const { cliOut, cliHelp } = OUTPUT_FORMATS[f];
    let line = `  ${(cliOut === 'folder' ? 'folder/' : cliOut).padEnd(8)}`;
    let words = 0;
    for (const word of cliHelp.split(' ')) {
      if (words > 0 && line.length + 1 + word.length > WIDTH) {
        lines.push(line);
        // Under the first word: ` ${word}` adds the eleventh space.
        line = ' '.repeat(10);
        words = 0;
      }
      line += ` ${word}`;
      words++;
    }
    lines.push(line);
  }
  return lines;
}

const DETAILS: Record<CommandName, string[]> = {
  validate: ['Checks a scene file; prints ok, or each error with its JSON path.'],
  simulate: [
    'Runs N frames and writes a JSON trace (stdout unless --out): frame 0 is the',
    'state before the first step, then every K-th frame (K defaults to 1). A',
    "stroke whose colour particles change also lists its samples' colors.",
    ...OUTPUT_SAFETY,
  ],
  render: [
    'Renders N frames (default: 2 s at the scene fps) to OUT, by its ending:',
    ...formatLines(),
    `--fps sets the playback rate, ${SCENE_LIMITS.minFps} to ${SCENE_LIMITS.maxFps} (default the scene fps; a GIF keeps`,
    `every k-th frame above ${OUTPUT_FORMATS.gif.maxFps}), --scale the size.`,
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
