/**
 * Export and import of particle files (src/core/load/particleFile.ts) from the designer:
 * export downloads the current design; import adds a file's particles to the
 * document as one undoable command (renaming ids the scene already uses) and opens
 * the first for editing. A file that fails to load changes nothing and says why.
 */
import {
  formatSceneError,
  parseParticleFileText,
  saveParticleFile,
  type CustomParticle,
} from '../../core/index.ts';
import { addParticles } from '../state/commands.ts';
import type { EditorStore } from '../state/editorStore.ts';
import { particleIdFor, toParticle } from './designDraft.ts';
import type { Designer } from './designer.ts';

export const PARTICLE_FILE_SUFFIX = '.particle.json';

export function exportDesign(designer: Designer): void {
  const d = designer.draft;
  const id = d.sourceId ?? particleIdFor(d.name, new Set());
  const text = saveParticleFile([toParticle(d, id)]);
  const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = `${id}${PARTICLE_FILE_SUFFIX}`;
  document.body.append(a);
  a.click();
  a.remove();
  // The download has its own copy once started.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export async function importParticleFile(
  file: File,
  editor: EditorStore,
  designer: Designer,
): Promise<void> {
  const { notify } = editor.getState();
  let text: string;
  try {
    text = await file.text();
  } catch (err) {
    notify('error', `Could not read ${file.name}`, [
      err instanceof Error ? err.message : String(err),
    ]);
    return;
  }
  const result = parseParticleFileText(text);
  if (!result.ok) {
    notify('error', `Could not import ${file.name}`, result.errors.map(formatSceneError));
    return;
  }
  const taken = new Set(editor.getState().doc.particles.map((p) => p.id));
  const renamed: CustomParticle[] = result.particles.map((p) => {
    const id = taken.has(p.id) ? particleIdFor(p.name || p.id, taken) : p.id;
    taken.add(id);
    return { ...p, id };
  });
  const names = renamed.map((p) => p.name).join(', ');
  editor.getState().edit(`Import particles ${names}`, addParticles(renamed));
  designer.openParticle(renamed[0].id);
  notify(
    'info',
    `Imported ${renamed.length === 1 ? 'particle' : `${renamed.length} particles`}: ${names}`,
    result.warnings.map(formatSceneError),
  );
}
