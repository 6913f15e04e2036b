/**
 * Frames at rest (Renderer.setRestSource): while values do not change and
 * frames keep coming (an orbit, an animation), a pipeline built from the
 * scene module with the values inlined draws them; any value write or swap
 * goes back to the buffer pipeline at once. This holds the bookkeeping: which
 * values version a rest pipeline is for, when to ask for one, the one kept.
 */

/** Frames drawn with unchanged values before a rest pipeline is asked for (see `framed`). */
const REST_AFTER_FRAMES = 3;

/** What a renderer's program is, as far as rest pipelines care: a structure key. */
interface Program {
  readonly key: string;
}

export class RestPipelines {
  /** How long values must stay unchanged before a rest pipeline is built (ms). */
  delayMs = 300;
  /** The scene module with the current values inlined, or null not to specialise. */
  source: (() => string | null) | null = null;
  /** Counts value writes and swaps: a rest pipeline is for the version it was asked for. */
  private version = 0;
  private asked = false;
  private frames = 0;
  private changedAt = 0;
  private rest: { readonly key: string; readonly version: number; readonly pipeline: GPURenderPipeline } | null = null;

  /**
   * `build` compiles a scene module into a pipeline (not kept by a shared
   * cache); `ready` is told when one is in (to draw with it).
   */
  constructor(
    private readonly build: (code: string, label: string) => Promise<{ pipeline: GPURenderPipeline }>,
    private readonly ready: () => void,
  ) {}

  /** Values were written or the program swapped: the rest pipeline, if any, no longer holds. */
  changed(): void {
    this.version++;
    this.rest = null;
    this.asked = false;
    this.frames = 0;
    this.changedAt = performance.now();
  }

  /** The rest pipeline for the program on screen, or null to draw with the buffer one. */
  pipelineFor(program: Program | null): GPURenderPipeline | null {
    const r = this.rest;
    return r !== null && program !== null && r.key === program.key && r.version === this.version ? r.pipeline : null;
  }

  /**
   * After each frame. A rest pipeline pays only for frames drawn with it: one
   * is asked for once REST_AFTER_FRAMES frames have been drawn with unchanged
   * values, at least `delayMs` after the change; a still picture after an
   * edit builds nothing. Not while a structural build is pending.
   */
  framed(current: () => Program | null, building: boolean): void {
    this.frames++;
    if (this.asked || !this.source || this.frames < REST_AFTER_FRAMES) return;
    if (performance.now() - this.changedAt < this.delayMs) return;
    const program = current();
    if (!program || building) return;
    this.asked = true;
    let source: string | null;
    try {
      source = this.source();
    } catch {
      source = null;
    }
    if (!source) return;
    const version = this.version;
    // The raymarcher's cost view reads the live module's counter; an inlined module has none.
    const code = source.includes('var<private> fieldCost') ? source : `var<private> fieldCost: f32;\n${source}`;
    this.build(code, `rest ${program.key.slice(0, 40)}`).then(({ pipeline }) => {
      if (program !== current() || version !== this.version) return;
      this.rest = { key: program.key, version, pipeline };
      this.ready();
    }, () => {
      // A module that does not build (a limit on a real GPU) only means no rest pipeline: the buffer one draws.
    });
  }

  /** Drops the rest pipeline and stops asking for one. */
  clear(): void {
    this.source = null;
    this.rest = null;
  }
}
