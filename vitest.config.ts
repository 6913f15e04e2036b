import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/helpers/setup.ts'],
    testTimeout: 60000,
    hookTimeout: 60000,
    // Vitest's default leaves a core idle (one worker on two cores). Most files here
    // are single-threaded JavaScript or wait on a headless Chromium, so one worker a
    // core halves the suite on a two-core machine (543 s to 299 s measured).
    maxWorkers: Math.max(1, availableParallelism()),
  },
});
