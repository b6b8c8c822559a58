/**
 * What painting the medium scene's lines costs on this machine, whichever way it is
 * drawn (`--only=raster`): the floor under the editor's animation frame rate.
 *
 * 1. Skia on the CPU (@napi-rs/canvas, the rasterizer Chromium uses without a GPU):
 *    the editor's draw, then the lines alone at their widths, at 0.8 px, and as
 *    hairlines. The cost follows the pixels covered, not the number of calls.
 * 2. WebGL2 in headless Chromium (SwiftShader without a GPU): the frame's segments as
 *    two triangles each, one draw call, one colour — less than any line renderer
 *    draws (no joins, no caps) — with and without 4× multisampling.
 */
import { createCanvas } from '@napi-rs/canvas';
import { chromium } from '@playwright/test';
import { frameOf, type Frame, type World } from '../src/core/index.ts';
import { draw } from '../src/render/index.ts';
import { CHROMIUM, CHROMIUM_ARGS } from '../e2e/chromium.ts';
import { stats, type Stats } from './measure.ts';

export interface RasterFloorRow {
  way: string;
  time: Stats;
}

/** The editor's live-view tolerance (src/editor/live/paintScene.ts). */
const LIVE_TOLERANCE = 0.25;

/** Skia in Node: `n` timed draws of each way (a pixel read makes each one finish). */
export function skiaFloor(world: World, n: number): RasterFloorRow[] {
  const frame = frameOf(world);
  const { width, height } = world.scene;
  const canvas = createCanvas(width, height);
  const ctx = canvas.getContext('2d');
  const time = (f: () => void): Stats => {
    f();
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      f();
      ctx.getImageData(0, 0, 1, 1);
      out.push(performance.now() - t0);
    }
    return stats(out);
  };
  const lines = (width: (w: number) => number) => () => {
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, frame.width, frame.height);
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const layer of frame.layers) {
      for (const s of layer.strokes) {
        ctx.beginPath();
        ctx.moveTo(s.xy[0], s.xy[1]);
        for (let i = 1; i < s.count; i++) ctx.lineTo(s.xy[2 * i], s.xy[2 * i + 1]);
        ctx.strokeStyle = s.color;
        ctx.lineWidth = width(s.width[0]);
        ctx.stroke();
      }
    }
  };
  return [
    {
      way: "Skia: the editor's draw (fills, lines)",
      time: time(() => draw(ctx, frame, { tolerance: LIVE_TOLERANCE })),
    },
    { way: 'Skia: lines alone, at their widths', time: time(lines((w) => w)) },
    { way: 'Skia: lines alone, 0.8 px wide', time: time(lines(() => 0.8)) },
    // 0 would be ignored (the width stays as it was); Skia draws a sub-pixel width as a hairline.
    { way: 'Skia: lines alone, 0.01 px (hairlines)', time: time(lines(() => 0.01)) },
  ];
}

/** The frame's line segments as two triangles each, in scene px (x, y per vertex). */
function segmentTriangles(frame: Frame): Float32Array {
  const out: number[] = [];
  for (const layer of frame.layers) {
    for (const s of layer.strokes) {
      for (let i = 0; i + 1 < s.count; i++) {
        const [x1, y1, x2, y2] = [s.xy[2 * i], s.xy[2 * i + 1], s.xy[2 * i + 2], s.xy[2 * i + 3]];
        const d = Math.sqrt((x2 - x1) ** 2 + (y2 - y1) ** 2) || 1;
        const nx = (-(y2 - y1) / d) * (s.width[i] / 2);
        const ny = ((x2 - x1) / d) * (s.width[i] / 2);
        out.push(x1 + nx, y1 + ny, x1 - nx, y1 - ny, x2 + nx, y2 + ny);
        out.push(x2 + nx, y2 + ny, x1 - nx, y1 - ny, x2 - nx, y2 - ny);
      }
    }
  }
  return Float32Array.from(out);
}

/** WebGL2 in headless Chromium: `n` timed frames of the segments' triangles, per way. */
export async function webglFloor(world: World, n: number): Promise<RasterFloorRow[]> {
  const frame = frameOf(world);
  const triangles = Array.from(segmentTriangles(frame));
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  try {
    const page = await browser.newPage();
    // tsx (esbuild keepNames) wraps named functions in __name(), also those sent to the page.
    await page.addInitScript('window.__name = (f) => f;');
    await page.goto('about:blank');
    const rows: RasterFloorRow[] = [];
    for (const antialias of [false, true]) {
      const result = await page.evaluate(
        ({ triangles, width, height, antialias, n }) => {
          const canvas = document.createElement('canvas');
          canvas.width = width;
          canvas.height = height;
          document.body.append(canvas);
          const gl = canvas.getContext('webgl2', { antialias });
          if (!gl) return { error: 'no WebGL2', times: [], renderer: '', samples: 0 };
          const compile = (type: number, src: string) => {
            const sh = gl.createShader(type)!;
            gl.shaderSource(sh, src);
            gl.compileShader(sh);
            if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS))
              throw new Error(gl.getShaderInfoLog(sh) ?? '');
            return sh;
          };
          const program = gl.createProgram();
          gl.attachShader(
            program,
            compile(
              gl.VERTEX_SHADER,
              '#version 300 es\nin vec2 p; uniform vec2 s;\nvoid main() { gl_Position = vec4(p * s - 1.0, 0, 1); gl_Position.y = -gl_Position.y; }',
            ),
          );
          gl.attachShader(
            program,
            compile(
              gl.FRAGMENT_SHADER,
              '#version 300 es\nprecision mediump float; out vec4 o;\nvoid main() { o = vec4(0.2, 0.2, 0.25, 1); }',
            ),
          );
          gl.linkProgram(program);
          if (!gl.getProgramParameter(program, gl.LINK_STATUS))
            throw new Error(gl.getProgramInfoLog(program) ?? '');
          gl.useProgram(program);
          gl.uniform2f(gl.getUniformLocation(program, 's'), 2 / width, 2 / height);
          const data = Float32Array.from(triangles);
          gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
          const at = gl.getAttribLocation(program, 'p');
          gl.enableVertexAttribArray(at);
          gl.vertexAttribPointer(at, 2, gl.FLOAT, false, 8, 0);
          const pixel = new Uint8Array(4);
          const once = () => {
            const t0 = performance.now();
            gl.bufferData(gl.ARRAY_BUFFER, data, gl.DYNAMIC_DRAW);
            gl.clearColor(1, 1, 1, 1);
            gl.clear(gl.COLOR_BUFFER_BIT);
            gl.drawArrays(gl.TRIANGLES, 0, data.length / 2);
            // Reading a pixel waits for the frame to be rasterized (and resolved).
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            return performance.now() - t0;
          };
          once();
          const times: number[] = [];
          for (let i = 0; i < n; i++) times.push(once());
          // What was drawn (the whole frame read once): ink, and the multisampling granted.
          const all = new Uint8Array(width * height * 4);
          gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, all);
          let ink = 0;
          for (let k = 0; k < all.length; k += 4) if (all[k] < 200) ink++;
          const inked = ink > 1000;
          const samples = Number(gl.getParameter(gl.SAMPLES));
          const info = gl.getExtension('WEBGL_debug_renderer_info');
          const renderer = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
          canvas.remove();
          return { error: inked ? '' : 'nothing drawn', times, renderer, samples };
        },
        { triangles, width: frame.width, height: frame.height, antialias, n },
      );
      if (result.error) throw new Error(result.error);
      const renderer = result.renderer.includes('SwiftShader') ? 'SwiftShader' : result.renderer;
      rows.push({
        way: `WebGL2 (${renderer}): ${triangles.length / 6} triangles, ${result.samples > 0 ? `${result.samples}× MSAA` : 'no AA'}`,
        time: stats(result.times),
      });
    }
    return rows;
  } finally {
    await browser.close();
  }
}
