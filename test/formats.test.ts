/**
 * The table of output formats (src/export/formats.ts) and what derives from it: the
 * command line's --out, its messages and help, and the editor's dialog options.
 */
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { outputKind } from '../src/cli/outputKind.ts';
import { usage } from '../src/cli/usage.ts';
import {
  FORMAT_ORDER,
  FORMATS,
  defaultSettings,
  frameRates,
} from '../src/editor/export/exportSettings.ts';
import {
  formatFrameStep,
  isAnimated,
  OUTPUT_FORMAT_IDS,
  OUTPUT_FORMATS,
} from '../src/export/formats.ts';

describe('the table of output formats', () => {
  it('gives render --out one format per ending, and a folder for the PNG sequence', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'eb-formats-'));
    for (const f of OUTPUT_FORMAT_IDS) {
      const { cliOut } = OUTPUT_FORMATS[f];
      const out = cliOut === 'folder' ? join(dir, 'frames/') : join(dir, `out${cliOut}`);
      expect(await outputKind(out)).toBe(f);
    }
    expect(await outputKind(dir)).toBe('png-sequence');
    expect(await outputKind(join(dir, 'OUT.GIF'))).toBe('gif');
  });

  it('names every file ending in the refusal of an unknown one', async () => {
    const refusal = await outputKind('movie.avi').then(
      () => '',
      (e: Error) => e.message,
    );
    expect(refusal).toBe(
      '--out movie.avi: unknown kind of output; use a .gif, .mp4, .webm, .json (Lottie), .png or .svg file, or a folder/ for a PNG sequence',
    );
  });

  it('lists every format in render --help, with the frame rate a GIF keeps to', () => {
    const help = usage('render');
    for (const f of OUTPUT_FORMAT_IDS) {
      const { cliOut, cliHelp } = OUTPUT_FORMATS[f];
      expect(help).toMatch(new RegExp(`^  ${cliOut === 'folder' ? 'folder/' : cliOut} +\\S`, 'm'));
      expect(help.replace(/\s+/g, ' ')).toContain(cliHelp);
    }
    expect(help).toContain('every k-th frame above 50)');
    expect(help).toContain('--fps sets the playback rate, 1 to 240');
  });

  it('keeps every k-th frame where a format plays slower than the output', () => {
    expect(formatFrameStep('gif', 60)).toBe(2);
    expect(formatFrameStep('gif', 50)).toBe(1);
    expect(formatFrameStep('gif', 120)).toBe(3);
    for (const f of OUTPUT_FORMAT_IDS.filter((f) => f !== 'gif'))
      expect(formatFrameStep(f, 240)).toBe(1);
  });

  it('says which formats are animations, and nothing else is', () => {
    expect(OUTPUT_FORMAT_IDS.filter(isAnimated)).toEqual([
      'gif',
      'mp4',
      'webm',
      'png-sequence',
      'lottie',
    ]);
    expect(isAnimated('scene')).toBe(false);
    expect(isAnimated('toString')).toBe(false);
  });

  it('is what the export dialog offers, in its order, with the scene file last', () => {
    expect(FORMAT_ORDER).toEqual([...OUTPUT_FORMAT_IDS, 'scene']);
    for (const f of OUTPUT_FORMAT_IDS) expect(FORMATS[f]).toBe(OUTPUT_FORMATS[f]);
    expect(defaultSettings({ background: '#fff', fps: 60 }).frameStep).toBe(2);
    expect(frameRates(60, FORMATS.gif.maxFps).map((r) => r.fps)).toEqual([
      30,
      20,
      15,
      12,
      10,
      60 / 7,
      7.5,
      60 / 9,
      6,
      60 / 11,
      5,
    ]);
  });
});
