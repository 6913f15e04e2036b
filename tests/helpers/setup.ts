/** Per-file test setup: the bundled fonts loaded (text nodes lay out at once); close the shared Chromium once a file's tests are done. */
import { afterAll } from 'vitest';
import { loadFontsSync } from '../../src/cli/fonts.ts';
import { closeGpu } from './gpu.ts';

loadFontsSync();
afterAll(closeGpu);
