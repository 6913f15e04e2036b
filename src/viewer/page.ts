/**
 * What every <isoform-viewer> on a page shares: one GPUDevice and one
 * pipeline cache (a scene structure shown by several viewers compiles once),
 * the environment images (each fetched once), and where this script lives.
 */
import { loadEnvironment, PipelineCache, requestGpu, type EnvironmentMap, type Gpu } from '../renderer/index.ts';

interface Shared { readonly gpu: Gpu; readonly cache: PipelineCache }
let shared: Promise<Shared> | null = null;
export const onLost = new Set<(message: string) => void>();

export function sharedGpu(): Promise<Shared> {
  if (!shared) {
    const p = requestGpu().then((gpu) => {
      const s = { gpu, cache: new PipelineCache(gpu.device, gpu.format, true) };
      void gpu.device.lost.then((info) => {
        if (shared === p) shared = null;
        for (const f of onLost) f(info.message || info.reason || 'the GPU device was lost');
      });
      return s;
    });
    p.catch(() => { if (shared === p) shared = null; });
    shared = p;
  }
  return shared;
}

/**
 * This script's own address, for the environment images beside it: a classic
 * script (the IIFE build) is \`document.currentScript\` while it first runs; a
 * module knows \`import.meta.url\`.
 */
export const scriptBase: string = (typeof document !== 'undefined' && (document.currentScript as HTMLScriptElement | null)?.src)
  || import.meta.url || (typeof document !== 'undefined' ? document.baseURI : '');

/** Where text's fonts are: the folder `fontsSrc` names (relative to the page), or `fonts/` beside this script. */
export function fontsFolder(fontsSrc: string | null): string {
  const url = new URL(fontsSrc ?? 'fonts/', fontsSrc ? document.baseURI : scriptBase).href;
  return url.endsWith('/') ? url : `${url}/`;
}

/** Environment images by URL, each fetched once for the page. */
const environments = new Map<string, Promise<EnvironmentMap>>();

export function environmentMap(url: string): Promise<EnvironmentMap> {
  let map = environments.get(url);
  if (!map) {
    map = loadEnvironment(url);
    environments.set(url, map);
    map.catch(() => environments.delete(url));
  }
  return map;
}

/** The shared device and cache if they have started (null before the first viewer loads, or after a loss). */
export function sharedNow(): Promise<Shared> | null {
  return shared;
}
