import { readdirSync, readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

export default defineConfig({
  build: {
    target: 'es2022',
    sourcemap: true,
  },
  server: { host: 'localhost' },
  preview: { host: 'localhost' },
  plugins: [
    opThumbnails(),
    // The dev server serves the viewer element from source where the build puts its library file.
    {
      name: 'isoform-viewer-dev',
      apply: 'serve',
      configureServer(server) {
        server.middlewares.use((req, _res, next) => {
          if (req.url === '/viewer/isoform-viewer.js') req.url = '/src/viewer/index.ts';
          next();
        });
      },
    },
    // Offline: a service worker precaches everything the editor needs; a new
    // version waits until the person chooses to reload (src/ui/offline.ts).
    VitePWA({
      registerType: 'prompt',
      injectRegister: false,
      includeAssets: ['icon.svg', 'examples/*.json', 'examples/*.png'],
      workbox: {
        globPatterns: ['**/*.{js,css,html,svg,png,json,webmanifest,ttf}'],
        maximumFileSizeToCacheInBytes: 8 * 1024 * 1024,
      },
      manifest: {
        name: 'Isoform',
        short_name: 'Isoform',
        description: 'An offline-first editor for scenes of signed distance functions, on WebGPU.',
        theme_color: '#1d2430',
        background_color: '#141a22',
        display: 'standalone',
        start_url: '/',
        icons: [
          { src: '/icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: '/icon-512.png', sizes: '512x512', type: 'image/png' },
          { src: '/icon.svg', sizes: 'any', type: 'image/svg+xml' },
        ],
      },
    }),
  ],
});

/**
 * The op thumbnails of docs/ops (rendered by `npm run docs:ops`) at /ops/,
 * for the add palette: served from the folder in dev, copied into the build
 * (and so precached for offline use).
 */
function opThumbnails(): Plugin {
  const dir = 'docs/ops';
  const pngs = () => readdirSync(dir).filter((f) => /^[A-Za-z0-9]+\.png$/.test(f));
  return {
    name: 'isoform-op-thumbnails',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /^\/ops\/([A-Za-z0-9]+\.png)$/.exec(req.url ?? '');
        if (!m || !pngs().includes(m[1]!)) return next();
        res.setHeader('Content-Type', 'image/png');
        res.end(readFileSync(`${dir}/${m[1]}`));
      });
    },
    generateBundle() {
      for (const f of pngs()) this.emitFile({ type: 'asset', fileName: `ops/${f}`, source: readFileSync(`${dir}/${f}`) });
    },
  };
}
