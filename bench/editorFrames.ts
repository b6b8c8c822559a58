/**
 * The editor in a browser: frame rate, frame times and the input-to-paint latency of
 * a drawn stroke, in headless Chromium (`--only=editor`, and last in a full run).
 *
 * The editor (page `/`) is built to .tmp/dist-bench and served by `vite preview` on a
 * free port. For each standard scene: loaded through the store (`__ebStore`), played,
 * warmed up, then every requestAnimationFrame is recorded by an in-page script: the
 * interval between frames (rAF timestamps), and, by wrapping `__ebSim.advance` (the
 * canvas calls it first in its frame callback), the simulation's time in that frame
 * and the whole callback's (advance + draw: a microtask queued in advance runs when
 * the callback returns). The draw there is the 2D calls; rasterizing may come later,
 * inside the frame interval.
 *
 * Latency of a stroke, in the Draw tool, on the paper-size and medium scenes: the mouse
 * is pressed and moved over the canvas (Playwright, one move every ~25 ms); a
 * capture-phase `pointermove` listener on the window takes each move's event timeStamp
 * and requests an animation frame; "drawn" is that rAF callback (it runs after the
 * canvas's callback of the same frame, which drew the stroke), "painted" a
 * setTimeout(0) queued from it (runs after the frame's rendering step: an approximation
 * of the paint; the compositor's own work is not seen).
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { chromium, type Browser, type Page } from '@playwright/test';
import { formatSceneError, parseSceneText, type Scene } from '../src/core/index.ts';
import { STANDARD_SCENES } from './standardScenes.ts';
import { CHROMIUM, CHROMIUM_ARGS } from '../e2e/chromium.ts';

/** The target: p95 frame time on the medium scene. */
const FRAME_TARGET_MS = 16.7;
const OUT_DIR = '.tmp/dist-bench';
const VITE = 'node_modules/vite/bin/vite.js';
const LATENCY_SCENES = ['paper-size', 'medium'];

export interface Printer {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
  ms(v: number, unit?: boolean): string;
}

interface FrameRecord {
  /** Whether the animation ran in the scene worker. */
  worker: boolean;
  /** The page's rAF timestamp intervals, ms: the main thread's frames. */
  intervals: number[];
  /** Intervals between painted frames of the animation, ms. */
  animation: number[];
  /** Simulation time per painted frame that stepped, and paint time per painted frame. */
  sim: number[];
  paint: number[];
  /** Steps taken in all. */
  steps: number;
  /** Painted frames that were drafts (worker only). */
  drafts: number;
  elapsed: number;
}

interface LatencyRecord {
  /** Event timeStamp to the listener (the event waited this long to be dispatched). */
  dispatch: number[];
  drawn: number[];
  painted: number[];
  strokesAdded: number;
}

/** Percentile q (0–1), linear between order statistics. */
export function pct(values: readonly number[], q: number): number {
  const v = [...values].sort((a, b) => a - b);
  if (v.length === 0) return NaN;
  const x = q * (v.length - 1);
  const i = Math.floor(x);
  return i + 1 < v.length ? v[i] + (v[i + 1] - v[i]) * (x - i) : v[i];
}

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const srv = createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const addr = srv.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      srv.close(() => resolve(port));
    });
  });
}

function run(args: string[]): Promise<void> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [VITE, ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    child.stdout.on('data', (d: Buffer) => (out += d.toString()));
    child.stderr.on('data', (d: Buffer) => (out += d.toString()));
    child.on('error', reject);
    child.on('exit', (code) =>
      code === 0 ? resolve() : reject(new Error(`vite ${args[0]} failed (${code}):\n${out}`)),
    );
  });
}

async function startPreview(): Promise<{ url: string; child: ChildProcess }> {
  const port = await freePort();
  // Its own outDir, and no lock: another preview (a CI run, a test) may hold the project's.
  const child = spawn(
    process.execPath,
    [
      VITE,
      'preview',
      '--outDir',
      OUT_DIR,
      '--port',
      String(port),
      '--strictPort',
      '--host',
      '127.0.0.1',
      '--bypass-lock',
    ],
    { stdio: ['ignore', 'ignore', 'pipe'] },
  );
  let err = '';
  child.stderr?.on('data', (d: Buffer) => (err += d.toString()));
  const url = `http://127.0.0.1:${port}/`;
  for (let i = 0; i < 100; i++) {
    if (child.exitCode !== null) throw new Error(`vite preview exited:\n${err}`);
    try {
      if ((await fetch(url)).ok) return { url, child };
    } catch {
      // not listening yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  child.kill();
  throw new Error(`vite preview did not answer on ${url}:\n${err}`);
}

let built: Promise<void> | null = null;

/**
 * The site built (once per run: the editor and player sections share it), served
 * by `vite preview` on a free port, and Chromium launched; `close` stops both.
 */
export async function openSite(): Promise<{
  url: string;
  browser: Browser;
  close(): Promise<void>;
}> {
  built ??= (async () => {
    const tb = performance.now();
    await run([
      'build',
      '--outDir',
      OUT_DIR,
      '--emptyOutDir',
      '--logLevel',
      'error',
      '--bypass-lock',
    ]);
    console.log(`  built to ${OUT_DIR} in ${((performance.now() - tb) / 1000).toFixed(1)} s`);
  })();
  await built;
  const { url, child } = await startPreview();
  try {
    const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
    return {
      url,
      browser,
      async close() {
        await browser.close();
        child.kill();
      },
    };
  } catch (e) {
    child.kill();
    throw e;
  }
}

function readScene(file: string): Scene {
  const result = parseSceneText(readFileSync(new URL(`./scenes/${file}`, import.meta.url), 'utf8'));
  if (!result.ok) {
    throw new Error(
      `bench/scenes/${file} does not validate: ${result.errors.map(formatSceneError).join('; ')}`,
    );
  }
  return result.scene;
}

/** Playback qualities measured: full everywhere; draft and auto (issue 13 item 4) on medium. */
type Quality = 'full' | 'draft' | 'auto';
const DRAFT_SCENES = ['medium'];
/** Issue 13's target for the medium scene's animation with draft playback. */
const DRAFT_TARGET_MS = 33;

/** Replace the document with the scene and play it, at a playback quality. */
async function loadScene(page: Page, scene: Scene, quality: Quality): Promise<void> {
  await page.evaluate(
    ({ doc, quality }) => {
      const w = window as unknown as {
        __ebStore: { getState(): { load(d: unknown): void; set(p: object): void } };
      };
      w.__ebStore.getState().load(doc);
      w.__ebStore.getState().set({ playing: true, playbackQuality: quality });
    },
    { doc: scene as unknown, quality },
  );
}

/**
 * Warm up for `warmMs`, then record for `recordMs`: every requestAnimationFrame of
 * the page (the main thread: input, panels, the tools' overlay), and every frame of
 * the animation: in the worker, from its reports (`__ebSim.onStats`: steps, sim and
 * paint time, when it was done); on the main thread, by wrapping `__ebSim.advance`.
 */
function recordFrames(page: Page, warmMs: number, recordMs: number): Promise<FrameRecord> {
  return page.evaluate(
    ({ warmMs, recordMs }) =>
      new Promise<FrameRecord>((resolve) => {
        type Stats = { steps: number; simMs: number; paintMs: number; at: number; draft?: boolean };
        type Sim = { advance?(now: number): number; onStats?: ((s: Stats) => void) | null };
        const sim = (window as unknown as { __ebSim: Sim }).__ebSim;
        const rec: FrameRecord = {
          worker: typeof sim.advance !== 'function',
          intervals: [],
          animation: [],
          sim: [],
          paint: [],
          steps: 0,
          drafts: 0,
          elapsed: 0,
        };
        let recording = false;
        let lastPainted = -1;
        const painted = (at: number) => {
          if (lastPainted >= 0) rec.animation.push(at - lastPainted);
          lastPainted = at;
        };
        const original = sim.advance;
        if (rec.worker) {
          sim.onStats = (st) => {
            if (!recording || st.paintMs === 0) return;
            painted(st.at);
            rec.steps += st.steps;
            if (st.steps > 0) rec.sim.push(st.simMs);
            rec.paint.push(st.paintMs);
            if (st.draft) rec.drafts++;
          };
        } else if (original) {
          sim.advance = function (this: Sim, now: number): number {
            const t0 = performance.now();
            const steps = original.call(this, now);
            if (recording && steps > 0) {
              const t1 = performance.now();
              rec.sim.push(t1 - t0);
              rec.steps += steps;
              painted(t0);
              // Runs when the canvas's frame callback (advance, then paint) returns.
              queueMicrotask(() => rec.paint.push(performance.now() - t1));
            }
            return steps;
          };
        }
        setTimeout(() => {
          let last = -1;
          let start = 0;
          const onFrame = (t: number) => {
            if (last < 0) {
              start = t;
              recording = true;
            } else rec.intervals.push(t - last);
            last = t;
            if (t - start < recordMs) requestAnimationFrame(onFrame);
            else {
              recording = false;
              if (original) sim.advance = original;
              sim.onStats = null;
              rec.elapsed = t - start;
              resolve(rec);
            }
          };
          requestAnimationFrame(onFrame);
        }, warmMs);
      }),
    { warmMs, recordMs },
  );
}

/** Draw a stroke of `moves` mouse moves across the canvas; input-to-paint per move. */
async function strokeLatency(page: Page, moves: number): Promise<LatencyRecord> {
  await page.getByRole('button', { name: 'Draw', exact: true }).click();
  const box = await page.getByRole('application', { name: 'Drawing canvas' }).boundingBox();
  if (!box) throw new Error('no canvas');
  const strokes = () =>
    page.evaluate(() => {
      const w = window as unknown as {
        __ebStore: { getState(): { doc: { layers: { strokes: unknown[] }[] } } };
      };
      return w.__ebStore.getState().doc.layers.reduce((n, l) => n + l.strokes.length, 0);
    });
  const before = await strokes();
  await page.evaluate(() => {
    const w = window as unknown as { __ebLatency: Omit<LatencyRecord, 'strokesAdded'> };
    const rec = { dispatch: [] as number[], drawn: [] as number[], painted: [] as number[] };
    w.__ebLatency = rec;
    window.addEventListener(
      'pointermove',
      (e) => {
        if (e.buttons === 0) return;
        const t = e.timeStamp;
        rec.dispatch.push(performance.now() - t);
        requestAnimationFrame(() => {
          rec.drawn.push(performance.now() - t);
          setTimeout(() => rec.painted.push(performance.now() - t), 0);
        });
      },
      { capture: true },
    );
  });
  const y0 = box.y + box.height * 0.3;
  const x0 = box.x + box.width * 0.2;
  const at = (i: number): [number, number] => {
    const f = i / moves;
    return [x0 + box.width * 0.6 * f, y0 + box.height * 0.4 * Math.sin(f * Math.PI)];
  };
  await page.mouse.move(...at(0));
  await page.mouse.down();
  for (let i = 1; i <= moves; i++) {
    await page.mouse.move(...at(i));
    await page.waitForTimeout(25);
  }
  await page.mouse.up();
  await page.waitForTimeout(100);
  const rec = await page.evaluate(
    () => (window as unknown as { __ebLatency: Omit<LatencyRecord, 'strokesAdded'> }).__ebLatency,
  );
  return { ...rec, strokesAdded: (await strokes()) - before };
}

function frameNote(version: string, warmMs: number, recordMs: number): string[] {
  return [
    `Chromium ${version}, --disable-gpu (software raster); headless, no display: no vsync,`,
    "the compositor's frame timer aims at 60 Hz. Per scene and mode (the animation in workers,",
    'the default: stepped in the scene worker, painted by the painter beside it; and on the main',
    `thread, page /?worker=0): loaded through __ebStore, played, warmed up ${warmMs / 1000} s, then ${recordMs / 1000} s recorded.`,
    '"UI frame": interval between the page\'s rAF timestamps (the main thread: input, panels, the',
    'overlay of the stroke being drawn). "animation": interval between painted frames; "sim": the',
    "steps taken since the frame before (the scene's fixed step is 1/60 s, up to 4 per animation",
    'frame to catch up; in workers they go on while a frame is painted); "paint": the scene\'s',
    "paint (the painter's, or the main thread's callback after advance).",
  ];
}

function latencyNote(moves: number): string[] {
  return [
    '',
    `Stroke latency, Draw tool, the scene playing: ${moves} mouse moves ~25 ms apart, pressed. From each`,
    'pointermove\'s event timeStamp to: the capture listener ("dispatch"); the next rAF callback,',
    'after the canvas drew the stroke in that frame ("drawn"); a setTimeout(0) from it ("painted":',
    "after the frame's rendering step, an approximation of the paint). p50 / p95:",
  ];
}

/** Run the section; prints its tables and returns summary lines. */
export async function editorFrames(quick: boolean, p: Printer): Promise<string[]> {
  const warmMs = quick ? 1000 : 3000;
  const recordMs = quick ? 1500 : 5000;
  const moves = quick ? 20 : 60;
  p.heading('editor — page / in headless Chromium (vite build + preview), 1280×800 CSS px, dpr 1');
  const site = await openSite();
  const { url, browser } = site;
  const summary: string[] = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    // tsx (esbuild keepNames) wraps named functions in __name(), also those sent to the page.
    await page.addInitScript('window.__name = (f) => f;');
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    for (const line of frameNote(browser.version(), warmMs, recordMs)) console.log(`  ${line}`);
    let mediumVerdict = '';
    const rows: string[][] = [];
    const latRows: string[][] = [];
    const draftRows: string[][] = [];
    const cell = (v: number[]) => `${p.ms(pct(v, 0.5))} / ${p.ms(pct(v, 0.95))}`;
    for (const worker of [true, false]) {
      await page.goto(worker ? url : `${url}?worker=0`);
      await page.waitForFunction(() => '__ebSim' in window && '__ebStore' in window);
      const mode = worker ? 'worker' : 'main thread';
      for (const s of STANDARD_SCENES) {
        // The worker paints drafts; the main thread's canvas is always at full quality.
        const drafted: Quality[] = worker && DRAFT_SCENES.includes(s.name) ? ['draft', 'auto'] : [];
        for (const quality of drafted) {
          await loadScene(page, readScene(s.file), quality);
          const r = await recordFrames(page, warmMs, recordMs);
          const animP95 = pct(r.animation, 0.95);
          const verdict =
            animP95 <= DRAFT_TARGET_MS
              ? `met (${animP95.toFixed(2)} ms)`
              : `MISSED ×${(animP95 / DRAFT_TARGET_MS).toFixed(2)} (${animP95.toFixed(2)} ms)`;
          draftRows.push([
            s.name,
            quality,
            ((1000 * (r.animation.length + 1)) / r.elapsed).toFixed(1),
            `${p.ms(pct(r.animation, 0.5))} / ${p.ms(animP95)}`,
            cell(r.paint),
            `${r.drafts} of ${r.paint.length}`,
          ]);
          summary.push(
            `editor ${s.name} (worker, ${quality} playback) animation frame p95 ${p.ms(animP95)} ${verdict}; target ≤ ${DRAFT_TARGET_MS} ms`,
          );
        }
        await loadScene(page, readScene(s.file), 'full');
        const r = await recordFrames(page, warmMs, recordMs);
        if (r.worker !== worker) throw new Error(`the page ran the ${mode} mode wrongly`);
        const uiP95 = pct(r.intervals, 0.95);
        const animP95 = pct(r.animation, 0.95);
        rows.push([
          s.name,
          mode,
          `${p.ms(pct(r.intervals, 0.5))} / ${p.ms(uiP95)}`,
          ((1000 * (r.animation.length + 1)) / r.elapsed).toFixed(1),
          `${p.ms(pct(r.animation, 0.5))} / ${p.ms(animP95)}`,
          ((1000 * r.steps) / r.elapsed).toFixed(1),
          cell(r.sim),
          cell(r.paint),
        ]);
        if (s.name === 'medium') {
          // Two decimals: a p95 of 16.72 ms (rAF timestamps jitter around 1/60 s) is a miss
          // by a hair, which a rounded 16.7 would hide.
          const verdict = (v: number) =>
            v <= FRAME_TARGET_MS
              ? `met (${v.toFixed(2)} ms)`
              : `MISSED ×${(v / FRAME_TARGET_MS).toFixed(2)} (${v.toFixed(2)} ms)`;
          const line = `UI frame p95 ${p.ms(uiP95)} ${verdict(uiP95)}; animation frame p95 ${p.ms(animP95)} ${verdict(animP95)}`;
          if (worker) mediumVerdict = line;
          summary.push(`editor medium (${mode}) ${line}; target ≤ ${FRAME_TARGET_MS} ms`);
        }
        if (LATENCY_SCENES.includes(s.name)) {
          const l = await strokeLatency(page, moves);
          latRows.push([
            s.name,
            mode,
            `${l.painted.length} (stroke ${l.strokesAdded === 1 ? 'added' : 'NOT added'})`,
            cell(l.dispatch),
            cell(l.drawn),
            cell(l.painted),
          ]);
          summary.push(
            `editor ${s.name} (${mode}) stroke input→painted p95 ${p.ms(pct(l.painted, 0.95))}`,
          );
        }
      }
    }
    p.printTable(
      [
        'scene',
        'mode',
        'UI frame p50 / p95',
        'anim fps',
        'animation p50 / p95',
        'steps/s',
        'sim p50 / p95',
        'paint p50 / p95',
      ],
      rows,
    );
    if (mediumVerdict)
      console.log(`  target p95 ≤ ${FRAME_TARGET_MS} ms, medium, worker: ${mediumVerdict}`);
    console.log(
      `  Playback quality (the timeline's; the rows above are at Full): Draft paints at half resolution while playing; Auto turns to it when paints miss the budget. Target: medium animation p95 ≤ ${DRAFT_TARGET_MS} ms with draft.`,
    );
    p.printTable(
      ['scene', 'quality', 'anim fps', 'animation p50 / p95', 'paint p50 / p95', 'drafts'],
      draftRows,
    );
    for (const line of latencyNote(moves)) console.log(`  ${line}`);
    p.printTable(['scene', 'mode', 'moves', 'dispatch', 'drawn', 'painted'], latRows);
    if (errors.length > 0) console.log(`  page errors: ${errors.slice(0, 3).join(' | ')}`);
  } finally {
    await site.close();
  }
  return summary;
}
