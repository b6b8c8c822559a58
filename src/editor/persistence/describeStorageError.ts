/** What went wrong with the browser's storage, in words a person can act on. */
export function describeStorageError(err: unknown): string {
  const name = err instanceof Error || err instanceof DOMException ? err.name : '';
  const message = err instanceof Error || err instanceof DOMException ? err.message : String(err);
  if (name === 'QuotaExceededError' || /quota/i.test(message)) {
    return "the browser's storage for this page is full. Use Save to keep your work in a file.";
  }
  if (
    typeof indexedDB === 'undefined' ||
    name === 'SecurityError' ||
    name === 'InvalidStateError' ||
    name === 'UnknownError'
  ) {
    return `this browser does not let the page store data here (${message || name}). Use Save to keep your work in a file.`;
  }
  return `${message || name || 'unknown error'}. Use Save to keep your work in a file.`;
}
