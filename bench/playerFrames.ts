/**
 * The embeddable player in a browser: frame times of `<energy-brushes-player>` on
 * each bundled example, in headless Chromium (`--only=player`, last in a full run).
 *
 * The site is built to .tmp/dist-bench and served as for the editor's section
 * (editorFrames.ts's helpers). On /demo.html (which defines the element) the page is
 * emptied and one player, 800 CSS px wide at dpr 1 (the examples' own 800×600), gets
 * each example by `load(doc)` and plays it. `requestAnimationFrame` is wrapped before
 * the player exists, so each of its frame callbacks is timed: its steps (the `frame`
 * property before and after) and the callback's time, step + draw (the JS side of the
 * draw; rasterizing comes later, inside the frame interval). Frame intervals are the
 * rAF timestamps of a separate, unwrapped callback.
 */
import { readdirSync, readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { openSite, pct, type Printer } from './editorFrames.ts';

/** A frame's budget at 60 Hz: the player's work should leave room for the page. */
const FRAME_BUDGET_MS = 16.7;

interface PlayerRecord {
  intervals: number[];
  /** The player's callbacks that stepped: time (step + draw) and steps taken. */
  work: number[];
  steps: number[];
  elapsed: number;
}

function examples(): { name: string; doc: unknown }[] {
  const dir = new URL('../examples/', import.meta.url);
  return readdirSync(dir)
    .filter((f) => f.endsWith('.json'))
    .sort()
    .map((f) => ({
      name: f.slice(0, -'.json'.length),
      doc: JSON.parse(readFileSync(new URL(f, dir), 'utf8')) as unknown,
    }));
}

/** Empties the demo page and wraps requestAnimationFrame to time every callback. */
async function preparePage(page: Page): Promise<void> {
  await page.waitForFunction(() => customElements.get('energy-brushes-player') !== undefined);
  await page.evaluate(() => {
    document.body.replaceChildren();
    const w = window as unknown as {
      __ebRaf: typeof requestAnimationFrame;
      __ebTimed: { work: number[]; steps: number[] } | null;
      __ebPlayer: { frame: number } | null;
    };
    w.__ebRaf = window.requestAnimationFrame.bind(window);
    w.__ebTimed = null;
    window.requestAnimationFrame = (cb) =>
      w.__ebRaf((t) => {
        const rec = w.__ebTimed;
        const before = w.__ebPlayer?.frame ?? 0;
        const t0 = performance.now();
        cb(t);
        const dt = performance.now() - t0;
        const steps = (w.__ebPlayer?.frame ?? 0) - before;
        if (rec && steps !== 0) {
          rec.work.push(dt);
          rec.steps.push(steps);
        }
      });
  });
}

/** Plays `doc` in a fresh player; warms up for `warmMs`, then records `recordMs`. */
function recordPlayer(
  page: Page,
  doc: unknown,
  warmMs: number,
  recordMs: number,
): Promise<PlayerRecord> {
  return page.evaluate(
    ({ doc, warmMs, recordMs }) =>
      new Promise<PlayerRecord>((resolve, reject) => {
        const w = window as unknown as {
          __ebRaf: typeof requestAnimationFrame;
          __ebTimed: { work: number[]; steps: number[] } | null;
          __ebPlayer: { frame: number } | null;
        };
        document.body.replaceChildren();
        const el = document.createElement('energy-brushes-player');
        el.style.width = '800px';
        document.body.append(el);
        w.__ebPlayer = el;
        if (!el.load(doc)) {
          reject(new Error(el.error?.message ?? 'the example did not load'));
          return;
        }
        el.play();
        setTimeout(() => {
          const rec: PlayerRecord = { intervals: [], work: [], steps: [], elapsed: 0 };
          w.__ebTimed = rec;
          let last = -1;
          let start = 0;
          const onFrame = (t: number) => {
            if (last < 0) start = t;
            else rec.intervals.push(t - last);
            last = t;
            if (t - start < recordMs) w.__ebRaf(onFrame);
            else {
              w.__ebTimed = null;
              el.pause();
              rec.elapsed = t - start;
              resolve(rec);
            }
          };
          w.__ebRaf(onFrame);
        }, warmMs);
      }),
    { doc, warmMs, recordMs },
  );
}

/** Run the section; prints its table and returns summary lines. */
export async function playerFrames(quick: boolean, p: Printer): Promise<string[]> {
  const warmMs = quick ? 1000 : 2000;
  const recordMs = quick ? 1500 : 5000;
  p.heading(
    'player — <energy-brushes-player> in headless Chromium (vite build + preview), 800×600 CSS px, dpr 1',
  );
  const site = await openSite();
  const { url, browser } = site;
  const summary: string[] = [];
  try {
    const page = await browser.newPage({ viewport: { width: 1000, height: 800 } });
    // tsx (esbuild keepNames) wraps named functions in __name(), also those sent to the page.
    await page.addInitScript('window.__name = (f) => f;');
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${url}demo.html`);
    await preparePage(page);
    for (const line of [
      `Chromium ${browser.version()}, --disable-gpu (software raster), headless: the compositor's`,
      `timer aims at 60 Hz. Per example: a fresh player, load(doc), play, ${warmMs / 1000} s warm-up, then`,
      `${recordMs / 1000} s recorded. "frame": interval between rAF timestamps; "player": the element's`,
      "frame callback (its steps, then the draw's 2D calls), per frame that stepped (fixed 1/60 s",
      'step, up to 4 per frame to catch up); "steps/s" should be 60.',
    ])
      console.log(`  ${line}`);
    const rows: string[][] = [];
    for (const { name, doc } of examples()) {
      const r = await recordPlayer(page, doc, warmMs, recordMs);
      const totalSteps = r.steps.reduce((a, b) => a + b, 0);
      const perStep = r.work.map((w, i) => w / Math.max(1, r.steps[i]));
      const p50 = pct(r.work, 0.5);
      const p95 = pct(r.work, 0.95);
      rows.push([
        name,
        String(r.intervals.length),
        ((1000 * r.intervals.length) / r.elapsed).toFixed(1),
        `${p.ms(pct(r.intervals, 0.5))} / ${p.ms(pct(r.intervals, 0.95))}`,
        ((1000 * totalSteps) / r.elapsed).toFixed(1),
        `${p.ms(p50)} / ${p.ms(p95)}`,
        p.ms(pct(perStep, 0.5)),
      ]);
      const verdict = p95 <= FRAME_BUDGET_MS ? 'within' : 'OVER';
      summary.push(
        `player ${name.padEnd(10)} frame work p50 ${p.ms(p50)}, p95 ${p.ms(p95)} (${verdict} ${FRAME_BUDGET_MS} ms)`,
      );
    }
    p.printTable(
      [
        'example',
        'frames',
        'fps',
        'frame p50 / p95',
        'steps/s',
        'player p50 / p95',
        'per step p50',
      ],
      rows,
    );
    if (errors.length > 0) console.log(`  page errors: ${errors.slice(0, 3).join(' | ')}`);
  } finally {
    await site.close();
  }
  return summary;
}
