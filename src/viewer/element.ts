/**
 * `<isoform-viewer>`: plays an Isoform scene on any page, without the editor.
 *
 *   <isoform-viewer src="scene.json" camera-orbit="30deg 20deg 4m" auto-rotate alt="A dice"></isoform-viewer>
 *
 * Attributes (each also a property): `src`, `camera-orbit`, `auto-rotate`,
 * `interaction` (orbit | none), `debug-view` (shaded, normals, steps, ...),
 * `render-scale`, `loading` (lazy | eager), `alt`, `poster`. The scene can
 * also come from a `scene` / `document` property or from a child
 * `<script type="application/json">` (data, which a strict
 * Content-Security-Policy allows). Scripting: `setValue(nodeId, param, value)`
 * and `values` drive runtime values through the uniform path only (no
 * recompile). Events: `load`, `rendered` (the first frame of a document is
 * finished on the GPU, its environment image included; `rendered` is also a
 * promise property), `error` ({ type, message }), `camera-change`. For
 * snapshot tests, `globalThis.ISOFORM_VIEWER_STILL = true` (set before the
 * script runs; `isoform/testing` does it) keeps auto-rotate from turning
 * and keeps the buffer pipeline at rest, so a snapshot never meets the swap
 * to the rest pipeline (whose pixels may differ in the last bit).
 *
 * Every viewer on a page shares one GPUDevice and one pipeline cache (page.ts), so a
 * scene structure shown by several viewers compiles once. Nothing here
 * throws into the host page: bad input fires `error` and shows the fallback
 * (the `fallback` slot, the poster, and the reason).
 */
import { marchStepOf, prepareScene, type CompiledScene } from '../codegen/live.ts';
import { restModule } from '../codegen/rest.ts';
import { findParam, getOp } from '../ops/index.ts';
import {
  DEBUG_VIEWS, PresentationError, Renderer, ShaderCompileError, WebGpuUnavailableError,
} from '../renderer/index.ts';
import {
  documentFonts, documentJson, findNode, formatErrors, nodeParamDecls, setColor, setParam, setTransform, validateDocument, walk,
  type EditResult, type SceneDocument, type Vec3,
} from '../scene/index.ts';
import { environmentMap, fontsFolder, onLost, scriptBase, sharedGpu, sharedNow } from './page.ts';
import { loadFonts } from '../text/fonts.ts';
import { fontFetcher } from '../text/fetchFont.ts';
import { clampElevation, formatOrbit, inverseViewProjection, orbitFrom, orbitPosition, parseOrbit, type Orbit } from './orbit.ts';

export type ViewerErrorType = 'fetch' | 'parse' | 'invalid' | 'webgpu' | 'compile' | 'device-lost' | 'value';

export interface ViewerErrorDetail {
  readonly type: ViewerErrorType;
  readonly message: string;
}

/** `debug-view` values: the renderer's views by their ids (shaded, albedo, normals, ids, steps, cost, depth, ao, slice, overstep, finish). */
const VIEWS: Record<string, number> = Object.fromEntries(DEBUG_VIEWS.map((v) => [v.id, v.value]));

/** What the page's viewers have built: for tests, benchmarks and the curious. */
export async function viewerStats(): Promise<{ pipelines: number; viewers: number }> {
  const s = await sharedNow();
  return { pipelines: s?.cache.builds ?? 0, viewers: live.size };
}
const live = new Set<IsoformViewer>();

const css = `
:host { display: inline-block; position: relative; width: 300px; height: 200px; overflow: hidden; contain: content; background: #9eb3cc; }
:host([hidden]) { display: none; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; outline: none; }
:host([interaction="none"]) canvas { touch-action: auto; }
.poster { position: absolute; inset: 0; width: 100%; height: 100%; object-fit: cover; }
.fallback { position: absolute; inset: 0; display: flex; flex-direction: column; align-items: center; justify-content: center; gap: 6px; padding: 12px; box-sizing: border-box; text-align: center; font: 13px system-ui, sans-serif; color: #1d2430; }
.reason { max-width: 40em; max-height: 60%; overflow: auto; background: #ffffffcc; border-radius: 4px; padding: 4px 8px; }
[hidden] { display: none !important; }
`;

function styleSheet(): CSSStyleSheet | null {
  try {
    const s = new CSSStyleSheet();
    s.replaceSync(css);
    return s;
  } catch {
    return null;
  }
}
let sheet: CSSStyleSheet | null | undefined;

export class IsoformViewer extends HTMLElement {
  static readonly observedAttributes = ['src', 'camera-orbit', 'auto-rotate', 'interaction', 'debug-view', 'render-scale', 'loading', 'alt', 'poster', 'environment-src'];

  private readonly canvas: HTMLCanvasElement;
  private readonly posterImg: HTMLImageElement;
  private readonly fallbackBox: HTMLElement;
  private readonly reasonText: HTMLElement;
  private renderer: Renderer | null = null;
  private compiled: CompiledScene | null = null;
  private doc: SceneDocument | null = null;
  private orbit: Orbit = { azimuth: 37, elevation: 25, distance: 5 };
  private target: Vec3 = [0, 0.4, 0];
  private fov = 45;
  private projection: 'perspective' | 'orthographic' = 'perspective';
  /** The orbit set by `camera-orbit`, kept until a document's own view is replaced by it. */
  private orbitAttr: Orbit | null = null;
  private visible = false;
  private started = false;
  private loadToken = 0;
  private resizeObserver: ResizeObserver | null = null;
  private intersection: IntersectionObserver | null = null;
  private spinFrame = 0;
  private dragging: { x: number; y: number; id: number } | null = null;
  private loaded = false;
  private readonly lost = (message: string) => this.deviceLost(message);

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    sheet ??= styleSheet();
    if (sheet) root.adoptedStyleSheets = [sheet];
    else {
      const style = document.createElement('style');
      style.textContent = css;
      root.append(style);
    }
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('part', 'canvas');
    this.posterImg = document.createElement('img');
    this.posterImg.className = 'poster';
    this.posterImg.setAttribute('part', 'poster');
    this.posterImg.alt = '';
    this.posterImg.hidden = true;
    this.fallbackBox = document.createElement('div');
    this.fallbackBox.className = 'fallback';
    this.fallbackBox.setAttribute('part', 'fallback');
    this.fallbackBox.hidden = true;
    const slot = document.createElement('slot');
    slot.name = 'fallback';
    this.reasonText = document.createElement('div');
    this.reasonText.className = 'reason';
    this.reasonText.setAttribute('role', 'alert');
    this.fallbackBox.append(slot, this.reasonText);
    root.append(this.canvas, this.posterImg, this.fallbackBox);
    this.installInteraction();
  }

  // --- attributes as properties

  get src(): string { return this.getAttribute('src') ?? ''; }
  set src(v: string) { this.setAttribute('src', v); }
  get cameraOrbit(): string { return formatOrbit(this.orbit); }
  set cameraOrbit(v: string) { this.setAttribute('camera-orbit', v); }
  get autoRotate(): boolean { return this.hasAttribute('auto-rotate'); }
  set autoRotate(v: boolean) { this.toggleAttribute('auto-rotate', v); }
  get interaction(): 'orbit' | 'none' { return this.getAttribute('interaction') === 'none' ? 'none' : 'orbit'; }
  set interaction(v: 'orbit' | 'none') { this.setAttribute('interaction', v); }
  get debugView(): string { const v = this.getAttribute('debug-view'); return v && v in VIEWS ? v : 'shaded'; }
  set debugView(v: string) { this.setAttribute('debug-view', v); }
  get renderScale(): number {
    const v = Number(this.getAttribute('render-scale') ?? '1');
    return Number.isFinite(v) && v > 0 ? Math.min(2, Math.max(0.1, v)) : 1;
  }
  set renderScale(v: number) { this.setAttribute('render-scale', String(v)); }
  get loading(): 'lazy' | 'eager' { return this.getAttribute('loading') === 'eager' ? 'eager' : 'lazy'; }
  set loading(v: 'lazy' | 'eager') { this.setAttribute('loading', v); }
  get alt(): string { return this.getAttribute('alt') ?? ''; }
  set alt(v: string) { this.setAttribute('alt', v); }
  get poster(): string { return this.getAttribute('poster') ?? ''; }
  set poster(v: string) { this.setAttribute('poster', v); }

  /** Whether the scene is on screen (the first frame was drawn). */
  get isLoaded(): boolean { return this.loaded; }

  /**
   * Resolves when the document being shown has its first frame finished on
   * the GPU (a new document gives a new promise); rejects with the error
   * that stopped it. Snapshot tests wait on it before taking a picture.
   */
  get rendered(): Promise<void> { return this.renderedNow.promise; }
  private renderedNow = settleable();

  /** The scene shown, or null before one loaded. Setting it swaps the whole scene (invalid: `error`, the old one stays). */
  get document(): SceneDocument | null { return this.doc; }
  set document(value: unknown) { void this.load(Promise.resolve(value)); }
  get scene(): SceneDocument | null { return this.doc; }
  set scene(value: unknown) { this.document = value; }

  /** Every node's runtime values by node id: its parameters, position, rotation, scale and colour. */
  get values(): Record<string, Record<string, unknown>> {
    const out: Record<string, Record<string, unknown>> = {};
    if (!this.doc) return out;
    walk(this.doc.root, (n) => {
      const runtime = Object.fromEntries(Object.entries(n.params).filter(([k]) => findParam(getOp(n.kind), k)?.structural === false));
      out[n.id] = { name: n.name, ...runtime, position: n.transform.position, rotation: n.transform.rotation, scale: n.transform.scale, color: n.material.color };
    });
    return out;
  }

  /**
   * Sets one runtime value of a node: a parameter of its op, or `position`,
   * `rotation`, `scale`, `color`. Values only, never a recompile: a
   * structural parameter or a bad value is refused (returns false and fires
   * `error` with type "value").
   */
  setValue(nodeId: string, param: string, value: unknown): boolean {
    const doc = this.doc;
    if (!doc) return this.refuse('there is no scene yet');
    const node = findNode(doc.root, nodeId);
    if (!node) return this.refuse(`no node with id "${nodeId}"`);
    let r: EditResult;
    if (param === 'position' || param === 'rotation') r = setTransform(doc, nodeId, { [param]: value as Vec3 });
    else if (param === 'scale') r = setTransform(doc, nodeId, { scale: value as number });
    else if (param === 'color') r = setColor(doc, nodeId, value as Vec3);
    else {
      const decl = nodeParamDecls(node).find((d) => d.name === param);
      if (!decl) return this.refuse(`${node.name} (${node.kind}) has no parameter "${param}"`);
      if (decl.structural) return this.refuse(`${node.name}.${param} changes the shader's structure; set a new document instead`);
      r = setParam(doc, nodeId, param, value as never);
    }
    if (!r.ok) return this.refuse(r.error);
    const prepared = this.compiled && prepareScene(r.doc, this.compiled);
    if (!prepared || prepared.compiled !== this.compiled) return this.refuse(`${param} would change the shader's structure`);
    this.doc = r.doc;
    if (this.renderer) this.renderer.writeValues(this.compiled.structureKey, prepared.values);
    return true;
  }

  private refuse(message: string): boolean {
    this.emitError('value', message, false);
    return false;
  }

  // --- lifecycle

  connectedCallback(): void {
    live.add(this);
    onLost.add(this.lost);
    this.syncAccessibility();
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(this);
    this.intersection = new IntersectionObserver((entries) => {
      this.visible = entries.some((e) => e.isIntersecting);
      if (this.renderer) this.renderer.paused = !this.visible;
      if (this.visible) this.start();
      this.spin();
    }, { rootMargin: '100px' });
    this.intersection.observe(this);
    if (this.loading === 'eager') this.start();
    this.showPoster(!this.loaded);
  }

  disconnectedCallback(): void {
    live.delete(this);
    onLost.delete(this.lost);
    this.resizeObserver?.disconnect();
    this.intersection?.disconnect();
    cancelAnimationFrame(this.spinFrame);
    this.spinFrame = 0;
    this.renderer?.destroy();
    this.renderer = null;
    this.environmentShown = null;
    this.compiled = null;
    this.started = false;
    this.loaded = false;
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (old === value) return;
    switch (name) {
      case 'src': if (this.started) this.startLoading(); break;
      case 'camera-orbit': {
        const o = value === null ? null : parseOrbit(value, this.orbit);
        if (value !== null && !o) this.emitError('value', `camera-orbit "${value}" is not "azimuth elevation distance" (for example "30deg 20deg 4m")`, false);
        if (o) {
          this.orbitAttr = o;
          this.setOrbit(o, false);
        }
        break;
      }
      case 'auto-rotate': this.spin(); break;
      case 'debug-view': case 'render-scale': this.pushSettings(); this.resize(); break;
      case 'alt': case 'interaction': this.syncAccessibility(); break;
      case 'loading': if (this.loading === 'eager' && this.isConnected) this.start(); break;
      case 'poster': this.showPoster(!this.loaded); break;
      case 'environment-src': this.environmentShown = null; this.pushSettings(); break;
    }
  }

  /** Starts once: the scene from the property, a child script or `src`. */
  private start(): void {
    if (this.started || !this.isConnected) return;
    this.started = true;
    this.startLoading();
  }

  private startLoading(): void {
    if (this.doc && !this.hasAttribute('src')) {
      void this.load(Promise.resolve(this.doc));
      return;
    }
    const inline = this.querySelector('script[type="application/json"], script[type="application/isoform+json"]');
    if (!this.hasAttribute('src') && inline) {
      void this.load(Promise.resolve().then(() => parseJson(inline.textContent ?? '', 'the inline scene')));
      return;
    }
    if (!this.src) return;
    const url = this.src;
    void this.load(fetch(url).then(async (res) => {
      if (!res.ok) throw new ViewerError('fetch', `could not load ${url}: ${res.status} ${res.statusText}`.trim());
      if ((res.headers.get('content-type') ?? '').includes('text/html')) {
        throw new ViewerError('fetch', `${url} is an HTML page, not a scene file (is the address right?)`);
      }
      return parseJson(await res.text(), url);
    }, (e: unknown) => {
      throw new ViewerError('fetch', `could not load ${url}: ${(e as Error).message}`);
    }));
  }

  /** Validates and shows a document; every failure becomes an `error` event and the fallback. */
  private async load(source: Promise<unknown>): Promise<void> {
    const token = ++this.loadToken;
    if (this.renderedNow.settled) this.renderedNow = settleable();
    try {
      const json = await source;
      const checked = validateDocument(json);
      if (!checked.ok) throw new ViewerError('invalid', `the scene is not valid: ${formatErrors(checked.errors)}`);
      const { gpu, cache } = await sharedGpu().catch((e: unknown) => {
        throw new ViewerError('webgpu', e instanceof WebGpuUnavailableError || e instanceof PresentationError ? e.message : `WebGPU failed to start: ${(e as Error).message}`);
      });
      if (token !== this.loadToken || !this.isConnected) return;
      const doc = checked.doc;
      // A text's font, before its first frame.
      await loadFonts(documentFonts(doc), fontFetcher(fontsFolder(this.getAttribute('fonts-src')))).catch((e: unknown) => {
        throw new ViewerError('fetch', `could not load the text's font: ${(e as Error).message}`);
      });
      if (token !== this.loadToken || !this.isConnected) return;
      const { compiled, values, atlas } = prepareScene(doc, this.compiled);
      if (!this.renderer) {
        this.renderer = new Renderer(gpu.device, this.canvas, gpu.format, cache);
        // At rest (nothing set for a moment) the frames draw with the values inlined; setValue goes back to the buffer.
        this.renderer.setRestSource(() => (this.doc && this.compiled && !(globalThis as { ISOFORM_VIEWER_STILL?: boolean }).ISOFORM_VIEWER_STILL
          ? restModule(this.doc, this.compiled) : null));
      }
      const first = !this.doc;
      this.doc = doc;
      this.compiled = compiled;
      if (first || !this.orbitAttr) this.cameraFromDocument(doc);
      this.resize();
      this.pushSettings();
      this.renderer.setMarchStep(marchStepOf(doc));
      this.renderer.setMeshAtlas(atlas);
      await this.renderer.setScene(compiled, values).catch((e: unknown) => {
        throw new ViewerError('compile', e instanceof ShaderCompileError ? e.message : `the pipeline could not be built: ${(e as Error).message}`);
      });
      // The environment image first (a failed one is an `error` event and the sky), so the first frame is the whole picture.
      await this.environmentLoading;
      if (token !== this.loadToken) return;
      const renderer = this.renderer;
      this.afterFirstFrame(() => {
        this.loaded = true;
        this.showPoster(false);
        this.fallbackBox.hidden = true;
        this.canvas.hidden = false;
        this.dispatchEvent(new CustomEvent('load'));
      });
      await renderer.finished();
      if (token !== this.loadToken) return;
      this.renderedNow.resolve();
      this.dispatchEvent(new CustomEvent('rendered'));
    } catch (e) {
      if (token !== this.loadToken) return;
      const err = e instanceof ViewerError ? e : new ViewerError('invalid', (e as Error)?.message ?? String(e));
      this.renderedNow.reject(new Error(err.message));
      this.emitError(err.type, err.message, !this.loaded);
    }
  }

  /** Draws the first frame now (even off screen, for an eager viewer), then draws only while visible. */
  private afterFirstFrame(done: () => void): void {
    const r = this.renderer;
    if (!r) return;
    // Shown before it draws: a frame drawn into a hidden canvas is never presented.
    this.canvas.hidden = false;
    r.draw();
    done();
    r.paused = !this.visible;
  }

  private cameraFromDocument(doc: SceneDocument): void {
    this.target = doc.camera.target;
    this.fov = doc.camera.fov;
    this.projection = doc.camera.projection;
    this.setOrbit(this.orbitAttr ?? orbitFrom(doc.camera.position, doc.camera.target), false);
  }

  private emitError(type: ViewerErrorType, message: string, showFallback: boolean): void {
    if (showFallback) {
      this.reasonText.textContent = message;
      this.fallbackBox.hidden = false;
      this.canvas.hidden = true;
      this.showPoster(true);
    }
    this.dispatchEvent(new CustomEvent<ViewerErrorDetail>('error', { detail: { type, message } }));
  }

  private deviceLost(message: string): void {
    this.renderer = null;
    this.environmentShown = null;
    this.compiled = null;
    this.loaded = false;
    this.emitError('device-lost', `The GPU device was lost (${message}).`, true);
    // One new device for the page: each viewer starts again on it.
    if (this.doc && this.isConnected) {
      const doc = this.doc;
      setTimeout(() => void this.load(Promise.resolve(documentJson(doc))), 100);
    }
  }

  private showPoster(on: boolean): void {
    const url = this.poster;
    this.posterImg.hidden = !on || !url;
    if (url && this.posterImg.getAttribute('src') !== url) this.posterImg.src = url;
  }

  private syncAccessibility(): void {
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', this.alt || 'An interactive 3D scene');
    this.canvas.tabIndex = this.interaction === 'orbit' ? 0 : -1;
  }

  // --- camera, size, settings

  private setOrbit(o: Orbit, fromUser: boolean): void {
    this.orbit = { azimuth: ((o.azimuth % 360) + 540) % 360 - 180, elevation: clampElevation(o.elevation), distance: Math.max(0.05, o.distance) };
    this.pushCamera();
    if (fromUser) this.dispatchEvent(new CustomEvent('camera-change', { detail: { orbit: this.orbit, cameraOrbit: this.cameraOrbit } }));
  }

  private pushCamera(): void {
    const r = this.renderer;
    if (!r) return;
    const eye = orbitPosition(this.orbit, this.target);
    const aspect = this.canvas.width / Math.max(1, this.canvas.height);
    r.setCamera({ invViewProj: inverseViewProjection(eye, this.target, this.fov, aspect, this.projection), position: eye });
  }

  private resize(): void {
    const r = this.renderer;
    if (!r) return;
    const rect = this.getBoundingClientRect();
    if (rect.width < 1 || rect.height < 1) return;
    r.resize(rect.width, rect.height, (window.devicePixelRatio || 1) * this.renderScale);
    this.pushCamera();
  }

  private pushSettings(): void {
    if (!this.renderer || !this.doc) return;
    this.renderer.setSettings({ ...this.doc.render, debugView: VIEWS[this.debugView] ?? 0 });
    this.showEnvironment();
  }

  /** The environment image's URL on the renderer ('' for the gradient sky; null: not set yet). */
  private environmentShown: string | null = null;
  /** Settles when the environment image asked for last is on the renderer (or failed). */
  private environmentLoading: Promise<void> = Promise.resolve();

  /**
   * The document's environment: an image is fetched from \`environment-src\`
   * or, by default, \`environments/<name>.png\` beside this script. One that
   * cannot be had is an \`error\` event (type fetch); the gradient sky stays.
   */
  private showEnvironment(): void {
    const renderer = this.renderer, name = this.doc?.render.environment ?? 'sky';
    if (!renderer) return;
    const url = name === 'sky' ? '' : this.getAttribute('environment-src') ?? new URL(`environments/${name}.png`, scriptBase).href;
    if (url === this.environmentShown) return;
    this.environmentShown = url;
    this.environmentLoading = Promise.resolve();
    if (!url) {
      renderer.setEnvironment(null);
      return;
    }
    this.environmentLoading = environmentMap(url).then((m) => {
      if (this.renderer === renderer && this.environmentShown === url) renderer.setEnvironment(m);
    }, (e: unknown) => this.emitError('fetch', `the environment "${name}" could not be loaded: ${(e as Error).message}`, false));
  }

  /** Turns the view while `auto-rotate` is on, the viewer visible and nobody dragging it. */
  private spin(): void {
    if (this.spinFrame || !this.autoRotate || !this.visible || (globalThis as { ISOFORM_VIEWER_STILL?: boolean }).ISOFORM_VIEWER_STILL) return;
    let last = performance.now();
    const step = (now: number) => {
      this.spinFrame = 0;
      if (!this.autoRotate || !this.visible || !this.isConnected) return;
      const dt = Math.min(0.1, (now - last) / 1000);
      last = now;
      if (!this.dragging) this.setOrbit({ ...this.orbit, azimuth: this.orbit.azimuth + 24 * dt }, true);
      this.spinFrame = requestAnimationFrame(step);
    };
    this.spinFrame = requestAnimationFrame(step);
  }

  private installInteraction(): void {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      if (this.interaction !== 'orbit' || e.button !== 0) return;
      this.dragging = { x: e.clientX, y: e.clientY, id: e.pointerId };
      c.setPointerCapture(e.pointerId);
    });
    c.addEventListener('pointermove', (e) => {
      const d = this.dragging;
      if (!d || d.id !== e.pointerId) return;
      const dx = e.clientX - d.x, dy = e.clientY - d.y;
      d.x = e.clientX;
      d.y = e.clientY;
      this.setOrbit({ ...this.orbit, azimuth: this.orbit.azimuth - dx * 0.4, elevation: this.orbit.elevation + dy * 0.4 }, true);
    });
    const end = (e: PointerEvent) => {
      if (this.dragging?.id === e.pointerId) this.dragging = null;
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', end);
    c.addEventListener('wheel', (e) => {
      if (this.interaction !== 'orbit') return;
      e.preventDefault();
      this.setOrbit({ ...this.orbit, distance: this.orbit.distance * Math.exp(e.deltaY * 0.001) }, true);
    }, { passive: false });
    c.addEventListener('keydown', (e) => {
      if (this.interaction !== 'orbit') return;
      const o = this.orbit;
      const next: Record<string, Orbit> = {
        ArrowLeft: { ...o, azimuth: o.azimuth - 10 }, ArrowRight: { ...o, azimuth: o.azimuth + 10 },
        ArrowUp: { ...o, elevation: o.elevation + 10 }, ArrowDown: { ...o, elevation: o.elevation - 10 },
        '+': { ...o, distance: o.distance / 1.15 }, '=': { ...o, distance: o.distance / 1.15 }, '-': { ...o, distance: o.distance * 1.15 },
      };
      const n = next[e.key];
      if (!n) return;
      e.preventDefault();
      this.setOrbit(n, true);
    });
  }
}

class ViewerError extends Error {
  constructor(readonly type: ViewerErrorType, message: string) {
    super(message);
  }
}

function parseJson(text: string, where: string): unknown {
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new ViewerError('parse', `${where} is not JSON: ${(e as Error).message}`);
  }
}

/** A promise with its resolve and reject, and whether it has settled. */
function settleable(): { promise: Promise<void>; resolve(): void; reject(e: Error): void; settled: boolean } {
  let resolve!: () => void, reject!: (e: Error) => void;
  const promise = new Promise<void>((res, rej) => { resolve = res; reject = rej; });
  // Nobody may be waiting: an unheard rejection is not the page's error.
  promise.catch(() => undefined);
  const s = {
    promise, settled: false,
    resolve: () => { s.settled = true; resolve(); },
    reject: (e: Error) => { s.settled = true; reject(e); },
  };
  return s;
}
