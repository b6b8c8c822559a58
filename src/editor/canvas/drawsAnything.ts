/**
 * Whether `draw` would put anything on `ctx`: it runs against a stand-in that reads
 * from the real context and answers its queries (measureText, getTransform, …) but
 * draws nothing and changes none of its state. A style set is read back as set, from
 * the stand-in: code that sets a colour and reads it back sees its own. The overlay
 * canvas uses it to leave a blank overlay untouched: even a clear makes the page hand
 * the canvas over and composite it again, a few ms a frame of a 2-core machine's time
 * while a scene plays.
 */
export function drawsAnything(
  ctx: CanvasRenderingContext2D,
  draw: (ctx: CanvasRenderingContext2D) => void,
): boolean {
  let drew = false;
  // Styles, widths, fonts set by `draw`: kept here, and read back from here.
  const set = new Map<string | symbol, unknown>();
  const dryRun = new Proxy(ctx, {
    get(target, key) {
      if (typeof key === 'string' && DRAWING.has(key)) {
        return () => {
          drew = true;
        };
      }
      if (typeof key === 'string' && STATE.has(key)) return () => {};
      if (set.has(key)) return set.get(key);
      const value = Reflect.get(target, key, target) as unknown;
      return typeof value === 'function' ? (value as () => unknown).bind(target) : value;
    },
    set(_target, key, value) {
      set.set(key, value);
      return true;
    },
  });
  draw(dryRun);
  return drew;
}

/** The calls that put pixels on a canvas. */
const DRAWING = new Set([
  'fill',
  'stroke',
  'fillRect',
  'strokeRect',
  'fillText',
  'strokeText',
  'drawImage',
  'putImageData',
  'drawFocusIfNeeded',
]);

/** The calls that change a context's state (path, transform, clip, stack): dropped. */
const STATE = new Set([
  'save',
  'restore',
  'reset',
  'clip',
  'beginPath',
  'closePath',
  'moveTo',
  'lineTo',
  'arc',
  'arcTo',
  'ellipse',
  'rect',
  'roundRect',
  'bezierCurveTo',
  'quadraticCurveTo',
  'setTransform',
  'resetTransform',
  'transform',
  'translate',
  'rotate',
  'scale',
  'setLineDash',
  'clearRect',
]);
