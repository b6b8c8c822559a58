/**
 * One hostile file through what a user's file meets: the loader, the world, a step
 * and a drawn frame (in Node, as the CLI draws), measured. Shared by
 * test/hostileCorpus.test.ts and scripts/hostile-corpus.ts.
 */
import { createCanvas } from '@napi-rs/canvas';
import { parseSceneText } from '../../src/core/load/loadScene.ts';
import { compile, frameOf, step } from '../../src/core/sim/world.ts';
import { draw } from '../../src/render/draw.ts';
import { loadTextures } from '../../src/cli/loadTextures.ts';
import { UserError } from '../../src/cli/UserError.ts';
import type { HostileFile } from './hostileCorpus.ts';

export interface HostileOutcome {
  kind: string;
  name: string;
  accepted: boolean;
  /** Refused, every error naming its JSON path (or, for text that is not JSON, its line and column). */
  located: boolean;
  /** Refused because a texture did not decode, after loading (the error names the stroke). */
  undecodable: boolean;
  messages: string[];
  warnings: string[];
  /** The slowest of the steps, ms (accepted files only). */
  stepMs: number;
  drawMs: number;
  /** Memory taken by the load, the world, the steps and the frame, bytes (heap and native buffers). */
  memoryBytes: number;
}

/** Memory in use now: JS heap, external and array buffers (typed arrays, canvases). */
function memoryNow(): number {
  const m = process.memoryUsage();
  return m.heapUsed + m.external;
}

const gc = (globalThis as { gc?: () => void }).gc;

export async function tryHostileFile(f: HostileFile, steps = 1): Promise<HostileOutcome> {
  gc?.();
  const before = memoryNow();
  let peak = before;
  const sample = () => (peak = Math.max(peak, memoryNow()));
  const out: HostileOutcome = {
    kind: f.kind,
    name: f.name,
    accepted: false,
    located: false,
    undecodable: false,
    messages: [],
    warnings: [],
    stepMs: 0,
    drawMs: 0,
    memoryBytes: 0,
  };
  const r = parseSceneText(f.text());
  sample();
  if (!r.ok) {
    out.messages = r.errors.map((e) => (e.path ? `${e.path}: ${e.message}` : e.message));
    out.located = r.errors.every(
      (e) =>
        e.path !== '' ||
        /line \d+|not an Energy Brushes scene|must be a (plain )?JSON object|UTF-16|is empty|no text/i.test(
          e.message,
        ),
    );
    out.memoryBytes = peak - before;
    return out;
  }
  out.warnings = r.warnings.map((e) => `${e.path}: ${e.message}`);
  let images;
  try {
    images = await loadTextures(r.scene, 'scene.json');
  } catch (e) {
    if (!(e instanceof UserError)) throw e;
    out.undecodable = true;
    out.located = e.lines.every((l) => /strokes\[\d+\]\.texture\.image/.test(l));
    out.messages = [...e.lines];
    out.memoryBytes = peak - before;
    return out;
  }
  out.accepted = true;
  const world = compile(r.scene);
  sample();
  for (let i = 0; i < steps; i++) {
    const t0 = performance.now();
    step(world);
    out.stepMs = Math.max(out.stepMs, performance.now() - t0);
    sample();
  }
  // Drawn at most 512 px on a side, as a preview: the pixels are not the point here.
  const scale = Math.min(1, 512 / Math.max(r.scene.width, r.scene.height));
  const canvas = createCanvas(Math.ceil(r.scene.width * scale), Math.ceil(r.scene.height * scale));
  const t0 = performance.now();
  draw(canvas.getContext('2d'), frameOf(world), { scale, images });
  out.drawMs = performance.now() - t0;
  sample();
  out.memoryBytes = peak - before;
  return out;
}
