import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { printable } from '../core/format/printable.ts';
import type { Io } from './Io.ts';
import { SCENE_LIMITS } from '../core/format/sceneLimits.ts';
import {
  joinNegativeValues,
  parseIntegerFlag,
  parsePositiveFlag,
  parseRangeFlag,
} from './parseFlags.ts';
import { COMMAND_USAGE, usage, type CommandName } from './usage.ts';
import { UserError } from './UserError.ts';

const OPTIONS = {
  help: { type: 'boolean', short: 'h' },
  version: { type: 'boolean', short: 'v' },
  debug: { type: 'boolean' },
  frames: { type: 'string' },
  every: { type: 'string' },
  out: { type: 'string', short: 'o' },
  fps: { type: 'string' },
  scale: { type: 'string' },
  loop: { type: 'boolean' },
  force: { type: 'boolean' },
  width: { type: 'string' },
  height: { type: 'string' },
  spacing: { type: 'string' },
  threads: { type: 'string' },
} as const;

type OptionName = keyof typeof OPTIONS;

/** The options each command takes, beyond help/version/debug. */
const COMMAND_OPTIONS: Record<CommandName, readonly OptionName[]> = {
  validate: [],
  simulate: ['frames', 'every', 'out', 'force'],
  render: ['out', 'frames', 'fps', 'scale', 'loop', 'force', 'threads'],
  examples: [],
  import: ['out', 'width', 'height', 'spacing', 'force'],
};

const VALUE_FLAGS = new Set(
  Object.entries(OPTIONS).flatMap(([name, o]) =>
    o.type === 'string' ? [`--${name}`, ...('short' in o ? [`-${o.short}`] : [])] : [],
  ),
);

/**
 * Runs the command line and returns the exit code: 0 done, 1 a user's mistake
 * (its lines on stderr), 2 an internal error (a short message; the stack with
 * --debug or EB_DEBUG=1).
 */
export async function runCli(argv: readonly string[], io: Io): Promise<number> {
  const debug = argv.includes('--debug') || io.env.EB_DEBUG === '1';
  try {
    await dispatch(argv, io);
    return 0;
  } catch (e) {
    // The reader went away (`… | head`): not an error, there is just no one to tell.
    if ((e as { code?: unknown } | null)?.code === 'EPIPE') return 0;
    if (e instanceof UserError) {
      // Messages quote the user's file and arguments: never raw control characters.
      for (const line of e.lines) io.stderr.write(`${printable(line)}\n`);
      return 1;
    }
    if (debug) {
      io.stderr.write(`energy-brushes: internal error\n${(e as Error)?.stack ?? String(e)}\n`);
    } else {
      const message = e instanceof Error ? e.message : String(e);
      io.stderr.write(
        `energy-brushes: internal error: ${printable(message.split('\n')[0])} (run with --debug for details)\n`,
      );
    }
    return 2;
  }
}

async function dispatch(argv: readonly string[], io: Io): Promise<void> {
  let parsed;
  try {
    parsed = parseArgs({
      args: joinNegativeValues(argv, VALUE_FLAGS),
      options: OPTIONS,
      allowPositionals: true,
      strict: true,
    });
  } catch (e) {
    throw new UserError(`energy-brushes: ${argumentError(e)}; see --help`);
  }
  const { values, positionals } = parsed;
  // `energy-brushes help [COMMAND]` reads as naturally as --help.
  if (positionals[0] === 'help') {
    positionals.shift();
    values.help = true;
  }
  const [name, ...rest] = positionals;

  if (values.version) {
    io.stdout.write(`${version()}\n`);
    return;
  }
  if (name !== undefined && !isCommand(name)) {
    throw new UserError(
      `energy-brushes: unknown command '${name}' (commands: ${Object.keys(COMMAND_USAGE).join(', ')})`,
    );
  }
  if (values.help) {
    io.stdout.write(usage(name));
    return;
  }
  if (name === undefined) {
    throw new UserError(
      `energy-brushes: missing command (${Object.keys(COMMAND_USAGE).join(', ')}); see --help`,
    );
  }

  for (const option of Object.keys(values) as OptionName[]) {
    if (['help', 'version', 'debug'].includes(option)) continue;
    if (!COMMAND_OPTIONS[name].includes(option)) {
      throw new UserError(
        `energy-brushes ${name}: no option --${option}; usage: ${COMMAND_USAGE[name]}`,
      );
    }
  }
  const file = (): string => {
    if (rest.length === 0)
      throw new UserError(`energy-brushes ${name}: missing FILE; usage: ${COMMAND_USAGE[name]}`);
    if (rest.length > 1) {
      throw new UserError(
        `energy-brushes ${name}: unexpected argument '${rest[1]}'; usage: ${COMMAND_USAGE[name]}`,
      );
    }
    return rest[0];
  };

  // Commands load on demand: render pulls in the canvas, the encoders and their
  // native addons, which `validate` or `--help` should not wait for.
  switch (name) {
    case 'validate': {
      const { validate } = await import('./commands/validate.ts');
      return validate(io, file());
    }
    case 'simulate': {
      const path = file();
      if (values.frames === undefined) {
        throw new UserError(
          `energy-brushes simulate: --frames N is required; usage: ${COMMAND_USAGE.simulate}`,
        );
      }
      const { simulate } = await import('./commands/simulate.ts');
      return simulate(io, path, {
        frames: parseIntegerFlag('frames', values.frames, 0),
        every: values.every === undefined ? 1 : parseIntegerFlag('every', values.every, 1),
        out: values.out ?? null,
        force: values.force === true,
      });
    }
    case 'render': {
      const path = file();
      if (values.out === undefined) {
        throw new UserError(
          `energy-brushes render: --out OUT is required; usage: ${COMMAND_USAGE.render}`,
        );
      }
      const { render } = await import('./commands/render.ts');
      const { defaultThreads } = await import('./renderPipeline.ts');
      return render(io, path, {
        out: values.out,
        frames: values.frames === undefined ? null : parseIntegerFlag('frames', values.frames, 1),
        fps:
          values.fps === undefined
            ? null
            : parseRangeFlag('fps', values.fps, SCENE_LIMITS.minFps, SCENE_LIMITS.maxFps),
        scale: values.scale === undefined ? 1 : parsePositiveFlag('scale', values.scale, 16),
        loop: values.loop === true,
        force: values.force === true,
        threads:
          values.threads === undefined
            ? defaultThreads()
            : parseIntegerFlag('threads', values.threads, 1, 64),
      });
    }
    case 'import': {
      const path = file();
      const { importCommand } = await import('./commands/import.ts');
      const size = (name: 'width' | 'height') => {
        const v = values[name];
        return v === undefined
          ? null
          : parseIntegerFlag(name, v, SCENE_LIMITS.minCanvasSize, SCENE_LIMITS.maxCanvasSize);
      };
      return importCommand(io, path, {
        out: values.out ?? null,
        width: size('width'),
        height: size('height'),
        spacing:
          values.spacing === undefined ? null : parsePositiveFlag('spacing', values.spacing, 1000),
        force: values.force === true,
      });
    }
    case 'examples': {
      if (rest.length > 1) {
        throw new UserError(
          `energy-brushes examples: unexpected argument '${rest[1]}'; usage: ${COMMAND_USAGE.examples}`,
        );
      }
      const { examples } = await import('./commands/examples.ts');
      return examples(io, rest[0]);
    }
  }
}

function isCommand(name: string): name is CommandName {
  return Object.hasOwn(COMMAND_USAGE, name);
}

/** util.parseArgs' messages, first sentence only (the rest is advice for programmers). */
function argumentError(e: unknown): string {
  const message = e instanceof Error ? e.message : String(e);
  const first = message.split('\n')[0];
  const unknown = /^Unknown option '([^']+)'/.exec(first);
  if (unknown) return `unknown option ${unknown[1]}`;
  // "Option '-o, --out <value>' argument missing": name the long form.
  const missing = /^Option '(?:-\w, )?(--?[\w-]+)[^']*' argument missing/.exec(first);
  if (missing) return `${missing[1]} needs a value`;
  return first.replace(/\.$/, '');
}

/**
 * The package's version, from the nearest package.json above this file: two folders
 * up from src/cli/runCli.ts, three from the bundled CLI (lib/cli/bundled/).
 */
function version(): string {
  for (let dir = new URL('./', import.meta.url); ; dir = new URL('../', dir)) {
    try {
      const pkg = JSON.parse(readFileSync(new URL('package.json', dir), 'utf8')) as {
        version: string;
      };
      return pkg.version;
    } catch (e) {
      if ((e as NodeJS.ErrnoException).code !== 'ENOENT' || dir.pathname === '/') throw e;
    }
  }
}
