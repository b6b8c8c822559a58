import { describe, expect, it } from 'vitest';
import { drawsAnything } from '../src/editor/canvas/drawsAnything.ts';

/** A context that logs every call and property set made on it. */
function loggingContext(): { ctx: CanvasRenderingContext2D; log: string[] } {
  const log: string[] = [];
  const target: Record<string, unknown> = {
    lineWidth: 1,
    canvas: { width: 100, height: 50 },
    measureText: (text: string) => ({ width: text.length * 7 }),
    getTransform: () => ({ a: 2 }),
  };
  const ctx = new Proxy(target, {
    get(t, key) {
      if (key in t) return t[key as string];
      return (...args: unknown[]) => log.push(`${String(key)}(${args.length})`);
    },
    set(t, key, value) {
      log.push(`${String(key)}=${String(value)}`);
      t[key as string] = value;
      return true;
    },
  }) as unknown as CanvasRenderingContext2D;
  return { ctx, log };
}

describe('drawsAnything', () => {
  it('is false for paths, transforms and styles that are never filled or stroked', () => {
    const { ctx, log } = loggingContext();
    const drew = drawsAnything(ctx, (c) => {
      c.save();
      c.setTransform(2, 0, 0, 2, 0, 0);
      c.lineWidth = 3;
      c.beginPath();
      c.moveTo(0, 0);
      c.lineTo(10, 10);
      c.restore();
    });
    expect(drew).toBe(false);
    // Nothing reached the real context.
    expect(log).toEqual([]);
  });

  it('is true for each call that puts pixels down, which it does not make', () => {
    for (const call of [
      (c: CanvasRenderingContext2D) => c.stroke(),
      (c: CanvasRenderingContext2D) => c.fill(),
      (c: CanvasRenderingContext2D) => c.fillRect(0, 0, 1, 1),
      (c: CanvasRenderingContext2D) => c.strokeRect(0, 0, 1, 1),
      (c: CanvasRenderingContext2D) => c.fillText('a', 0, 0),
      (c: CanvasRenderingContext2D) => c.strokeText('a', 0, 0),
    ]) {
      const { ctx, log } = loggingContext();
      expect(drawsAnything(ctx, call)).toBe(true);
      expect(log).toEqual([]);
    }
  });

  it('reads a style back as the drawing set it, and leaves the real one as it was', () => {
    const { ctx, log } = loggingContext();
    let seen: unknown = null;
    drawsAnything(ctx, (c) => {
      c.lineWidth = 5;
      seen = c.lineWidth;
    });
    expect(seen).toBe(5);
    expect(ctx.lineWidth).toBe(1);
    expect(log).toEqual([]);
  });

  it('answers queries from the real context: a tool can measure before it draws', () => {
    const { ctx } = loggingContext();
    let width = 0;
    let canvasWidth = 0;
    const drew = drawsAnything(ctx, (c) => {
      width = c.measureText('abc').width;
      canvasWidth = c.canvas.width;
      if (width > 100) c.fillText('abc', 0, 0);
    });
    expect([drew, width, canvasWidth]).toEqual([false, 21, 100]);
  });
});
