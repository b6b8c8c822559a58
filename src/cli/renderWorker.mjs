// The render worker's entry (see renderPipeline.ts). A worker thread does not inherit
// the tsx loader that `bin/energy-brushes.mjs` registers in the main thread, so it
// registers its own before loading the TypeScript; under `tsx` or `node --import tsx`
// a second registration is harmless.
import { register } from 'tsx/esm/api';

register();
await import('./renderWorker.ts');
