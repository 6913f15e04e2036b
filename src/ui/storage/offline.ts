/**
 * Offline support: registers the service worker that precaches the editor
 * (vite-plugin-pwa), and when a new version has been deployed offers a reload
 * instead of swapping code under the person's feet.
 */
import { registerSW } from 'virtual:pwa-register';
import { h } from '../dom.ts';

export function startOffline(): void {
  if (!('serviceWorker' in navigator)) return;
  const update = registerSW({
    onNeedRefresh() {
      const banner = h('div', { class: 'update-banner', role: 'status' },
        'A new version of Isoform is ready. ',
        h('button', { class: 'button primary' }, 'Reload'),
        h('button', { class: 'button' }, 'Later'));
      const [reload, later] = banner.querySelectorAll('button');
      reload!.addEventListener('click', () => void update(true));
      later!.addEventListener('click', () => banner.remove());
      document.body.append(banner);
    },
  });
}
