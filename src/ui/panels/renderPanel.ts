/**
 * The Render panel (the "Render" button over the viewport): the document's
 * render settings, each a value (no rebuild), each change one undo step
 * (a slider drag coalesces). Lighting, shadows, occlusion, exposure, fog, the
 * environment and the march's own limits. While it is open the viewport shows
 * a sun to drag the light direction with (src/ui/viewHandles.ts).
 */
import { ENVIRONMENTS, setRender, type RenderSettings } from '../../scene/index.ts';
import { h } from '../dom.ts';
import { checkField, colorField, numberField, selectField, vec3Field, type Field } from './fields.ts';
import type { Store } from '../pipeline/store.ts';

type Key = keyof RenderSettings;

const ENVIRONMENT_LABELS: Record<RenderSettings['environment'], string> = { sky: 'Sky gradient', studio: 'Studio (image)' };

export class RenderPanel {
  readonly button: HTMLButtonElement;
  private readonly panel: HTMLElement;
  private readonly updaters: ((r: RenderSettings) => void)[] = [];

  constructor(viewport: HTMLElement, private readonly store: Store) {
    this.button = h('button', { class: 'gizmo-button', title: 'Render settings: light, shadows, occlusion, exposure, fog, march limits', 'aria-expanded': 'false' }, 'Render');
    this.panel = h('section', { class: 'render-panel', role: 'region', 'aria-label': 'Render settings', hidden: '' });
    this.button.addEventListener('click', () => this.toggle());
    viewport.append(this.panel);
    const r = store.doc.render;
    const edit = (key: Key, label: string) => (v: unknown) => this.store.apply(`Render: ${label}`, (d) => setRender(d, { [key]: v }), `render:${key}`);
    const commit = () => this.store.commit();
    const add = <T>(field: Field<T>, read: (r: RenderSettings) => T) => {
      this.panel.append(field.element);
      this.updaters.push((s) => field.update(read(s)));
    };
    this.panel.append(h('h3', { class: 'section' }, 'Light'));
    add(vec3Field({ label: 'Light direction', value: r.lightDirection, step: 0.05, help: 'Towards the key light (any length, not zero).', onInput: edit('lightDirection', 'light direction'), onCommit: commit }), (s) => s.lightDirection);
    add(checkField({ label: 'Shadows', value: r.shadows, help: 'Soft shadows from the key light.', onChange: edit('shadows', 'shadows') }), (s) => s.shadows);
    add(numberField({ label: 'Shadow sharpness', value: r.shadowSoftness, range: [2, 64], step: 0.5, help: 'k of the soft-shadow estimate: small is soft, large is hard.', onInput: edit('shadowSoftness', 'shadow sharpness'), onCommit: commit }), (s) => s.shadowSoftness);
    add(checkField({ label: 'Occlusion', value: r.ambientOcclusion, help: 'Ambient occlusion: darkens creases and contacts (five field samples along the normal).', onChange: edit('ambientOcclusion', 'occlusion') }), (s) => s.ambientOcclusion);
    add(numberField({ label: 'Occlusion strength', value: r.aoStrength, range: [0, 1], step: 0.05, onInput: edit('aoStrength', 'occlusion strength'), onCommit: commit }), (s) => s.aoStrength);
    add(numberField({ label: 'Exposure', value: r.exposure, range: [0.25, 4], step: 0.05, help: 'Multiplies the light before the display curve.', onInput: edit('exposure', 'exposure'), onCommit: commit }), (s) => s.exposure);
    add(numberField({ label: 'Fog', value: r.fog, range: [0, 0.02], step: 0.0002, help: 'Density of the fog towards the sky (0: none).', onInput: edit('fog', 'fog'), onCommit: commit }), (s) => s.fog);
    this.panel.append(h('h3', { class: 'section' }, 'Environment'));
    add(selectField({
      label: 'Environment', value: r.environment, structural: false,
      options: ENVIRONMENTS.map((e) => ({ value: e, label: ENVIRONMENT_LABELS[e] })),
      help: 'Lights the scene from all around and fills the background: the sky colour\'s gradient, or an image.',
      onChange: (v) => { const err = edit('environment', 'environment')(v); this.store.commit(); return err; },
    }), (s) => s.environment);
    add(numberField({ label: 'Environment light', value: r.environmentIntensity, range: [0, 4], step: 0.05, help: 'How strongly the environment lights the scene (the background is not changed).', onInput: edit('environmentIntensity', 'environment light'), onCommit: commit }), (s) => s.environmentIntensity);
    add(colorField({ label: 'Sky', value: r.background, onInput: edit('background', 'sky'), onCommit: commit }), (s) => s.background);
    this.panel.append(h('h3', { class: 'section' }, 'Printing'));
    add(numberField({ label: 'Min wall', value: r.minWall, range: [0.001, 0.5], step: 0.001, help: 'The Thickness view (View menu) shows walls thinner than this in red: what a printer cannot make.', onInput: edit('minWall', 'min wall'), onCommit: commit }), (s) => s.minWall);
    this.panel.append(h('h3', { class: 'section' }, 'March'));
    add(numberField({ label: 'Max steps', value: r.maxSteps, range: [16, 512], step: 1, help: 'Steps per ray before it gives up (the Overstep view shows where rays run out).', onInput: (v) => edit('maxSteps', 'max steps')(Math.round(v)), onCommit: commit }), (s) => s.maxSteps);
    add(numberField({ label: 'Max distance', value: r.maxDistance, range: [5, 500], step: 1, help: 'How far a ray goes before it counts as sky.', onInput: edit('maxDistance', 'max distance'), onCommit: commit }), (s) => s.maxDistance);
    add(numberField({ label: 'Hit epsilon (px)', value: r.hitEpsilon, range: [0.01, 4], step: 0.01, help: 'A ray hits when the field is below this fraction of its pixel\'s size there: smaller is more exact and costs more steps.', onInput: edit('hitEpsilon', 'hit epsilon'), onCommit: commit }), (s) => s.hitEpsilon);
    store.subscribe((e) => {
      if (e === 'document' || e === 'opened') for (const u of this.updaters) u(this.store.doc.render);
    });
  }

  get open(): boolean {
    return !this.panel.hidden;
  }

  /** Told when the panel opens or closes (the light's handle shows while it is open). */
  onToggle: (() => void) | null = null;

  toggle(open = this.panel.hidden): void {
    this.panel.hidden = !open;
    // Below the button, wherever the viewport's bar has wrapped it to.
    const parent = this.panel.parentElement;
    if (open && parent) this.panel.style.top = `${Math.max(40, this.button.getBoundingClientRect().bottom - parent.getBoundingClientRect().top + 6)}px`;
    this.button.setAttribute('aria-expanded', String(open));
    this.button.setAttribute('aria-pressed', String(open));
    this.onToggle?.();
  }
}
