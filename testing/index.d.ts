/** isoform/testing: Playwright helpers for deterministic snapshots of pages with <isoform-viewer> (see index.mjs). */
import type { Locator, Page } from '@playwright/test';

/** Before page.goto: fixes window.devicePixelRatio (default 1) and stops auto-rotate. */
export function prepareViewerPage(page: Page, options?: { pixelRatio?: number }): Promise<void>;
/** Waits until every viewer (default selector `isoform-viewer`) has its first frame finished; throws with the viewer's message if one fails. */
export function waitForViewers(page: Page, options?: { selector?: string; timeout?: number }): Promise<void>;
/** Waits for one viewer's first finished frame. */
export function viewerRendered(viewer: Locator): Promise<void>;
