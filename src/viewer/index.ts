/**
 * The embeddable viewer: importing this module (or loading the built
 * `isoform-viewer.js`) defines `<isoform-viewer>`. No editor code: no panels,
 * gizmos, history or three.js.
 */
import { IsoformViewer } from './element.ts';

export { IsoformViewer, viewerStats, type ViewerErrorDetail, type ViewerErrorType } from './element.ts';

if (typeof customElements !== 'undefined' && !customElements.get('isoform-viewer')) {
  customElements.define('isoform-viewer', IsoformViewer);
}

declare global {
  interface HTMLElementTagNameMap {
    'isoform-viewer': IsoformViewer;
  }
}
