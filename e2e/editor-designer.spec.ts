import { mkdirSync, readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { SCENE_ONLY, button, canvas, type XY } from './support/canvasPage.ts';

/*
 * The Flow particle design tool and the Motion tool as a person uses them, with the
 * mouse, finding controls by their accessible names: sketch a field, save it, paint
 * a brush with it, see the stroke move; an explosion's key-frames switching at their
 * lifetimes; a recorded motion dragging a fire stroke whose tip trails behind. What
 * moves is measured in the document's live world (`window.__ebSim.frame()`, the
 * frame the renderer draws), not only on pixels.
 */

const SHOTS = '.tmp/designer';

let problems: string[] = [];

// Each test is a whole session of a person's work; on a shared, busy machine a click can take a second.
test.describe.configure({ timeout: 120_000 });

test.beforeEach(async ({ page }) => {
  problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(m.text());
  });
  // The simulation on the main thread (?worker=0): these tests step it frame by frame
  // and read its velocity field, which a worker's frame copies do not carry.
  await page.goto('/?worker=0');
  await expect(canvas(page)).toHaveAttribute('data-zoom', /\d/);
});

test.afterEach(() => {
  expect(problems).toEqual([]);
});

// ——— Reading the page ———

function fieldCanvas(page: Page): Locator {
  return page.getByRole('application', { name: 'Velocity field canvas' });
}

interface DocParticle {
  id: string;
  name: string;
  color: string;
  resolution: number;
  keyframes: { lifetime: number; field: number[] }[];
}

async function docParticles(page: Page): Promise<DocParticle[]> {
  return page.evaluate(() => {
    const store = (
      window as unknown as { __ebStore: { getState(): { doc: { particles: unknown } } } }
    ).__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc.particles)) as DocParticle[];
  });
}

async function docLayers(page: Page) {
  return page.evaluate(() => {
    const store = (window as unknown as { __ebStore: { getState(): { doc: { layers: unknown } } } })
      .__ebStore;
    return JSON.parse(JSON.stringify(store.getState().doc.layers)) as {
      id: string;
      strokes: { id: string; points: number[][]; anchors: number[][] }[];
      brushes: { id: string; particle: string; path: XY[] }[];
      motion: { points: [number, number, number][]; speed: number } | null;
    }[];
  });
}

/**
 * The scene → page transform of the main canvas, once it holds still: leaving the
 * designer gives the canvas its room back, and the view refits as it resizes.
 */
async function pageTransform(page: Page): Promise<(p: XY) => XY> {
  const read = () =>
    canvas(page).evaluate((el: HTMLCanvasElement) => {
      const r = el.getBoundingClientRect();
      return {
        box: { x: r.x, y: r.y, w: r.width },
        v: {
          zoom: Number(el.dataset.zoom),
          x: Number(el.dataset.viewX),
          y: Number(el.dataset.viewY),
        },
      };
    });
  let now = await read();
  for (let tries = 0; tries < 20; tries++) {
    await page.waitForTimeout(150);
    const next = await read();
    if (JSON.stringify(next) === JSON.stringify(now)) break;
    now = next;
  }
  const { box, v } = now;
  return ([x, y]) => [box.x + v.x + x * v.zoom, box.y + v.y + y * v.zoom];
}

/** Local particle coordinates ([−1, 1], +y = travel = up on screen) → page px on the field canvas. */
async function fieldTransform(page: Page): Promise<(p: XY) => XY> {
  const box = (await fieldCanvas(page).boundingBox())!;
  const r = (box.width / 2) * 0.88;
  return ([x, y]) => [box.x + box.width / 2 + x * r, box.y + box.height / 2 - y * r];
}

// ——— Acting as a person ———

async function drag(page: Page, at: (p: XY) => XY, points: XY[], pause = 0): Promise<void> {
  const [sx, sy] = at(points[0]);
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  for (const p of points.slice(1)) {
    const [x, y] = at(p);
    await page.mouse.move(x, y);
    if (pause > 0) await page.waitForTimeout(pause);
  }
  await page.mouse.up();
}

function line(a: XY, b: XY, n = 16): XY[] {
  return Array.from({ length: n + 1 }, (_, i) => [
    a[0] + ((b[0] - a[0]) * i) / n,
    a[1] + ((b[1] - a[1]) * i) / n,
  ]);
}

test('screenshots of the designer, for a person to look at', async ({ page }) => {
  mkdirSync(SHOTS, { recursive: true });
  await button(page, 'Flow particle design').click();
  await expect(fieldCanvas(page)).toBeVisible();
  await page.screenshot({ path: `${SHOTS}/designer-empty.png` });
  await button(page, 'Preset Explosion').click();
  await page.waitForTimeout(600);
  await page.screenshot({ path: `${SHOTS}/designer-explosion.png` });
  await button(page, 'Raw').click();
  await page.screenshot({ path: `${SHOTS}/designer-explosion-raw.png` });
  await button(page, 'Projected').click();
  for (const name of ['Flicker', 'Ripple']) {
    await button(page, `Preset ${name}`).click();
    await page.waitForTimeout(400);
    await page.screenshot({ path: `${SHOTS}/designer-${name.toLowerCase()}.png` });
  }
});

// ——— The live world, as the renderer sees it ———

interface Probe {
  frame: number;
  strokes: { x: number[]; y: number[] }[];
  /** The live particles of the first layer: brush id, position and the velocity there. */
  particles: { brush: string; x: number; y: number; vx: number; vy: number }[];
}

/**
 * Steps the paused editor's live world `n` frames (as Play would) and returns what
 * each frame holds. Only the frame view is read (`__ebSim.frame()`), as the renderer does.
 */
async function stepAndProbe(page: Page, n: number): Promise<Probe[]> {
  return page.evaluate((count) => {
    interface FrameView {
      frame: number;
      layers: {
        strokes: { xy: Float64Array; count: number }[];
        particles: { brush: string; x: number; y: number }[];
      }[];
      velocityAt(layer: number, x: number, y: number, out: { x: number; y: number }): void;
    }
    const sim = (window as unknown as { __ebSim: { stepOnce(): void; frame(): FrameView } })
      .__ebSim;
    const out: Probe[] = [];
    for (let k = 0; k < count; k++) {
      sim.stepOnce();
      const f = sim.frame();
      const layer = f.layers[0];
      out.push({
        frame: f.frame,
        strokes: layer.strokes.map((s) => {
          const x: number[] = [];
          const y: number[] = [];
          for (let i = 0; i < s.count; i++) {
            x.push(s.xy[2 * i]);
            y.push(s.xy[2 * i + 1]);
          }
          return { x, y };
        }),
        particles: layer.particles.map((q) => {
          const v = { x: 0, y: 0 };
          f.velocityAt(0, q.x, q.y, v);
          return { brush: q.brush, x: q.x, y: q.y, vx: v.x, vy: v.y };
        }),
      });
    }
    return out;
  }, n);
}

/** What the live world shows now, without stepping. */
async function strokeNow(page: Page): Promise<{ x: number[]; y: number[] }> {
  return page.evaluate(() => {
    const sim = (
      window as unknown as {
        __ebSim: { frame(): { layers: { strokes: { xy: Float64Array; count: number }[] }[] } };
      }
    ).__ebSim;
    const s = sim.frame().layers[0].strokes[0];
    const x: number[] = [];
    const y: number[] = [];
    for (let i = 0; i < s.count; i++) {
      x.push(s.xy[2 * i]);
      y.push(s.xy[2 * i + 1]);
    }
    return { x, y };
  });
}

const mean = (a: number[]) => a.reduce((s, v) => s + v, 0) / a.length;

async function startEmpty(page: Page): Promise<void> {
  await button(page, 'Clear layer').click();
  await expect.poll(async () => (await docLayers(page))[0].strokes.length).toBe(0);
}

async function drawStroke(page: Page, points: XY[]): Promise<void> {
  await button(page, 'Draw').click();
  await drag(page, await pageTransform(page), points);
}

/** The field's mean over the nodes within half the radius: which way the middle flows. */
function middleFlow(p: DocParticle, keyframe = 0): { x: number; y: number } {
  const n = p.resolution;
  const f = p.keyframes[keyframe].field;
  let x = 0;
  let y = 0;
  let count = 0;
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const lx = -1 + (2 * i) / (n - 1);
      const ly = -1 + (2 * j) / (n - 1);
      if (lx * lx + ly * ly > 0.25) continue;
      x += f[2 * (j * n + i)];
      y += f[2 * (j * n + i) + 1];
      count++;
    }
  return { x: x / count, y: y / count };
}

test('design an upward field, save it, paint a brush with it: the stroke moves along the brush', async ({
  page,
}) => {
  mkdirSync(SHOTS, { recursive: true });
  await startEmpty(page);
  // A vertical stroke the brush will cross from left to right.
  await drawStroke(page, line([400, 220], [400, 380], 16));
  expect((await docLayers(page))[0].strokes).toHaveLength(1);

  await button(page, 'Flow particle design').click();
  await button(page, 'New particle').click();
  // Sketch upward strokes over the disk: up is the particle's direction of travel.
  const at = await fieldTransform(page);
  for (const x of [-0.45, -0.25, 0, 0.25, 0.45])
    await drag(page, at, line([x, -0.75], [x, 0.75], 6));
  const raw = Number(await page.locator('[data-divergence="raw"]').getAttribute('data-value'));
  const projected = Number(
    await page.locator('[data-divergence="projected"]').getAttribute('data-value'),
  );
  expect(raw).toBeGreaterThan(1);
  expect(projected).toBeLessThan(1e-3 * raw);
  await page.getByRole('textbox', { name: 'Particle name' }).fill('Updraft');
  await page.screenshot({ path: `${SHOTS}/designer-updraft.png` });
  await button(page, 'Save particle').click();

  const [saved] = await docParticles(page);
  expect(saved.id).toBe('updraft');
  expect(saved.name).toBe('Updraft');
  const flow = middleFlow(saved);
  expect(flow.y).toBeGreaterThan(0.3);
  expect(Math.abs(flow.x)).toBeLessThan(0.1 * flow.y);
  // Saving is one undoable command, and the design now edits the scene's particle.
  await expect(button(page, 'Undo')).toBeEnabled();
  await expect(button(page, 'Edit particle Updraft')).toHaveAttribute('aria-pressed', 'true');

  // The Energy brush tool offers it, already chosen.
  await button(page, 'Energy brush').click();
  await expect(button(page, 'Updraft')).toHaveAttribute('aria-pressed', 'true');
  const before = await strokeNow(page);
  await drag(page, await pageTransform(page), line([220, 300], [620, 300], 20));
  const brushes = (await docLayers(page))[0].brushes;
  expect(brushes.map((b) => b.particle)).toEqual(['updraft']);

  // Along the brush (+x), not across it.
  await expect
    .poll(async () => mean((await strokeNow(page)).x) - mean(before.x), { timeout: 15_000 })
    .toBeGreaterThan(12);
  const after = await strokeNow(page);
  const along = mean(after.x) - mean(before.x);
  expect(Math.abs(mean(after.y) - mean(before.y))).toBeLessThan(along / 2);
  await page.screenshot({ path: `${SHOTS}/designer-updraft-brush.png` });
});

test('editing a saved particle changes the brushes that use it, live; undo brings it back', async ({
  page,
}) => {
  await startEmpty(page);
  await drawStroke(page, line([400, 220], [400, 380], 16));
  await button(page, 'Flow particle design').click();
  await button(page, 'New particle').click();
  let at = await fieldTransform(page);
  for (const x of [-0.3, 0, 0.3]) await drag(page, at, line([x, -0.7], [x, 0.7], 6));
  await button(page, 'Save particle').click();
  await button(page, 'Energy brush').click();
  await drag(page, await pageTransform(page), line([220, 300], [620, 300], 20));
  await button(page, 'Pause').click();
  const brushId = (await docLayers(page))[0].brushes[0].id;
  // Wait for a particle of the brush to be on its way.
  let probe = await stepAndProbe(page, 40);
  const forward = probe.at(-1)!.particles.filter((q) => q.brush === brushId);
  expect(forward.length).toBeGreaterThan(0);
  expect(forward[0].vx).toBeGreaterThan(0);
  const live = forward.length;

  // Sketch it the other way: the brush's particles push backward at once, and stay.
  await button(page, 'Flow particle design').click();
  await button(page, 'Clear').click();
  at = await fieldTransform(page);
  for (const x of [-0.3, 0, 0.3]) await drag(page, at, line([x, 0.7], [x, -0.7], 6));
  probe = await stepAndProbe(page, 1);
  const backward = probe[0].particles.filter((q) => q.brush === brushId);
  expect(backward.length).toBeGreaterThanOrEqual(live);
  expect(backward[0].vx).toBeLessThan(0);
  expect(middleFlow((await docParticles(page))[0]).y).toBeLessThan(0);

  // Undo (each of the three strokes, then the clear) restores the particle, and the designer follows.
  for (let k = 0; k < 4; k++) await button(page, 'Undo').click();
  expect(middleFlow((await docParticles(page))[0]).y).toBeGreaterThan(0);
  probe = await stepAndProbe(page, 1);
  expect(probe[0].particles.filter((q) => q.brush === brushId)[0].vx).toBeGreaterThan(0);
});

test('a three-key-frame explosion changes direction at its lifetimes', async ({ page }) => {
  await startEmpty(page);
  await button(page, 'Flow particle design').click();
  await button(page, 'Preset Explosion').click();
  const list = page.getByRole('list', { name: 'Key-frames' });
  await expect(list.getByRole('listitem')).toHaveCount(3);
  // The middle key-frame lasts longer: 5, 8, 5 frames.
  await page.getByRole('spinbutton', { name: 'Lifetime of key-frame 2, frames' }).fill('8');
  await expect(page.getByText('Cycle of 18 frames')).toBeVisible();
  await button(page, 'Save particle').click();
  const [explosion] = await docParticles(page);
  expect(explosion.keyframes.map((k) => k.lifetime)).toEqual([5, 8, 5]);

  await button(page, 'Energy brush').click();
  await expect(button(page, 'Explosion')).toHaveAttribute('aria-pressed', 'true');
  // One particle at a time: the longest interval, so its field is the only one.
  const interval = page.getByRole('slider', { name: 'Interval', exact: true });
  await interval.focus();
  await page.keyboard.press('End');
  await expect(interval).toHaveValue('120');
  await button(page, 'Pause').click();
  await drag(page, await pageTransform(page), line([150, 300], [650, 300], 20));
  const brushId = (await docLayers(page))[0].brushes[0].id;

  const probe = await stepAndProbe(page, 24);
  // The particle's age is the number of steps it has lived (1 on the first).
  const angles = probe.map((p) => {
    const q = p.particles.filter((x) => x.brush === brushId);
    expect(q).toHaveLength(1);
    return Math.atan2(q[0].vy, q[0].vx);
  });
  const turn = (a: number, b: number) => {
    const d = Math.abs(a - b) % (2 * Math.PI);
    return Math.min(d, 2 * Math.PI - d);
  };
  const switches: number[] = [];
  for (let k = 1; k < angles.length; k++) {
    const age = k + 1;
    const t = turn(angles[k - 1], angles[k]);
    if (t > Math.PI / 4) switches.push(age);
    else expect(t, `age ${age}`).toBeLessThan(0.2);
  }
  // Ages 5, 13 (= 5 + 8), 18 (the cycle starts again) and 23 (= 18 + 5).
  expect(switches).toEqual([5, 13, 18, 23]);
});

/** The layer offset the recorded path gives at a frame, as DESIGN §3 specifies (linear, looping, time × speed). */
function offsetAt(motion: { points: [number, number, number][]; speed: number }, frame: number) {
  const pts = motion.points;
  const duration = pts[pts.length - 1][0];
  let t = frame * motion.speed;
  if (duration > 0 && t > duration) t %= duration;
  if (t <= pts[0][0]) return { x: pts[0][1], y: pts[0][2] };
  let k = 0;
  while (k < pts.length - 2 && pts[k + 1][0] <= t) k++;
  const [f0, x0, y0] = pts[k];
  const [f1, x1, y1] = pts[k + 1];
  const u = f1 > f0 ? Math.min(1, (t - f0) / (f1 - f0)) : 1;
  return { x: x0 + (x1 - x0) * u, y: y0 + (y1 - y0) * u };
}

/**
 * How far behind the anchored base the free tip follows, over one pass of the path
 * from a Reset: `lag`, the frames between the base and the tip first getting half way
 * along the path (Infinity if the tip never gets there in the probe), and `behind`,
 * the largest distance by which the tip trails the base.
 */
function trailing(probe: Probe[], home: { base: number; tip: number }, half: number) {
  const base = probe.map((p) => p.strokes[0].x[0] - home.base);
  const tip = probe.map((p) => p.strokes[0].x.at(-1)! - home.tip);
  const baseHalf = base.findIndex((x) => x >= half);
  const tipHalf = tip.findIndex((x) => x >= half);
  const lag = tipHalf < 0 ? Infinity : tipHalf - baseHalf;
  const behind = Math.max(...base.map((b, t) => b - tip[t]));
  return { lag, behind };
}

test('record a motion on a fire stroke by dragging: the base follows the path, the tip trails behind', async ({
  page,
}) => {
  mkdirSync(SHOTS, { recursive: true });
  await startEmpty(page);
  // A flame: a stroke from its base up, anchored at the base, blown up by wind.
  await drawStroke(page, line([300, 440], [300, 260], 18));
  await button(page, 'Anchor').click();
  await drag(page, await pageTransform(page), [
    [292, 434],
    [308, 437],
    [292, 440],
    [308, 443],
  ]);
  await button(page, 'Energy brush').click();
  await button(page, 'Wind').click();
  await drag(page, await pageTransform(page), line([300, 470], [300, 200], 12));
  let layer = (await docLayers(page))[0];
  expect(layer.strokes[0].anchors[0][0]).toBe(0);
  expect(layer.brushes.map((b) => b.particle)).toEqual(['wind']);

  // Motion: drag the layer 200 px to the right over about a second, in real time.
  await button(page, 'Motion').click();
  await drag(page, await pageTransform(page), line([250, 520], [450, 520], 20), 50);
  layer = (await docLayers(page))[0];
  const motion = layer.motion!;
  expect(motion.speed).toBe(1);
  expect(motion.points.length).toBeGreaterThan(8);
  const [duration, dx, dy] = motion.points.at(-1)!;
  expect(duration).toBeGreaterThan(30);
  expect(dx).toBeCloseTo(200, 0);
  expect(dy).toBeCloseTo(0, 0);
  const options = page.getByRole('toolbar', { name: 'Motion options' });
  await expect(options).toContainText(`over ${duration} frames`);

  // The path is drawn while the Motion tool is active, and only then.
  const purple = async () => {
    const shot = await canvas(page).screenshot({ style: SCENE_ONLY });
    const { createCanvas, loadImage } = await import('@napi-rs/canvas');
    const img = await loadImage(shot);
    const c = createCanvas(img.width, img.height);
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, img.width, img.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4)
      if (
        Math.abs(d[i] - 0x7c) < 40 &&
        Math.abs(d[i + 1] - 0x3a) < 40 &&
        Math.abs(d[i + 2] - 0xed) < 40
      )
        n++;
    return n;
  };
  expect(await purple()).toBeGreaterThan(150);
  await page.screenshot({ path: `${SHOTS}/motion-path.png` });
  await button(page, 'Draw').click();
  expect(await purple()).toBeLessThan(20);

  // Play from the start (Reset), frame by frame.
  await button(page, 'Pause').click();
  await button(page, 'Energy brush').click();
  await button(page, 'Reset').click();
  const home = await strokeNow(page);
  const homeOf = { base: home.x[0], tip: home.x.at(-1)! };
  const slow = await stepAndProbe(page, duration + 30);
  // Anchored samples follow the path exactly (the base is home + the offset of its frame).
  for (const p of slow) {
    const o = offsetAt(motion, p.frame);
    expect(p.strokes[0].x[0]).toBeCloseTo(homeOf.base + o.x, 6);
    expect(p.strokes[0].y[0]).toBeCloseTo(home.y[0] + o.y, 6);
  }
  const atSpeed1 = trailing(slow.slice(0, duration), homeOf, dx / 2);
  // The free tip trails: it gets half way frames after the base, and lags behind it on the way.
  expect(atSpeed1.lag).toBeGreaterThanOrEqual(3);
  expect(atSpeed1.behind).toBeGreaterThan(5);

  // The motion loops: a period later the base is where it was.
  const period = duration / motion.speed;
  const first = slow.find((p) => p.frame === 10)!;
  const again = slow.find((p) => p.frame === 10 + period)!;
  expect(again.strokes[0].x[0]).toBeCloseTo(first.strokes[0].x[0], 6);
  expect(slow.find((p) => p.frame === period + 1)!.strokes[0].x[0]).toBeLessThan(
    slow.find((p) => p.frame === period - 1)!.strokes[0].x[0] - dx / 2,
  );

  // Speed 2 plays the path in half the time: the flame trails further behind.
  await button(page, 'Motion').click();
  const speed = page.getByRole('slider', { name: 'Speed', exact: true });
  await speed.focus();
  for (let k = 0; k < 10; k++) await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await docLayers(page))[0].motion!.speed).toBeCloseTo(2, 6);
  await button(page, 'Energy brush').click();
  await button(page, 'Reset').click();
  const fast = await stepAndProbe(page, Math.ceil(duration / 2));
  for (const p of fast) {
    const o = offsetAt({ ...motion, speed: 2 }, p.frame);
    expect(p.strokes[0].x[0]).toBeCloseTo(homeOf.base + o.x, 6);
  }
  const atSpeed2 = trailing(fast, homeOf, dx / 2);
  expect(atSpeed2.behind).toBeGreaterThan(atSpeed1.behind);
  console.log(
    `motion recorded over ${duration} frames, ${dx} px; tip reaches half way after the base by: ` +
      `speed 1 — ${atSpeed1.lag} frames, trailing up to ${atSpeed1.behind.toFixed(1)} px; ` +
      `speed 2 — ${atSpeed2.lag} frames, up to ${atSpeed2.behind.toFixed(1)} px`,
  );

  // Clear motion: the layer stays home.
  await button(page, 'Motion').click();
  await button(page, 'Clear motion').click();
  expect((await docLayers(page))[0].motion).toBeNull();
  await button(page, 'Energy brush').click();
  await button(page, 'Reset').click();
  const still = await stepAndProbe(page, 20);
  for (const p of still) expect(p.strokes[0].x[0]).toBeCloseTo(homeOf.base, 6);
});

test('export a design to a particle file and import it into a scene; a broken file changes nothing', async ({
  page,
}) => {
  await button(page, 'Flow particle design').click();
  await button(page, 'Preset Ripple').click();
  await page.getByRole('textbox', { name: 'Particle name' }).fill('Wave');
  const [download] = await Promise.all([
    page.waitForEvent('download'),
    button(page, 'Export particle').click(),
  ]);
  expect(download.suggestedFilename()).toBe('wave.particle.json');
  const text = readFileSync((await download.path())!, 'utf8');
  const file = JSON.parse(text) as { format: string; version: number; particles: DocParticle[] };
  expect(file.format).toBe('energy-brushes-particle');
  expect(file.version).toBe(1);
  expect(file.particles.map((p) => [p.id, p.name, p.keyframes.length])).toEqual([
    ['wave', 'Wave', 3],
  ]);
  // Exporting saves nothing in the scene.
  expect(await docParticles(page)).toEqual([]);

  const input = page.getByLabel('Particle file to import');
  // Twice: the second gets a fresh id, as the first took "wave".
  for (let k = 0; k < 2; k++)
    await input.setInputFiles({
      name: 'wave.particle.json',
      mimeType: 'application/json',
      buffer: Buffer.from(text),
    });
  await expect
    .poll(async () => (await docParticles(page)).map((p) => p.id))
    .toEqual(['wave', 'wave-2']);
  await expect(
    page.getByRole('status').filter({ hasText: 'Imported particle: Wave' }).first(),
  ).toBeVisible();
  await expect(button(page, 'Edit particle Wave').first()).toBeVisible();
  const imported = await docParticles(page);
  expect(imported[0].keyframes).toEqual(file.particles[0].keyframes);

  // A file with a bad lifetime is refused with the JSON path of the value; the scene keeps its particles.
  const broken = JSON.parse(text) as typeof file;
  (broken.particles[0].keyframes[1] as { lifetime: unknown }).lifetime = -3;
  await input.setInputFiles({
    name: 'broken.particle.json',
    mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(broken)),
  });
  const alert = page
    .getByRole('alert')
    .filter({ hasText: 'Could not import broken.particle.json' });
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('particles[0].keyframes[1].lifetime');
  expect((await docParticles(page)).map((p) => p.id)).toEqual(['wave', 'wave-2']);
  // Importing is one undoable step per file.
  await button(page, 'Undo').click();
  expect((await docParticles(page)).map((p) => p.id)).toEqual(['wave']);
});

test('the key-frame list and the eraser, on a saved particle', async ({ page }) => {
  await button(page, 'Flow particle design').click();
  await button(page, 'Preset Explosion').click();
  await button(page, 'Save particle').click();
  const items = page.getByRole('list', { name: 'Key-frames' }).getByRole('listitem');
  await expect(items).toHaveCount(3);

  // Key-frame 3 (forward) duplicated, then moved to the front: its copy plays first.
  await button(page, 'Key-frame 3').click();
  await button(page, 'Duplicate key-frame').click();
  await expect(items).toHaveCount(4);
  await expect(button(page, 'Key-frame 4')).toHaveAttribute('aria-pressed', 'true');
  for (let k = 0; k < 3; k++) await button(page, 'Move key-frame up').click();
  await expect(button(page, 'Key-frame 1')).toHaveAttribute('aria-pressed', 'true');
  await expect(button(page, 'Move key-frame up')).toBeDisabled();
  let [p] = await docParticles(page);
  expect(p.keyframes).toHaveLength(4);
  expect(p.keyframes[0].field).toEqual(p.keyframes[3].field);
  expect(middleFlow(p, 0).y).toBeGreaterThan(Math.abs(middleFlow(p, 0).x));

  await page.getByRole('spinbutton', { name: 'Lifetime of key-frame 1, frames' }).fill('2');
  await expect(page.getByText('Cycle of 17 frames')).toBeVisible();
  await button(page, 'Add key-frame').click();
  await expect(items).toHaveCount(5);
  [p] = await docParticles(page);
  expect(p.keyframes.map((k) => k.lifetime)).toEqual([2, 2, 5, 5, 5]);
  expect(p.keyframes[1].field.every((v) => v === 0)).toBe(true);
  await button(page, 'Remove key-frame').click();
  await button(page, 'Remove key-frame').click();
  [p] = await docParticles(page);
  expect(p.keyframes.map((k) => k.lifetime)).toEqual([2, 5, 5]);

  // The eraser, wide, over the active key-frame: the flow goes out of it.
  await button(page, 'Key-frame 1').click();
  const flowBefore = middleFlow((await docParticles(page))[0], 0);
  await button(page, 'Eraser').click();
  const radius = page.getByRole('slider', { name: 'Brush radius' });
  await radius.focus();
  await page.keyboard.press('End');
  await expect(radius).toHaveValue('0.6');
  const at = await fieldTransform(page);
  for (const y of [-0.5, 0, 0.5]) await drag(page, at, line([-0.8, y], [0.8, y], 4));
  [p] = await docParticles(page);
  const flow = middleFlow(p, 0);
  expect(Math.hypot(flow.x, flow.y)).toBeLessThan(0.2 * Math.hypot(flowBefore.x, flowBefore.y));
  // Clear empties it; the other key-frames stay as they were.
  await button(page, 'Clear').click();
  [p] = await docParticles(page);
  expect(p.keyframes[0].field.every((v) => v === 0)).toBe(true);
  expect(p.keyframes[1].field.some((v) => v !== 0)).toBe(true);
  mkdirSync(SHOTS, { recursive: true });
  await button(page, 'Key-frame 2').click();
  await page.screenshot({ path: `${SHOTS}/designer-saved.png` });
});

/**
 * Where the preview's test stroke is, in preview px (the scene's 320 × 200): the mean
 * row of its dark ink in the column at x, a quarter of the way along the stroke and
 * out of the particle's reach (it crosses at x = 160).
 */
async function previewStrokeY(page: Page, x = 100): Promise<number | null> {
  return page
    .getByRole('img', { name: 'Particle preview: one particle crossing a test stroke' })
    .evaluate((el: HTMLCanvasElement, x) => {
      const k = el.width / 320;
      const ctx = el.getContext('2d')!;
      const column = ctx.getImageData(Math.round(x * k), 0, 1, el.height).data;
      let sum = 0;
      let n = 0;
      for (let row = 0; row < el.height; row++) {
        const [r, g, b] = column.slice(4 * row, 4 * row + 3);
        // The stroke's slate (#334155), not the white ground or the coloured overlays.
        if (r < 90 && g < 110 && b < 130 && Math.abs(r - 0x33) < 40) {
          sum += row;
          n++;
        }
      }
      return n > 0 ? sum / n / k : null;
    }, x);
}

/** Pixels of the gravity badge's colour (#0f766e) in the preview's top-left corner. */
async function previewGravityBadge(page: Page): Promise<number> {
  return page
    .getByRole('img', { name: 'Particle preview: one particle crossing a test stroke' })
    .evaluate((el: HTMLCanvasElement) => {
      const k = el.width / 320;
      const data = el
        .getContext('2d')!
        .getImageData(0, 0, Math.round(100 * k), Math.round(100 * k)).data;
      let n = 0;
      for (let i = 0; i < data.length; i += 4)
        if (
          Math.abs(data[i] - 0x0f) < 30 &&
          Math.abs(data[i + 1] - 0x76) < 30 &&
          Math.abs(data[i + 2] - 0x6e) < 30
        )
          n++;
      return n;
    });
}

test('the preview acts with static forces: its own gravity, then the layer’s, the test stroke hanging under them', async ({
  page,
}) => {
  mkdirSync(SHOTS, { recursive: true });
  await button(page, 'Flow particle design').click();
  // An empty design: its particle moves nothing, so what moves the stroke is the forces.
  await button(page, 'New particle').click();
  const forces = page.getByRole('group', { name: 'Static forces in the preview' });
  // Without forces the stroke lies where it is drawn, across the middle (y = 100).
  await expect
    .poll(async () => Math.abs(((await previewStrokeY(page)) ?? 0) - 100))
    .toBeLessThan(2);
  expect(await previewGravityBadge(page)).toBe(0);
  // The scene's layer has no gravity: nothing to preview with yet.
  await expect(button(page, "Preview with the layer's static forces")).toBeDisabled();

  await button(page, 'Preview gravity').click();
  await expect(button(page, 'Preview gravity')).toHaveAttribute('aria-pressed', 'true');
  // It hangs at once (it has settled before the particle starts), well below the middle.
  await expect.poll(async () => ((await previewStrokeY(page)) ?? 0) - 100).toBeGreaterThan(20);
  // Drawn as the main canvas draws a gravity: its badge and arrow.
  await expect.poll(() => previewGravityBadge(page)).toBeGreaterThan(30);

  // Pulling up, it hangs above the middle; weaker, it sags less.
  await forces.getByRole('slider', { name: 'Gravity direction' }).fill('-90');
  await expect.poll(async () => 100 - ((await previewStrokeY(page)) ?? 200)).toBeGreaterThan(20);
  await forces.getByRole('slider', { name: 'Gravity direction' }).fill('90');
  await expect.poll(async () => ((await previewStrokeY(page)) ?? 0) - 100).toBeGreaterThan(20);
  const strong = (await previewStrokeY(page))!;
  await forces.getByRole('slider', { name: 'Gravity strength' }).fill('3');
  await expect.poll(async () => (await previewStrokeY(page))!).toBeLessThan(strong - 5);
  // None of this is in the document.
  expect(((await docLayers(page))[0] as { forces?: unknown[] }).forces ?? []).toEqual([]);

  // The layer's own gravity, placed with the Energy brush tool, joins the preview.
  await button(page, 'Preview gravity').click();
  await expect
    .poll(async () => Math.abs(((await previewStrokeY(page)) ?? 0) - 100))
    .toBeLessThan(2);
  await button(page, 'Energy brush').click();
  await button(page, 'Gravity').click();
  const at = await pageTransform(page);
  await drag(page, at, [[600, 100]]);
  await expect
    .poll(async () =>
      ((await docLayers(page))[0] as { forces?: { kind: string }[] }).forces?.map((f) => f.kind),
    )
    .toEqual(['gravity']);
  await button(page, 'Flow particle design').click();
  await expect(button(page, "Preview with the layer's static forces")).toBeEnabled();
  await button(page, "Preview with the layer's static forces").click();
  await expect.poll(async () => ((await previewStrokeY(page)) ?? 0) - 100).toBeGreaterThan(20);
  // For a person to look at: a swirling design under the layer's gravity and the preview's own.
  await button(page, 'Preview gravity').click();
  await button(page, 'Preset Explosion').click();
  await page.waitForTimeout(700);
  await page.screenshot({ path: `${SHOTS}/designer-gravity.png` });
});
