import { readFileSync } from 'node:fs';
import { loadScene, type Scene } from '../../src/core/index.ts';

/** A bundled example (`examples/NAME.json`) through the loader, as the editor opens it. */
export function loadExample(name: string): Scene {
  const r = loadScene(JSON.parse(readFileSync(`examples/${name}.json`, 'utf8')));
  if (!r.ok) throw new Error(`examples/${name}.json does not load`);
  return r.scene;
}
