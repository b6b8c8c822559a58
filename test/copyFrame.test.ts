import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { compile, frameOf, parseSceneText, step, type Scene } from '../src/core/index.ts';
import { createCanvas } from '@napi-rs/canvas';
import { draw } from '../src/render/index.ts';
import {
  copyFrame,
  drawableFrame,
  frameBuffers,
  sampleField,
} from '../src/editor/live/copyFrame.ts';

function loadExample(name: string): Scene {
  const result = parseSceneText(readFileSync(`examples/${name}.json`, 'utf8'));
  if (!result.ok) throw new Error(`examples/${name}.json does not load`);
  return result.scene;
}

describe('copyFrame', () => {
  it('keeps the frame as it was while the world steps on, triangles and all', () => {
    const world = compile(loadExample('water'));
    for (let i = 0; i < 30; i++) step(world);
    const live = frameOf(world);
    const copy = copyFrame(live);
    const before = copy.layers.map((l) => l.strokes.map((s) => Array.from(s.xy)));
    expect(copy.frame).toBe(30);
    for (let i = 0; i < 30; i++) step(world);
    // The world's arrays moved on; the copy's did not.
    expect(copy.layers.map((l) => l.strokes.map((s) => Array.from(s.xy)))).toEqual(before);
    const moved = frameOf(world).layers[0].strokes[0].xy;
    expect(Array.from(moved.subarray(0, before[0][0].length))).not.toEqual(before[0][0]);
    for (const [i, layer] of copy.layers.entries()) {
      for (const [j, s] of layer.strokes.entries()) {
        expect(s.xy.length).toBe(2 * s.count);
        expect(s.width.length).toBe(s.count);
        expect(s.triangles === null).toBe(live.layers[i].strokes[j].triangles === null);
      }
    }
  });

  it('leaves strokes out when asked, and lists each buffer once for transfer', () => {
    const world = compile(loadExample('hair'));
    const light = copyFrame(frameOf(world), false);
    expect(light.layers.every((l) => l.strokes.length === 0)).toBe(true);
    expect(light.layers.flatMap((l) => l.brushes).length).toBeGreaterThan(0);
    const full = copyFrame(frameOf(world));
    const buffers = frameBuffers(full);
    expect(new Set(buffers).size).toBe(buffers.length);
    // Packed: one buffer per element type, however many strokes (hair has 18).
    expect(full.layers.flatMap((l) => l.strokes).length).toBeGreaterThan(10);
    expect(buffers.length).toBeLessThanOrEqual(3);
    // A structured clone that transfers them succeeds (no buffer shared with the world).
    const { port1 } = new MessageChannel();
    expect(() => port1.postMessage(full, buffers as ArrayBuffer[])).not.toThrow();
    port1.close();
    expect(full.layers[0].strokes[0].xy.length).toBe(0); // moved away
  });

  it('samples the velocity field for the painter: the field view drawn from a copy is the live one', () => {
    const world = compile(loadExample('smoke'));
    for (let i = 0; i < 40; i++) step(world);
    const live = frameOf(world);
    expect(live.layers.some((l) => l.particles.length > 0)).toBe(true);
    const field = sampleField(live);
    const copy = drawableFrame(copyFrame(live), field);
    // At a cell's centre, and anywhere in the cell, the copy's field is the live one at the centre.
    const a = { x: 0, y: 0 };
    const b = { x: 0, y: 0 };
    let moving = 0;
    for (let r = 0; r < field.rows; r += 3) {
      for (let c = 0; c < field.cols; c += 3) {
        const x = (c + 0.5) * field.spacing;
        const y = (r + 0.5) * field.spacing;
        live.velocityAt(0, x, y, a);
        copy.velocityAt(0, x + 0.4 * field.spacing, y - 0.4 * field.spacing, b);
        expect(b).toEqual(a);
        if (Math.hypot(a.x, a.y) > 1e-3) moving++;
      }
    }
    expect(moving).toBeGreaterThan(0);
    // Off the grid it is still.
    copy.velocityAt(0, -5, 10, b);
    expect(b).toEqual({ x: 0, y: 0 });
    const paint = (frame: typeof live) => {
      const canvas = createCanvas(live.width, live.height);
      draw(canvas.getContext('2d'), frame, { showField: true });
      return canvas.getContext('2d').getImageData(0, 0, live.width, live.height).data;
    };
    const fromCopy = paint(copy);
    expect(Buffer.from(fromCopy).equals(Buffer.from(paint(live)))).toBe(true);
    // Without the samples, no arrows: the pictures differ.
    expect(Buffer.from(paint(drawableFrame(copyFrame(live)))).equals(Buffer.from(fromCopy))).toBe(
      false,
    );
  });
});
