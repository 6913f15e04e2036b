/** Editor entry point. */
import { createDefaultScene, formatErrors, openShareFragment, SHARE_PREFIX, validateDocument } from '../scene/index.ts';
import { App } from './app.ts';
import { Autosave } from './autosave.ts';
import { startOffline } from './offline.ts';
import './styles.css';

const q = <T extends Element>(sel: string) => {
  const el = document.querySelector<T>(sel);
  if (!el) throw new Error(`index.html lacks ${sel}`);
  return el;
};

const app = new App({
  toolbar: q('.toolbar'),
  outliner: q('.outliner'),
  inspector: q('.inspector'),
  diagnostics: q('.diagnostics'),
  viewport: q('.viewport'),
  canvas: q<HTMLCanvasElement>('.viewport-canvas'),
  message: q('.viewport-message'),
}, createDefaultScene());

const nextFrame = () => new Promise<void>((r) => requestAnimationFrame(() => r()));

/** Brings back the autosaved document (if any), then keeps saving every change. */
async function startAutosave(): Promise<Autosave | null> {
  const autosave = await Autosave.open();
  if (!autosave) {
    app.store.say({ kind: 'info', text: 'This browser keeps no storage here, so work is not autosaved.' });
    await openSharedLink(null);
    return null;
  }
  const r = await autosave.restore();
  if (r.kind === 'restored') {
    app.store.load(r.doc);
    app.files.markSaved();
  }
  else if (r.kind === 'unreadable') {
    app.store.say({ kind: 'error', text: `The autosaved scene could not be read (kept aside as "${r.keptAs}"): ${r.message}. Starting from the default scene.` });
  }
  await openSharedLink(autosave);
  app.store.subscribe((e) => { if (e === 'document') autosave.schedule(app.store.doc); });
  return autosave;
}
/** A `#scene=...` link opens its scene; the work it replaces stays in storage, and a bad link changes nothing. */
async function openSharedLink(autosave: Autosave | null): Promise<void> {
  if (!location.hash.startsWith(SHARE_PREFIX)) return;
  const r = openShareFragment(location.hash);
  // The fragment has done its job; edits from here on are the person's own document.
  history.replaceState(null, '', location.pathname + location.search);
  if (!r.ok) {
    app.store.say({ kind: 'error', text: `${r.error}. The open document is unchanged.` });
    return;
  }
  const kept = await autosave?.keepAside('before-link');
  app.store.load(r.doc);
  app.files.markSaved();
  app.store.say({ kind: 'info', text: `Opened the scene from the link${kept ? `; your previous work is kept as "${kept}"` : ''}` });
}

const autosaving = startAutosave();
startOffline();

/** Hooks for tests and benchmarks; not an API for scene authors. */
const hooks = {
  app,
  get doc() { return app.store.doc; },
  get stats() { return app.renderer?.stats ?? null; },
  get pipelineBuilds() { return app.renderer?.stats.pipelineBuilds ?? 0; },
  get wgsl() { return app.compiled?.wgsl ?? ''; },
  ready: autosaving.then(() => app.start()),
  /** Writes any pending autosave now and resolves when it is stored. */
  flushAutosave: async () => { await (await autosaving)?.flush(); },
  select: (id: string | null) => app.store.select(id),
  breakNextCompile: () => app.breakNextCompile(),
  /** Replaces the document with a JSON value (benchmarks load their scenes this way). */
  load(json: unknown): void {
    const r = validateDocument(json);
    if (!r.ok) throw new Error(formatErrors(r.errors));
    app.store.load(r.doc);
  },
  /** Draws `count` frames one after another and returns each one's milliseconds until the GPU finished. */
  async timeFrames(count: number): Promise<number[]> {
    const r = app.renderer;
    if (!r) return [];
    const times: number[] = [];
    for (let i = 0; i < count; i++) {
      const t0 = performance.now();
      r.draw();
      await r.finished();
      times.push(performance.now() - t0);
    }
    return times;
  },
  /** Resolves once every build has settled, the last frame is drawn and the GPU is done. */
  async idle(): Promise<void> {
    await hooks.ready;
    const r = app.renderer;
    if (!r) return;
    for (let i = 0; i < 100; i++) {
      await r.whenBuilt();
      await nextFrame();
      if (!r.framePending) break;
    }
    await r.finished();
  },
};
(window as unknown as { __isoform: typeof hooks }).__isoform = hooks;
