/**
 * A short notice over the viewport: why a drag did nothing (the gizmo or a
 * handle on a number given by an expression). It goes after a few seconds.
 */
import { h } from '../dom.ts';

export const NOTICE_MS = 6000;

export class ViewportNotice {
  readonly element: HTMLElement;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(viewport: HTMLElement) {
    this.element = h('div', { class: 'viewport-notice', role: 'status', hidden: true });
    viewport.append(this.element);
  }

  show(text: string): void {
    this.element.textContent = text;
    this.element.hidden = false;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => { this.element.hidden = true; }, NOTICE_MS);
  }
}
