/**
 * The outliner's and the inspector's widths: a bar at each one's inner edge
 * drags it wider or narrower (arrow keys too, when the bar has focus;
 * double-click: back to the default). Widths are remembered in this browser.
 */
import { h } from './dom.ts';

const KEY = 'isoform.panelWidths';
const LIMITS = { outliner: [140, 520], inspector: [220, 560] } as const;
const DEFAULTS = { outliner: 220, inspector: 280 } as const;
type Side = keyof typeof LIMITS;

function read(): Partial<Record<Side, number>> {
  try {
    const v = JSON.parse(localStorage.getItem(KEY) ?? '{}') as Record<string, unknown>;
    return Object.fromEntries(Object.entries(v).filter(([k, n]) => k in LIMITS && typeof n === 'number' && Number.isFinite(n)));
  } catch {
    return {};
  }
}

export function installSplitters(app: HTMLElement): void {
  const widths: Record<Side, number> = { ...DEFAULTS, ...read() };
  const apply = (side: Side, w: number) => {
    // Never so wide that the viewport goes under 240 px.
    const room = Math.max(LIMITS[side][0], innerWidth - 240 - (side === 'outliner' ? widths.inspector : widths.outliner));
    widths[side] = Math.round(Math.max(LIMITS[side][0], Math.min(LIMITS[side][1], room, w)));
    app.style.setProperty(`--${side}-width`, `${widths[side]}px`);
    bars[side].setAttribute('aria-valuenow', String(widths[side]));
  };
  const save = () => { try { localStorage.setItem(KEY, JSON.stringify(widths)); } catch { /* not remembered */ } };
  const bar = (side: Side) => h('div', {
    class: `splitter splitter-${side}`, role: 'separator', tabindex: 0, 'aria-orientation': 'vertical',
    'aria-label': `${side === 'outliner' ? 'Outliner' : 'Inspector'} width`, 'aria-valuemin': LIMITS[side][0], 'aria-valuemax': LIMITS[side][1],
    title: 'Drag to resize (double-click: default width)',
  });
  const bars = { outliner: bar('outliner'), inspector: bar('inspector') };
  for (const side of ['outliner', 'inspector'] as const) {
    const el = bars[side];
    el.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      el.setPointerCapture(e.pointerId);
      const x0 = e.clientX, w0 = widths[side];
      const move = (m: PointerEvent) => apply(side, w0 + (side === 'outliner' ? m.clientX - x0 : x0 - m.clientX));
      const up = () => {
        el.removeEventListener('pointermove', move);
        el.removeEventListener('pointerup', up);
        save();
      };
      el.addEventListener('pointermove', move);
      el.addEventListener('pointerup', up);
    });
    el.addEventListener('dblclick', () => { apply(side, DEFAULTS[side]); save(); });
    el.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 40 : 10;
      const sign = side === 'outliner' ? 1 : -1;
      if (e.key === 'ArrowRight') apply(side, widths[side] + sign * step);
      else if (e.key === 'ArrowLeft') apply(side, widths[side] - sign * step);
      else return;
      e.preventDefault();
      save();
    });
  }
  app.append(bars.outliner, bars.inspector);
  apply('outliner', widths.outliner);
  apply('inspector', widths.inspector);
}
