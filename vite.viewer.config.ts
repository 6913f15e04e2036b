/**
 * The `<isoform-viewer>` library build: `dist/viewer/isoform-viewer.js` (an ES
 * module) and, with VIEWER_FORMAT=iife, `isoform-viewer.iife.js` (one file for
 * a plain script tag), built separately so that the plain script has no
 * `import.meta` (it finds its own URL from `document.currentScript`).
 * Prints each file's gzipped size, and copies the environment images beside
 * them (a viewer finds `environments/<name>.png` next to its script), and the
 * fonts (`fonts/`, for text).
 */
import { cpSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { defineConfig, type Plugin } from 'vite';

const outDir = 'dist/viewer';
const iife = process.env.VIEWER_FORMAT === 'iife';

function gzipReport(): Plugin {
  return {
    name: 'isoform-viewer-size',
    writeBundle(_, bundle) {
      for (const file of Object.keys(bundle).filter((f) => f.endsWith('.js'))) {
        const bytes = readFileSync(`${outDir}/${file}`);
        const gz = gzipSync(bytes, { level: 9 }).length;
        console.log(`isoform-viewer size: ${file} ${(bytes.length / 1024).toFixed(1)} KB, ${(gz / 1024).toFixed(1)} KB gzipped`);
      }
      cpSync('public/environments', `${outDir}/environments`, { recursive: true });
      cpSync('public/fonts', `${outDir}/fonts`, { recursive: true });
    },
  };
}

export default defineConfig({
  publicDir: false,
  // A plain script has no import.meta: page.ts then takes document.currentScript.
  define: iife ? { 'import.meta.url': 'undefined' } : {},
  build: {
    target: 'es2022',
    outDir,
    emptyOutDir: !iife,
    sourcemap: true,
    lib: {
      entry: 'src/viewer/index.ts',
      name: 'IsoformViewer',
      formats: [iife ? 'iife' : 'es'],
      fileName: (format) => (format === 'es' ? 'isoform-viewer.js' : 'isoform-viewer.iife.js'),
    },
  },
  plugins: [gzipReport()],
});
