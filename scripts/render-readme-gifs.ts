/**
 * The README's gallery: each bundled example rendered by the command line's
 * `render` (the same code as `npx energy-brushes render`) into docs/media/NAME.gif,
 * from frame 0, so each GIF shows the drawn strokes and then what the brushes do to
 * them. `npx tsx scripts/render-readme-gifs.ts [name …]`; about a minute for all.
 */
import { readdirSync, statSync } from 'node:fs';
import { runCli } from '../src/cli/runCli.ts';

const OUT_DIR = 'docs/media';
/** 800×600 examples → 360×270 GIFs. */
const SCALE = 0.45;
/** Frames at the scene's 60 fps (the GIF keeps every 2nd, playing at 30 fps). */
const DEFAULT_FRAMES = 180;
/** Examples whose motion takes longer to develop. */
const FRAMES: Record<string, number> = { smoke: 240, hair: 240, banner: 300 };

const wanted = process.argv.slice(2);
const names = readdirSync('examples')
  .filter((f) => f.endsWith('.json'))
  .map((f) => f.slice(0, -'.json'.length))
  .filter((n) => wanted.length === 0 || wanted.includes(n))
  .sort();

let total = 0;
for (const name of names) {
  const out = `${OUT_DIR}/${name}.gif`;
  const frames = FRAMES[name] ?? DEFAULT_FRAMES;
  const args = ['render', `examples/${name}.json`, '--out', out];
  args.push('--frames', String(frames), '--scale', String(SCALE));
  console.log(`npx energy-brushes ${args.join(' ')}`);
  const code = await runCli(args, { stdout: process.stdout, stderr: process.stderr, env: {} });
  if (code !== 0) process.exit(code);
  total += statSync(out).size;
}
console.log(`${names.length} GIFs, ${(total / 1e6).toFixed(2)} MB in all`);
