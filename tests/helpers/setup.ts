/** Per-file test setup: close the shared Chromium once a file's tests are done. */
import { afterAll } from 'vitest';
import { closeGpu } from './gpu.ts';

afterAll(closeGpu);
