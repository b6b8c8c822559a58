/**
 * The painter's logic (FramePainter) driven by hand, painting into a Skia canvas
 * (@napi-rs/canvas) that stands for the OffscreenCanvas the editor transfers.
 */
import { createCanvas } from '@napi-rs/canvas';
import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type Scene } from '../src/core/index.ts';
import { copyFrame } from '../src/editor/live/copyFrame.ts';
import { DRAFT_SCALE } from '../src/editor/live/draftPlayback.ts';
import { FramePainter, type SceneWorkerPort } from '../src/editor/live/FramePainter.ts';
import type { FrameToPaint, FromPainter, FromWorker } from '../src/editor/live/workerMessages.ts';
import type { ScenePaint } from '../src/editor/live/paintScene.ts';
import { loadExample } from './support/examples.ts';
import { TEST_PAINT } from './support/scenePaint.ts';

const PAINT: ScenePaint = { ...TEST_PAINT, view: { zoom: 0.5, x: 0, y: 0 } };

function harness() {
  const toMain: FromWorker[] = [];
  const toScene: FromPainter[] = [];
  let clock = 0;
  const painter = new FramePainter({
    post: (m) => toMain.push(m),
    now: () => clock,
    decode: () => new Promise(() => {}),
  });
  const port: SceneWorkerPort = { postMessage: (m) => toScene.push(m), onmessage: null };
  painter.receive({ type: 'port', port: port as unknown as MessagePort });
  const canvas = createCanvas(1, 1);
  return {
    painter,
    toMain,
    toScene,
    canvas,
    attach() {
      painter.receive({ type: 'canvas', canvas: canvas as unknown as OffscreenCanvas });
    },
    frame(m: Partial<FrameToPaint> & { copy: FrameToPaint['copy'] }, ms = 0) {
      clock += ms;
      const message: FrameToPaint = {
        type: 'frame',
        frame: 0,
        steps: 0,
        simMs: 0,
        revision: 1,
        asks: 0,
        settings: null,
        needs: 'none',
        playing: false,
        fps: 60,
        field: null,
        ...m,
      };
      port.onmessage?.({ data: message } as MessageEvent<FrameToPaint>);
    },
    lastReport() {
      const m = toMain.filter((x) => x.type === 'frame').at(-1);
      if (!m || m.type !== 'frame') throw new Error('no frame reported');
      return m;
    },
  };
}

function snapshot(doc: Scene, steps: number) {
  const world = compile(doc);
  for (let i = 0; i < steps; i++) step(world);
  return copyFrame(frameOf(world));
}

describe('FramePainter (the painter worker)', () => {
  it('paints each frame it is sent, says what the canvas shows, and asks for the next', () => {
    const h = harness();
    h.attach();
    expect(h.toScene).toEqual([{ type: 'again' }]);
    const doc = loadExample('flag');
    h.frame({
      copy: snapshot(doc, 10),
      frame: 10,
      revision: 3,
      settings: { id: 7, width: 320, height: 180, paint: PAINT },
    });
    expect(h.canvas.width).toBe(320);
    expect(h.canvas.height).toBe(180);
    const report = h.lastReport();
    expect(report).toMatchObject({ frame: 10, revision: 3, paintId: 7, draft: false, copy: null });
    expect(h.toScene.at(-1)).toEqual({ type: 'painted' });
    // Something was drawn: not every pixel is the pasteboard's.
    const pixels = h.canvas.getContext('2d').getImageData(0, 0, 320, 180).data;
    const first = pixels.slice(0, 4).join();
    let differing = 0;
    for (let i = 0; i < pixels.length; i += 4)
      if (pixels.slice(i, i + 4).join() !== first) differing++;
    expect(differing).toBeGreaterThan(1000);
  });

  it('passes the copy on as the tools need it: none, the brushes only, or all', () => {
    const h = harness();
    h.attach();
    const copy = () => snapshot(loadExample('smoke'), 5);
    const settings = { id: 1, width: 64, height: 36, paint: PAINT };
    h.frame({ copy: copy(), settings, needs: 'none' });
    expect(h.lastReport().copy).toBeNull();
    h.frame({ copy: copy(), needs: 'brushes' });
    const brushes = h.lastReport().copy!;
    expect(brushes.layers.every((l) => l.strokes.length === 0)).toBe(true);
    expect(brushes.layers.some((l) => l.brushes.length > 0)).toBe(true);
    h.frame({ copy: copy(), needs: 'all' });
    expect(h.lastReport().copy!.layers.some((l) => l.strokes.length > 0)).toBe(true);
  });

  it('without a canvas reports the frame as not shown, and still asks for the next', () => {
    const h = harness();
    h.frame({ copy: snapshot(loadExample('smoke'), 1), revision: 2, settings: null });
    expect(h.lastReport()).toMatchObject({ revision: 0, paintId: 0, paintMs: 0 });
    expect(h.toScene).toEqual([{ type: 'painted' }]);
  });

  it('reports a failed paint and asks for the next frame all the same', () => {
    const h = harness();
    h.attach();
    const broken = snapshot(loadExample('smoke'), 1);
    (broken as unknown as { layers: unknown }).layers = null;
    h.frame({ copy: broken, settings: { id: 1, width: 64, height: 36, paint: PAINT } });
    expect(h.toMain.at(-1)?.type).toBe('error');
    expect(h.toScene.at(-1)).toEqual({ type: 'painted' });
  });

  it('paints a draft at DRAFT_SCALE when asked, and full size when paused', () => {
    const h = harness();
    h.attach();
    const doc = loadExample('smoke');
    const paint = { ...PAINT, quality: 'draft' as const };
    h.frame({
      copy: snapshot(doc, 1),
      playing: true,
      settings: { id: 1, width: 400, height: 200, paint },
    });
    expect(h.lastReport().draft).toBe(true);
    expect(h.canvas.width).toBe(400 * DRAFT_SCALE);
    h.frame({ copy: snapshot(doc, 2), playing: false }, 16);
    expect(h.lastReport().draft).toBe(false);
    expect(h.canvas.width).toBe(400);
  });
});
