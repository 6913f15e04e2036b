/**
 * isoform/testing: Playwright helpers for pages that embed <isoform-viewer>,
 * so a snapshot test of them is deterministic.
 *
 *   import { prepareViewerPage, waitForViewers } from 'isoform/testing';
 *   test('the product page', async ({ page }) => {
 *     await prepareViewerPage(page);          // before page.goto
 *     await page.goto('/product.html');
 *     await waitForViewers(page);             // every viewer's first frame is finished
 *     await expect(page.locator('isoform-viewer').first()).toHaveScreenshot();
 *   });
 *
 * prepareViewerPage fixes the pixel ratio (default 1) and stops auto-rotate
 * (ISOFORM_VIEWER_STILL) from the first script on; waitForViewers waits on
 * each viewer's `rendered` promise and fails with the viewer's own error
 * message when one cannot render. docs/testing.md has the CI setup.
 */

/**
 * @param {import('@playwright/test').Page} page
 * @param {{ pixelRatio?: number }} [options]
 */
export async function prepareViewerPage(page, options = {}) {
  const pixelRatio = options.pixelRatio ?? 1;
  await page.addInitScript((ratio) => {
    globalThis.ISOFORM_VIEWER_STILL = true;
    Object.defineProperty(window, 'devicePixelRatio', { get: () => ratio, configurable: true });
  }, pixelRatio);
}

/**
 * Waits until every viewer matched by `selector` has drawn its scene and the
 * GPU has finished that frame (then one more frame, so it is on screen).
 * @param {import('@playwright/test').Page} page
 * @param {{ selector?: string, timeout?: number }} [options]
 */
export async function waitForViewers(page, options = {}) {
  const selector = options.selector ?? 'isoform-viewer';
  await page.waitForFunction(() => customElements.get('isoform-viewer') !== undefined, undefined, { timeout: options.timeout ?? 60_000 });
  const problems = await page.locator(selector).evaluateAll(async (viewers) => {
    const out = [];
    for (const v of viewers) {
      v.autoRotate = false;
      try {
        await v.rendered;
      } catch (e) {
        out.push(`${v.id ? `#${v.id}` : 'a viewer'}: ${e.message}`);
      }
    }
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return out;
  });
  if (problems.length > 0) throw new Error(`isoform-viewer could not render: ${problems.join('; ')}`);
}

/**
 * Waits for one viewer (a Playwright locator of an <isoform-viewer>).
 * @param {import('@playwright/test').Locator} viewer
 */
export async function viewerRendered(viewer) {
  const problem = await viewer.evaluate(async (v) => {
    v.autoRotate = false;
    try {
      await v.rendered;
    } catch (e) {
      return e.message;
    }
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return '';
  });
  if (problem) throw new Error(`isoform-viewer could not render: ${problem}`);
}
