/**
 * What the editor does when the GPU device is lost: ask for a new one with
 * growing waits (a driver reset takes a moment), and when that cannot work,
 * the message that says what was tried. A device lost again within seconds
 * of being restored is not a passing reset: where a new device can still be
 * had, WebGPU computes here but the browser cannot present it (Chromium with
 * ANGLE on a Vulkan without a surface extension loses the device at a
 * canvas's first present), and asking again would only loop.
 */
import { PresentationError, requestGpu, WebGpuUnavailableError } from '../../renderer/index.ts';

/** A loss this soon after the device was attached counts as a repeat. */
export const REPEATED_LOSS_MS = 5000;
/** Waits before each request for a new device, in milliseconds (about four seconds in all). */
const WAITS = [0, 250, 500, 1000, 2000];

export interface Loss {
  /** What the browser said (GPUDeviceLostInfo's message or reason). */
  readonly why: string;
  /** Devices lost so far, this one included. */
  readonly losses: number;
  /** Milliseconds since the lost device was attached. */
  readonly sinceAttached: number;
  /** Gets a new device and renderer; throws when none can be had. */
  attach(): Promise<void>;
}

/** Recovers from a loss: null once a new device is attached, otherwise the message for the viewport. */
export async function recoverFromLoss(loss: Loss): Promise<string | null> {
  const why = loss.why.replace(/\.$/, '');
  if (loss.losses > 1 && loss.sinceAttached < REPEATED_LOSS_MS) {
    let computes = false;
    try {
      (await requestGpu()).device.destroy();
      computes = true;
    } catch {
      computes = false;
    }
    return computes
      ? `The GPU device was lost again (${why}) right after it was restored, ${loss.losses} times in all. WebGPU computes here but this browser cannot present it on this system, so the view stays empty; the panels, exports and the command line still work. Another browser, or Chromium without --use-angle=vulkan, may show it.`
      : `The GPU device was lost again (${why}) right after it was restored, and no new one can be had. Your document is kept; reload the page, or restart the browser, to try again.`;
  }
  let failure: unknown = null;
  for (const wait of WAITS) {
    if (wait > 0) await new Promise((r) => setTimeout(r, wait));
    try {
      await loss.attach();
      return null;
    } catch (e) {
      failure = e;
      if (e instanceof PresentationError) break;
    }
  }
  const seconds = WAITS.reduce((a, b) => a + b, 0) / 1000;
  const reason = failure instanceof PresentationError ? failure.message
    : `Isoform asked the browser for a new one ${WAITS.length} times over ${seconds} seconds; the last answer: ${
      (failure instanceof WebGpuUnavailableError ? failure.reason : (failure as Error).message).replace(/\.$/, '')}.`;
  return `The GPU device was lost (${why}). ${reason} Your document is kept; reload the page, or restart the browser, to try again.`;
}
