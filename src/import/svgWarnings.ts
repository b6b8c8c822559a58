/**
 * What an SVG import left out or changed, one line per kind with a count, so that
 * nothing is dropped without a word: `3 × text: skipped`.
 */
export class SvgWarnings {
  private readonly kinds = new Map<string, { count: number; detail: string }>();

  /** Counts one more of `kind`; the first detail given is the one shown. */
  add(kind: string, detail: string): void {
    const k = this.kinds.get(kind);
    if (k) k.count++;
    else this.kinds.set(kind, { count: 1, detail });
  }

  lines(): string[] {
    return [...this.kinds].map(([kind, { count, detail }]) => `${count} × ${kind}: ${detail}`);
  }
}
