/**
 * Render chosen frames of a scene side by side into one PNG, to look at an
 * animation at a glance: `npx tsx scripts/contact-sheet.ts scene.json out.png 0,30,60,120 [--overlays]`.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { createCanvas, loadImage, type Image } from '@napi-rs/canvas';
import { compile, frameOf, parseSceneText, step, formatSceneError } from '../src/core/index.ts';
import { draw } from '../src/render/index.ts';

const [file, out, list = '0,30,60,120,240,480'] = process.argv.slice(2);
const overlays = process.argv.includes('--overlays');
const result = parseSceneText(readFileSync(file, 'utf8'));
if (!result.ok) {
  for (const e of result.errors) console.error(formatSceneError(e));
  process.exit(1);
}
const scene = result.scene;
const frames = list.split(',').map(Number);
const scale = Math.min(1, 480 / scene.width);
const w = Math.round(scene.width * scale);
const h = Math.round(scene.height * scale);
const cols = Math.min(3, frames.length);
const rows = Math.ceil(frames.length / cols);
const sheet = createCanvas(cols * w, rows * h);
const ctx = sheet.getContext('2d');
const images = new Map<string, Image>();
for (const l of scene.layers) {
  for (const s of l.strokes) {
    if (s.texture && !images.has(s.texture.image))
      images.set(s.texture.image, await loadImage(s.texture.image));
  }
}
const world = compile(scene);
for (const [k, f] of frames.entries()) {
  while (world.frame < f) step(world);
  // The renderer sets its own transform, so each frame is drawn on a canvas of its own.
  const cell = createCanvas(w, h);
  const cctx = cell.getContext('2d');
  draw(cctx, frameOf(world), {
    scale,
    images,
    showParticles: overlays,
    showBrushes: overlays,
    showConstraints: overlays,
  });
  cctx.fillStyle = '#000';
  cctx.font = '14px sans-serif';
  cctx.fillText(`frame ${f}`, 6, 16);
  ctx.drawImage(cell, (k % cols) * w, Math.floor(k / cols) * h);
}
writeFileSync(out, sheet.toBuffer('image/png'));
