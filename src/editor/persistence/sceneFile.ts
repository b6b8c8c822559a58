/**
 * The file the document was last opened from or saved to, and the browser's File
 * System Access API where it has one (Chromium on the desktop). Where it has none, or
 * in a browser driven by tests (`navigator.webdriver`, whose pickers nobody can
 * answer), Open and Save fall back to an upload input and a download.
 */

/** The parts of the File System Access API we use (not yet in TypeScript's DOM types). */
export interface FileHandle {
  readonly name: string;
  getFile(): Promise<File>;
  createWritable(): Promise<{ write(data: string | Blob): Promise<void>; close(): Promise<void> }>;
}

interface PickerType {
  description: string;
  accept: Record<string, string[]>;
}

interface FileAccessWindow {
  showOpenFilePicker(options: {
    types: PickerType[];
    excludeAcceptAllOption?: boolean;
    multiple?: boolean;
  }): Promise<FileHandle[]>;
  showSaveFilePicker(options: { suggestedName: string; types: PickerType[] }): Promise<FileHandle>;
}

export const SCENE_FILE_TYPES: PickerType[] = [
  { description: 'Energy Brushes scene', accept: { 'application/json': ['.json'] } },
];

export const DEFAULT_FILE_NAME = 'scene.json';

/** The picker API, or null to use the upload/download fallback. */
export function fileAccess(): FileAccessWindow | null {
  if (typeof window === 'undefined' || navigator.webdriver) return null;
  const w = window as unknown as Partial<FileAccessWindow>;
  return typeof w.showOpenFilePicker === 'function' && typeof w.showSaveFilePicker === 'function'
    ? (w as FileAccessWindow)
    : null;
}

/** The current file: Save writes back to it (a handle) or suggests its name (a download). */
export const currentFile: { name: string | null; handle: FileHandle | null } = {
  name: null,
  handle: null,
};

/** The user closed the picker: not an error to report. */
export function isAbort(err: unknown): boolean {
  return err instanceof DOMException && err.name === 'AbortError';
}

export function errorText(err: unknown): string {
  if (err instanceof Error || err instanceof DOMException) return err.message || err.name;
  return String(err);
}
