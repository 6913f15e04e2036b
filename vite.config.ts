import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

export default defineConfig({
  build: {
    target: 'es2022',
    sourcemap: true,
  },
  server: { host: 'localhost' },
  preview: { host: 'localhost' },
  plugins: [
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
        globPatterns: ['**/*.{js,css,html,svg,png,json,webmanifest}'],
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
