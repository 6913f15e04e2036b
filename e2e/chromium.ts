/** The system Chromium and its SwiftShader flags, shared with `isoform render` (src/cli/chromium.ts). */
export { assertChromium, chromiumArgs, chromiumPath } from '../src/cli/chromium.ts';
