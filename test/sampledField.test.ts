import { createCanvas } from '@napi-rs/canvas';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { compile, frameOf, parseSceneText, step, type Scene } from '../src/core/index.ts';
import { copyFrame, drawableFrame } from '../src/editor/live/copyFrame.ts';
import { sampleField, sampledVelocityAt } from '../src/editor/live/sampledField.ts';
import { draw } from '../src/render/index.ts';

function loadExample(name: string): Scene {
  const result = parseSceneText(readFileSync(`examples/${name}.json`, 'utf8'));
  if (!result.ok) throw new Error(`examples/${name}.json does not load`);
  return result.scene;
}

/** The field view alone (no strokes, no fills), as the editor's paint worker draws it. */
function fieldPixels(frame: Parameters<typeof draw>[1], spacing?: number): Uint8ClampedArray {
  const canvas = createCanvas(frame.width, frame.height);
  const ctx = canvas.getContext('2d');
  const empty = { ...frame, layers: frame.layers.map((l) => ({ ...l, strokes: [] })) };
  draw(ctx as never, empty, { showField: true, showFill: false, fieldSpacing: spacing });
  return ctx.getImageData(0, 0, frame.width, frame.height).data;
}

describe('sampleField', () => {
  const world = compile(loadExample('water'));
  for (let i = 0; i < 40; i++) step(world);
  const live = frameOf(world);

  it('reads the live field at the grid centres, zero off the grid and past the layers', () => {
    const samples = sampleField(live);
    const at = sampledVelocityAt(samples);
    const a = { x: 0, y: 0 };
    const b = { x: 0, y: 0 };
    let moving = 0;
    for (let layer = 0; layer < live.layers.length; layer++) {
      for (let r = 0; r < samples.rows; r += 3) {
        for (let c = 0; c < samples.cols; c += 3) {
          const x = (c + 0.5) * samples.spacing;
          const y = (r + 0.5) * samples.spacing;
          live.velocityAt(layer, x, y, a);
          at(layer, x, y, b);
          expect(b).toEqual(a);
          if (a.x !== 0 || a.y !== 0) moving++;
        }
      }
    }
    expect(moving).toBeGreaterThan(0);
    at(0, -50, 10, b);
    expect(b).toEqual({ x: 0, y: 0 });
    at(live.layers.length, 30, 30, b);
    expect(b).toEqual({ x: 0, y: 0 });
    sampledVelocityAt(null)(0, 30, 30, b);
    expect(b).toEqual({ x: 0, y: 0 });
  });

  for (const spacing of [undefined, 17]) {
    it(`draws the same field view as the live world (spacing ${spacing ?? 'default'})`, () => {
      const copy = { ...drawableFrame(copyFrame(live)) };
      copy.velocityAt = sampledVelocityAt(sampleField(live, spacing));
      const reference = fieldPixels(live, spacing);
      const sampled = fieldPixels(copy, spacing);
      let ink = 0;
      for (let i = 3; i < reference.length; i += 4) if (reference[i - 1] !== 255) ink++;
      expect(ink).toBeGreaterThan(100);
      expect(Buffer.compare(Buffer.from(sampled), Buffer.from(reference))).toBe(0);
    });
  }
});
