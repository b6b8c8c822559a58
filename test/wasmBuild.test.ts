import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { compileKernel, KERNELS, moduleText } from '../scripts/build-wasm.ts';

describe('the committed WebAssembly kernels', () => {
  for (const kernel of KERNELS) {
    it(`${kernel.out} is what ${kernel.source} compiles to (else: npm run wasm)`, async () => {
      const fresh = moduleText(kernel, await compileKernel(kernel.source));
      expect(readFileSync(kernel.out, 'utf8')).toBe(fresh);
    }, 60_000);
  }
});
