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

/** The file input still waiting for a file. */
let waiting: ((file: File | null) => void) | null = null;

/**
 * A file chosen with a hidden file input (the upload fallback of Open, and Import's
 * chooser), in the document: some browsers ignore detached ones. Null if dismissed.
 */
export function pickWithInput(accept: string): Promise<File | null> {
  // Browsers without the input's cancel event never say the last chooser was closed:
  // a new pick gives up on it, rather than being blocked by it forever.
  waiting?.(null);
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = accept;
    input.hidden = true;
    const done = (file: File | null): void => {
      if (waiting === done) waiting = null;
      input.remove();
      resolve(file);
    };
    waiting = done;
    input.addEventListener('change', () => done(input.files?.[0] ?? null), { once: true });
    // Fired when the chooser is dismissed (Chromium 113+, Firefox 91+, Safari 16.4+).
    input.addEventListener('cancel', () => done(null), { once: true });
    document.body.append(input);
    input.click();
  });
}
