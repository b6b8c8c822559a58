/** Document safety: autosave and restore, Open and Save, New, SVG import. */
export { restoreAutosave, restoreOutcome, lastRestoreProblem } from './restoreAutosave.ts';
export type { RestoreProblem } from './restoreAutosave.ts';
export {
  startAutosave,
  AUTOSAVE_DELAY_MS,
  OTHER_TAB_MESSAGE,
  COPY_MESSAGE,
  RESTORED_MESSAGE,
} from './startAutosave.ts';
export { openSceneFile } from './openSceneFile.ts';
export { saveSceneFile } from './saveSceneFile.ts';
export { startNewScene } from './startNewScene.ts';
export { importSvgFile, importSvgPicked, isSvgFile } from './importSvgFile.ts';
