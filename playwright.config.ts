import { defineConfig } from '@playwright/test';
import { assertChromium, chromiumArgs, chromiumPath } from './e2e/chromium.ts';

assertChromium();

export default defineConfig({
  testDir: 'e2e',
  timeout: 60_000,
  expect: { timeout: 15_000, toHaveScreenshot: { maxDiffPixelRatio: 0.02, threshold: 0.15, stylePath: 'e2e/screenshot.css' } },
  fullyParallel: false,
  workers: 1,
  reporter: [['list']],
  snapshotPathTemplate: '{testDir}/reference/{arg}{ext}',
  use: {
    baseURL: 'http://localhost:4173',
    viewport: { width: 760, height: 420 },
    launchOptions: { executablePath: chromiumPath, args: chromiumArgs },
  },
  webServer: {
    command: 'npx vite preview --port 4173 --strictPort',
    url: 'http://localhost:4173',
    reuseExistingServer: !process.env.CI,
    timeout: 60_000,
  },
});
