import { readFile } from 'node:fs/promises';
import {
  formatSceneError,
  parseSceneText,
  printable,
  type Scene,
  type SceneError,
} from '../core/index.ts';
import { fileErrorMessage, UserError } from './UserError.ts';

/**
 * Reads and validates a scene file. Every problem becomes a UserError whose
 * lines are `FILE: json.path: message`, one per error.
 */
export async function readScene(file: string): Promise<{ scene: Scene; warnings: string[] }> {
  let text: string;
  try {
    text = await readFile(file, 'utf8');
  } catch (e) {
    throw new UserError(
      fileErrorMessage(e, file) ?? `${file}: cannot read (${(e as Error).message})`,
    );
  }
  const result = parseSceneText(text);
  if (!result.ok) throw new UserError(result.errors.map((e) => located(file, e)));
  return { scene: result.scene, warnings: result.warnings.map((e) => located(file, e)) };
}

/** One printable line: messages quote the file's strings, which may hold any character. */
function located(file: string, e: SceneError): string {
  return printable(`${file}: ${formatSceneError(e)}`);
}
