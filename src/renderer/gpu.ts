/** Acquiring WebGPU, with errors that tell a person what to do. */

export class WebGpuUnavailableError extends Error {
  override readonly name = 'WebGpuUnavailableError';
}

/** What works, for the message shown when WebGPU is missing. */
export const webGpuHelp =
  'Isoform needs WebGPU. It works in Chrome or Edge 113 and later, Safari 26, and Firefox 141 on Windows; ' +
  'on Linux, start Chromium with --enable-unsafe-webgpu --enable-features=Vulkan. ' +
  'The page must be served over https or from localhost.';

export interface Gpu {
  readonly device: GPUDevice;
  readonly format: GPUTextureFormat;
  readonly adapterInfo: string;
}

/** Requests an adapter and device, or throws WebGpuUnavailableError saying why. */
export async function requestGpu(): Promise<Gpu> {
  if (typeof navigator === 'undefined' || !('gpu' in navigator) || !navigator.gpu) {
    const secure = typeof window !== 'undefined' && !window.isSecureContext ? ' (this page is not a secure context)' : '';
    throw new WebGpuUnavailableError(`This browser does not expose WebGPU${secure}. ${webGpuHelp}`);
  }
  let adapter: GPUAdapter | null = null;
  try {
    adapter = await navigator.gpu.requestAdapter();
  } catch (e) {
    throw new WebGpuUnavailableError(`Requesting a WebGPU adapter failed: ${(e as Error).message}. ${webGpuHelp}`);
  }
  if (!adapter) throw new WebGpuUnavailableError(`WebGPU is present but found no usable adapter. ${webGpuHelp}`);
  const device = await adapter.requestDevice();
  const info = adapter.info;
  return {
    device,
    format: navigator.gpu.getPreferredCanvasFormat(),
    adapterInfo: [info.vendor, info.architecture, info.description].filter(Boolean).join(' ') || 'unknown adapter',
  };
}
