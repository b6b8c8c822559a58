// The layer-step worker's entry (see parallelWorld.ts): registers tsx, as the bin
// does, so the worker can load the TypeScript sources.
import { register } from 'tsx/esm/api';

register();
await import('./stepWorker.ts');
