/**
 * The flow of one edit (docs/architecture.md): the document as drawn (the
 * solo view of it while one is on) is prepared by codegen; the same
 * structure only repacks values, a new one builds a pipeline the renderer
 * swaps in when ready, and a failed build keeps the last good picture. The
 * diagnostics, the pick ids and the selection's highlight follow, and the
 * render settings go to the renderer as values (the environment image loaded
 * once).
 */
import { marchStepOf, meshAtlasData, packValues, pickIdsOf, prepareScene, restModule, type CompiledScene } from '../../codegen/index.ts';
import { loadEnvironment, ShaderCompileError, type EnvironmentMap, type Renderer } from '../../renderer/index.ts';
import { FONT_NAMES, FONTS, fontOf, loadFont, type FontName } from '../../text/fonts.ts';
import { fontFetcher } from '../../text/fetchFont.ts';
import { countNodes, documentFonts, findNode, shownScene, soloScene, valueDiagnostics, type Environment, type SceneDocument } from '../../scene/index.ts';
import type { DiagnosticsPanel } from '../panels/diagnosticsPanel.ts';
import type { Store } from './store.ts';
import type { SlicePlane } from '../viewport/viewHandles.ts';

export class ScenePipeline {
  compiled: CompiledScene | null = null;
  /** The document as drawn: the solo view of it while one is on (hidden nodes drop out in codegen). */
  rendered: SceneDocument;
  /** Node ids by pick id - 1, for the document drawn (a program draws every document of its shape). */
  pickIds: readonly string[] = [];
  /** The next sync draws another document (its predecessor's picture goes at once). */
  freshDocument = false;
  /** Nodes of the drawn document whose frame is 2D (their output is a 2D field), as codegen frames them. */
  private flatNodes: ReadonlySet<string> = new Set();
  private diagnosticsKey = '';

  constructor(private readonly store: Store, private readonly diagnostics: DiagnosticsPanel, private readonly renderer: () => Renderer | null) {
    this.rendered = store.doc;
  }

  /** Whether a node's frame is 2D. */
  readonly flatOf = (id: string): boolean => this.flatNodes.has(id);

  /** Fonts asked for (each once); a text draws as nothing until its font is here, then the scene is packed again. */
  private readonly fontsAsked = new Set<FontName>();

  private askFonts(doc: SceneDocument): void {
    // Every edit comes here: once each font has been asked for, there is nothing to walk the tree for.
    if (this.fontsAsked.size === FONT_NAMES.length) return;
    for (const name of documentFonts(doc)) {
      if (fontOf(name) || this.fontsAsked.has(name)) continue;
      this.fontsAsked.add(name);
      loadFont(name, fontFetcher(new URL(`${import.meta.env.BASE_URL}fonts/`, location.href).href)).then(() => this.sync(), (e: unknown) => {
        this.fontsAsked.delete(name);
        this.store.say({ kind: 'error', text: `The font "${FONTS[name].label}" could not be loaded (${(e as Error).message}); its text shows once it can be.` });
      });
    }
  }

  /** Compiles if the structure changed, then sends values; runs after every document change. */
  sync(): void {
    const full = this.store.doc;
    this.askFonts(full);
    const doc = this.store.solo.length > 0 ? soloScene(full, this.store.solo) : full;
    this.rendered = doc;
    const { compiled, values, typing, atlas } = prepareScene(doc, this.compiled);
    const structural = compiled !== this.compiled;
    this.compiled = compiled;
    const pickIds = pickIdsOf(doc);
    const renumbered = pickIds.length !== this.pickIds.length || pickIds.some((id, i) => id !== this.pickIds[i]);
    this.pickIds = pickIds;
    // Type problems follow the document (an added node that does not fit keeps the program); value problems can appear on any edit.
    this.flatNodes = new Set([...typing.nodes].filter(([, t]) => t.output === 'sdf2').map(([id]) => id));
    const diagnostics = [...typing.diagnostics, ...valueDiagnostics(full)];
    const key = JSON.stringify(diagnostics);
    if (key !== this.diagnosticsKey) {
      this.diagnosticsKey = key;
      this.diagnostics.setSceneDiagnostics(diagnostics.map((d) => ({ ...d })));
    }
    const renderer = this.renderer();
    if (!renderer) return;
    if (structural || renumbered) this.pushHighlight();
    const fresh = this.freshDocument;
    this.freshDocument = false;
    renderer.setMarchStep(marchStepOf(doc));
    renderer.setMeshAtlas(atlas);
    // At rest the frames draw with the values inlined (what a hand-written shader would be).
    renderer.setRestSource(() => (this.compiled === compiled && this.rendered === doc ? restModule(doc, compiled) : null));
    renderer.setScene(compiled, values, fresh).then(
      () => structural && this.diagnostics.setCompileErrors([]),
      (e: unknown) => {
        const message = e instanceof ShaderCompileError ? e.message : `Pipeline build failed: ${(e as Error).message}`;
        this.diagnostics.setCompileErrors([{
          severity: 'error', nodeId: null,
          message: `${message}. The last good picture is kept.`,
        }]);
      },
    );
  }

  /**
   * The selection's pick-id ranges for the shader's highlight. Layout order is
   * depth-first, so a node and its descendants have consecutive ids.
   */
  pushHighlight(): void {
    const renderer = this.renderer();
    if (!renderer || !this.compiled) return;
    renderer.setHighlight(this.rangesOf(this.store.selected));
    renderer.setPeerHighlight(this.peerSelections.flatMap((p) => this.rangesOf(p.ids).map(([first, last]) => ({ first, last, color: p.color }))));
  }

  /** Others' selections in a room, each with its person's colour (0xRRGGBB), outlined in the viewport. */
  private peerSelections: readonly { readonly ids: readonly string[]; readonly color: number }[] = [];

  setPeerSelections(selections: readonly { readonly ids: readonly string[]; readonly color: number }[]): void {
    this.peerSelections = selections;
    this.pushHighlight();
  }

  /** The pick-id ranges of these nodes as drawn. */
  private rangesOf(selected: readonly string[]): [number, number][] {
    const ids = this.pickIds;
    const ranges: [number, number][] = [];
    // Count in the tree as drawn: hidden descendants have no ids.
    const drawn = shownScene(this.rendered).root;
    for (const id of selected) {
      // The root is the whole scene: tinting everything would only hide it.
      if (id === drawn.id) continue;
      const at = ids.indexOf(id);
      const node = findNode(drawn, id);
      if (at < 0 || !node) continue;
      ranges.push([at + 1, at + countNodes(node)]);
    }
    return ranges;
  }

  /** Puts the scene on a new renderer (after a lost device) as it was. */
  async restore(): Promise<void> {
    const renderer = this.renderer();
    const compiled = this.compiled;
    this.pushHighlight();
    if (compiled && renderer) renderer.setMeshAtlas(meshAtlasData(shownScene(this.rendered)));
    if (compiled && renderer) await renderer.setScene(compiled, packValues(this.rendered, compiled.layout)).catch(() => undefined);
  }

  /** The document's render settings and the view's own (debug view, grid, slice) to the renderer, as values. */
  pushSettings(view: { readonly debugView: number; readonly grid: boolean; readonly slice: SlicePlane }): void {
    const r = this.store.doc.render;
    this.renderer()?.setSettings({ ...r, debugView: view.debugView, grid: view.grid, gridSpacing: 0.5, slice: view.slice });
    this.showEnvironment(r.environment);
  }

  /** The environment on the renderer now (null: none set yet, as after a new device). */
  environmentShown: Environment | null = null;
  private readonly environmentMaps = new Map<Environment, Promise<EnvironmentMap>>();

  /**
   * Puts the document's environment on the renderer: the gradient at once,
   * an image once loaded (each loaded once). A missing image keeps the
   * gradient and says why.
   */
  private showEnvironment(name: Environment): void {
    const renderer = this.renderer();
    if (!renderer || name === this.environmentShown) return;
    this.environmentShown = name;
    if (name === 'sky') {
      renderer.setEnvironment(null);
      return;
    }
    let map = this.environmentMaps.get(name);
    if (!map) {
      map = loadEnvironment(`${import.meta.env.BASE_URL}environments/${name}.png`);
      this.environmentMaps.set(name, map);
      map.catch(() => this.environmentMaps.delete(name));
    }
    map.then((m) => {
      if (this.renderer() === renderer && this.environmentShown === name) renderer.setEnvironment(m);
    }, (e: unknown) => {
      this.store.say({ kind: 'error', text: `The environment "${name}" could not be loaded (${(e as Error).message}); the sky gradient lights the scene instead.` });
    });
  }
}
