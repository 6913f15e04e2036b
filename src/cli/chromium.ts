/**
 * Where the system Chromium is and how to start it with WebGPU on
 * SwiftShader, so no GPU is needed (docs/testing.md says why each flag).
 * `isoform render` and `snapshot`, the tests and the docs scripts all start
 * this one; Playwright's own browser downloads are not needed.
 */
import { existsSync } from 'node:fs';

export const chromiumPath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** What to do when there is no browser where CHROMIUM_PATH (or the default) says. */
export const missingChromium = (path = chromiumPath): string =>
  `Chromium was not found at ${path}. Install it (Debian/Ubuntu: apt-get install -y chromium libvulkan1) ` +
  'or set CHROMIUM_PATH to a Chromium or Chrome binary.';

export function assertChromium(): void {
  if (!existsSync(chromiumPath)) throw new Error(missingChromium());
}

export const chromiumArgs = [
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan',
  // WebGL (the gizmo overlay) on SwiftShader through ANGLE; with --use-angle=vulkan there is no WebGL at all.
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--use-vulkan=swiftshader',
  '--use-webgpu-adapter=swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
];
