/** Acquiring WebGPU, with errors that tell a person what to do. */

export class WebGpuUnavailableError extends Error {
  override readonly name = 'WebGpuUnavailableError';
  /** `reason`: what went wrong, without the advice (for messages that give their own). */
  constructor(readonly reason: string, advice = webGpuHelp) {
    super(`${reason}. ${advice}`);
  }
}

/**
 * WebGPU computes here but the canvas cannot show it: the browser found an
 * adapter and a device, and could not configure a canvas context for them
 * (Chromium with ANGLE on a Vulkan without a surface extension does this).
 */
export class PresentationError extends Error {
  override readonly name = 'PresentationError';
  constructor(detail: string) {
    super(`This browser can run WebGPU here but cannot present it on screen on this system (${detail}). `
      + 'The panels, exports and the command line still work; another browser, or Chromium started without --use-angle=vulkan, may show the view.');
  }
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
    throw new WebGpuUnavailableError(`This browser does not expose WebGPU${secure}`);
  }
  let adapter: GPUAdapter | null = null;
  try {
    adapter = await navigator.gpu.requestAdapter();
  } catch (e) {
    throw new WebGpuUnavailableError(`Requesting a WebGPU adapter failed: ${(e as Error).message.replace(/\.$/, '')}`);
  }
  if (!adapter) throw new WebGpuUnavailableError('WebGPU is present but found no usable adapter');
  const device = await adapter.requestDevice();
  const info = adapter.info;
  return {
    device,
    format: navigator.gpu.getPreferredCanvasFormat(),
    adapterInfo: [info.vendor, info.architecture, info.description].filter(Boolean).join(' ') || 'unknown adapter',
  };
}
