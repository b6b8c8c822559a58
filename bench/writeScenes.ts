/**
 * Write the standard benchmark scenes to bench/scenes/ (run after changing
 * makeBenchScene.ts or standardScenes.ts): `npx tsx bench/writeScenes.ts`.
 */
import { writeFileSync } from 'node:fs';
import { formatSceneError, loadScene } from '../src/core/index.ts';
import { makeBenchScene, samplesOf, sceneText } from './makeBenchScene.ts';
import { STANDARD_SCENES } from './standardScenes.ts';

for (const s of STANDARD_SCENES) {
  const scene = makeBenchScene(s.spec);
  const loaded = loadScene(scene);
  if (!loaded.ok) {
    console.error(`${s.file}: the generated scene does not validate:`);
    for (const e of loaded.errors) console.error(`  ${formatSceneError(e)}`);
    process.exit(1);
  }
  const text = sceneText(scene);
  const url = new URL(`./scenes/${s.file}`, import.meta.url);
  writeFileSync(url, text);
  let samples = 0;
  for (const l of scene.layers) for (const st of l.strokes) samples += samplesOf(st);
  const brushes = scene.layers.reduce((n, l) => n + l.brushes.length, 0);
  console.log(
    `bench/scenes/${s.file}: ${samples} samples, ${brushes} brushes, ` +
      `${(text.length / 1024).toFixed(0)} KiB`,
  );
}
