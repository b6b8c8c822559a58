/**
 * The export dialog's decisions, outside React (src/editor/export/exportChoices.ts):
 * how settings stay valid and are remembered, which formats are off, the still
 * warning, and which export runs for which format.
 */
import { beforeEach, describe, expect, it } from 'vitest';
import { BARELY_MOVES } from '../src/clip/measureMotion.ts';
import {
  changeSettings,
  clampScale,
  clampSeconds,
  exportAction,
  exportSummary,
  forgetSettings,
  formatUnavailable,
  hasPictureSize,
  loopChosen,
  openingSettings,
  primaryLabel,
  scaleForSide,
  stillWarning,
  toHex,
  transparencyNote,
} from '../src/editor/export/exportChoices.ts';
import {
  FORMAT_ORDER,
  MAX_EXPORT_SIDE,
  MAX_SECONDS,
  defaultSettings,
} from '../src/editor/export/exportSettings.ts';
import type { VideoSupport } from '../src/editor/export/probeVideoSupport.ts';

const doc = { width: 800, height: 600, fps: 60, background: '#ffffff' };
const clip = {
  fileName: 'waves.json',
  seconds: 3,
  start: 30,
  video: null,
  width: 400,
  height: 300,
  frames: 90,
};

beforeEach(() => forgetSettings());

describe('settings', () => {
  it('open as the defaults, then as they were last left, the loop only once it was set', () => {
    expect(openingSettings(doc)).toEqual(defaultSettings(doc));
    changeSettings(openingSettings(doc), { scale: 1 }, doc.fps);
    expect(openingSettings(doc).scale).toBe(1);
    expect(loopChosen()).toBe(false);
    changeSettings(openingSettings(doc), { loop: false }, doc.fps);
    expect(loopChosen()).toBe(true);
    expect(openingSettings(doc).loop).toBe(false);
  });

  it('take the fastest frame rate a new format plays when the old one is too fast', () => {
    const mp4 = changeSettings(openingSettings(doc), { format: 'mp4', frameStep: 1 }, 60);
    expect(mp4.frameStep).toBe(1);
    // 60 fps is above a GIF's 50: every 2nd frame, 30 fps.
    expect(changeSettings(mp4, { format: 'gif' }, 60).frameStep).toBe(2);
    // A rate the format plays is kept.
    expect(changeSettings(mp4, { format: 'gif', frameStep: 3 }, 60).frameStep).toBe(3);
  });

  it('keep the size within 1 px and MAX_EXPORT_SIDE a side, and the duration within 0.1 s and MAX_SECONDS', () => {
    expect(clampScale(100, doc)).toBe(MAX_EXPORT_SIDE / 800);
    expect(clampScale(0, doc)).toBe(1 / 800);
    expect(scaleForSide(400, doc.width, doc)).toBe(0.5);
    expect(scaleForSide(300, doc.height, doc)).toBe(0.5);
    expect(scaleForSide(0, doc.width, doc)).toBeNull();
    expect(scaleForSide(NaN, doc.width, doc)).toBeNull();
    expect(clampSeconds(0)).toBe(0.1);
    expect(clampSeconds(1e9)).toBe(MAX_SECONDS);
  });
});

describe('formats', () => {
  it('turns video off while the encoders are asked, and where this browser has none', () => {
    const none: VideoSupport = { codec: null, reason: 'no H.264', warning: null };
    const vp9: VideoSupport = { codec: 'vp9', reason: null, warning: null };
    expect(formatUnavailable('mp4', null)).toMatch(/Checking/);
    expect(formatUnavailable('mp4', { mp4: none, webm: vp9 })).toBe('no H.264');
    expect(formatUnavailable('webm', { mp4: none, webm: vp9 })).toBeNull();
    for (const f of FORMAT_ORDER.filter((f) => f !== 'mp4' && f !== 'webm'))
      expect(formatUnavailable(f, null)).toBeNull();
  });

  it('gives each format its button, summary and notes', () => {
    expect(FORMAT_ORDER.map(primaryLabel)).toEqual([
      'Export GIF',
      'Export MP4',
      'Export WebM',
      'Export PNG sequence',
      'Export Lottie',
      'Export PNG',
      'Export SVG',
      'Save scene file',
    ]);
    expect(FORMAT_ORDER.filter(hasPictureSize)).not.toContain('svg');
    expect(FORMAT_ORDER.filter(hasPictureSize)).not.toContain('scene');
    const out = { width: 400, height: 300, frames: 60, fps: 30 };
    expect(exportSummary('gif', doc, out)).toBe('60 frames · 400 × 300 px · 30 fps · 2.00 s');
    expect(exportSummary('png', doc, out)).toBe('400 × 300 px');
    expect(exportSummary('svg', doc, out)).toMatch(/^800 × 600 px, vector/);
    expect(transparencyNote('mp4')).toBe(
      'MP4 has no transparency: the background colour is painted.',
    );
  });
});

describe('the still warning', () => {
  const still = BARELY_MOVES / 2;
  const moving = BARELY_MOVES * 2;

  it('is none while measuring, for a still format, or for a clip that moves', () => {
    expect(stillWarning(true, false, null, null)).toBeNull();
    expect(stillWarning(false, false, still, still)).toBeNull();
    expect(stillWarning(true, false, still, moving)).toBeNull();
    expect(stillWarning(true, true, moving, still)).toBeNull();
  });

  it('says a loop has settled when the clip from frame 0 moves, else that the clip is still', () => {
    expect(stillWarning(true, true, still, moving)).toMatch(/^This loop barely moves/);
    expect(stillWarning(true, true, still, still)).toMatch(/^This clip barely moves/);
    expect(stillWarning(true, false, moving, still)).toMatch(/^This clip barely moves/);
  });
});

describe('the export action', () => {
  it('saves the scene file, or the frame on the canvas named after its number', () => {
    const s = openingSettings(doc);
    expect(exportAction({ ...s, format: 'scene' }, clip)).toEqual({ kind: 'save-scene' });
    const png = exportAction({ ...s, format: 'png' }, clip);
    expect(png.kind === 'current-frame' && png.fileName(42)).toBe('waves-frame-0042.png');
    const svg = exportAction({ ...s, format: 'svg' }, { ...clip, fileName: null });
    expect(svg.kind === 'current-frame' && svg.fileName(7)).toBe('energy-brushes-frame-0007.svg');
  });

  it('renders an animation in the worker with the clip shown, the codec found, a -loop name', () => {
    const s = { ...openingSettings(doc), videoCodec: 'stale' };
    const gif = exportAction({ ...s, format: 'gif', loop: true }, clip);
    expect(gif).toEqual({
      kind: 'animation',
      settings: { ...s, format: 'gif', loop: true, seconds: 3, start: 30, videoCodec: null },
      fileBase: 'waves-loop',
      title: 'GIF · 400 × 300 · 90 frames',
    });
    const vp9: VideoSupport = { codec: 'vp9', reason: null, warning: null };
    const webm = exportAction(
      { ...s, format: 'webm', loop: false },
      { ...clip, video: { mp4: vp9, webm: vp9 } },
    );
    expect(webm.kind === 'animation' && [webm.settings.videoCodec, webm.fileBase]).toEqual([
      'vp9',
      'waves',
    ]);
  });
});

describe('toHex', () => {
  it('gives the colour field #rrggbb, black for what it cannot show', () => {
    expect(toHex('#ABCDEF')).toBe('#abcdef');
    expect(toHex('#abc')).toBe('#aabbcc');
    expect(toHex('red')).toBe('#000000');
  });
});
