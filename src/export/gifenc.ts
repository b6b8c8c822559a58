import * as gifencModule from 'gifenc';
import type { Gifenc } from 'gifenc';

/**
 * gifenc's functions, however the package was resolved. Node loads its CommonJS
 * build, where only the default import exists and is the whole API; bundlers
 * (Vite, Vitest) load its ES build, where the API is named exports and the
 * default is `GIFEncoder` alone.
 */
export const gifenc: Gifenc =
  'quantize' in gifencModule
    ? (gifencModule as unknown as Gifenc)
    : (gifencModule as unknown as { default: Gifenc }).default;
