/**
 * The `<isoform-viewer>` library build: `dist/viewer/isoform-viewer.js` (an ES
 * module) and `isoform-viewer.iife.js` (one file for a plain script tag).
 * Prints each file's gzipped size, and copies the environment images beside
 * them (a viewer finds `environments/<name>.png` next to its script).
 */
import { cpSync, readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { defineConfig, type Plugin } from 'vite';

const outDir = 'dist/viewer';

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
    },
  };
}

export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    outDir,
    emptyOutDir: true,
    sourcemap: true,
    lib: {
      entry: 'src/viewer/index.ts',
      name: 'IsoformViewer',
      formats: ['es', 'iife'],
      fileName: (format) => (format === 'es' ? 'isoform-viewer.js' : 'isoform-viewer.iife.js'),
    },
  },
  plugins: [gzipReport()],
});
