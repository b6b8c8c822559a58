/**
 * Issue 14: `energy-brushes import drawing.svg --out scene.json` and
 * `render scene.json --out frame.svg`, as a user runs them.
 */
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { GRASS_SCENE, runCliIn } from './support/runCli.ts';

const dir = mkdtempSync(join(tmpdir(), 'eb-import-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));
const run = (...args: string[]) => runCliIn(dir, args);

const DRAWING = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">
  <g id="sea"><path d="M10 150 q 50 -40 100 0 t 100 0" fill="none" stroke="#0af" stroke-width="4"/></g>
  <g id="sun"><circle cx="320" cy="70" r="30" fill="#fc0"/><text>sun</text></g>
</svg>`;

describe('energy-brushes import', () => {
  it('writes a scene that validates, one layer per group, and says what it skipped', async () => {
    writeFileSync(join(dir, 'drawing.svg'), DRAWING);
    const r = await run('import', 'drawing.svg', '--out', 'scene.json');
    expect(r.code).toBe(0);
    expect(r.stderr).toContain('warning: drawing.svg: 1 × text: skipped');
    expect(r.stderr).toContain('wrote scene.json: 2 layers, 2 strokes, 400×300');
    const scene = JSON.parse(readFileSync(join(dir, 'scene.json'), 'utf8'));
    expect(scene.layers.map((l: { name: string }) => l.name)).toEqual(['sea', 'sun']);
    expect((await run('validate', 'scene.json')).stdout).toBe('ok\n');
  });

  it('scales an icon-sized drawing up to a working size, and says so', async () => {
    // An emoji's size: one 80 px brush would cover it, and it would have few samples.
    writeFileSync(
      join(dir, 'emoji.svg'),
      `<svg xmlns="http://www.w3.org/2000/svg" width="128" height="128" viewBox="0 0 128 128">
        <path d="M20 100 L64 20 L108 100 Z" fill="#f43"/></svg>`,
    );
    const r = await run('import', 'emoji.svg', '--out', 'emoji.json');
    expect(r.code).toBe(0);
    expect(r.stderr).toContain('the drawing is 128×128 px, scaled to 800×800');
    expect(r.stderr).toContain('wrote emoji.json: 1 layers, 1 strokes, 800×800');
    // Rendered as it is, nothing moves: the render says so instead of a silent still.
    const still = await run('render', 'emoji.json', '--out', 'emoji.gif', '--frames', '4');
    expect(still.code).toBe(0);
    expect(still.stderr).toMatch(/warning: emoji\.json: nothing in the scene moves/);
    // A scene with a brush gets no such warning.
    writeFileSync(join(dir, 'grass.json'), JSON.stringify(GRASS_SCENE));
    const moving = await run('render', 'grass.json', '--out', 'grass.gif', '--frames', '4');
    expect(moving.stderr).not.toMatch(/nothing in the scene moves/);
  });

  it('takes a size and a sampling, and prints to stdout without --out', async () => {
    const r = await run('import', 'drawing.svg', '--width', '800', '--spacing', '3');
    expect(r.code).toBe(0);
    const scene = JSON.parse(r.stdout);
    expect([scene.width, scene.height]).toEqual([800, 600]);
    const wave = scene.layers[0].strokes[0].points as [number, number][];
    for (let i = 1; i < wave.length; i++)
      expect(
        Math.hypot(wave[i][0] - wave[i - 1][0], wave[i][1] - wave[i - 1][1]),
      ).toBeLessThanOrEqual(3.01);
  });

  it('refuses a hostile file with the reason, and an --out that is a scene without --force', async () => {
    writeFileSync(join(dir, 'bomb.svg'), '<!DOCTYPE svg [<!ENTITY a "aa">]><svg>&a;</svg>');
    const bomb = await run('import', 'bomb.svg', '--out', 'bomb.json');
    expect(bomb.code).toBe(1);
    expect(bomb.stderr).toMatch(/^bomb\.svg: not imported: it declares entities/);
    writeFileSync(join(dir, 'mine.json'), JSON.stringify(GRASS_SCENE));
    const over = await run('import', 'drawing.svg', '--out', 'mine.json');
    expect(over.code).toBe(1);
    expect(over.stderr).toContain('is an Energy Brushes scene');
    expect(JSON.parse(readFileSync(join(dir, 'mine.json'), 'utf8'))).toEqual(GRASS_SCENE);
    expect((await run('import', 'drawing.svg', '--out', 'mine.json', '--force')).code).toBe(0);
  });
});

describe('render --out frame.svg', () => {
  it('writes the last frame as SVG, which imports back to the same strokes', async () => {
    writeFileSync(join(dir, 'grass.json'), JSON.stringify(GRASS_SCENE));
    const r = await run('render', 'grass.json', '--out', 'frame.svg', '--frames', '20');
    expect(r.code).toBe(0);
    expect(r.stderr).toContain('wrote frame.svg: frame 19 as SVG, 160×120');
    const svg = readFileSync(join(dir, 'frame.svg'), 'utf8');
    expect(svg).toContain('inkscape:label="Grass"');
    // At the scene's own size: a drawing this small would otherwise be scaled up.
    const back = await run('import', 'frame.svg', '--width', '160');
    const scene = JSON.parse(back.stdout);
    expect([scene.width, scene.height]).toEqual([160, 120]);
    expect(scene.layers[0].strokes).toHaveLength(1);
    expect(scene.layers[0].strokes[0]).toMatchObject({ color: '#15803d', width: 4 });
  });
});
