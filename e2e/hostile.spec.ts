/**
 * Hostile and mistaken input in the editor: names full of markup show as
 * text everywhere and run nothing; a number field's rejected entry leaves the
 * document as it was; a second tab on one scene is told so and overwrites
 * nothing; a lost device that cannot come back says what was tried.
 */
import { expect, test, type Page } from '@playwright/test';
import { clickVisible, idle, openEditor, selectInOutliner } from './helpers.ts';

type Doc = { root: { name: string; children: { id: string; name: string; transform: { position: number[] }; params: Record<string, unknown>; children: { name: string; params: Record<string, unknown> }[] }[] } };
const doc = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: Doc } }).__isoform.doc);

const MARKUP = '<img src=x onerror="window.pwned=1"><script>window.pwned=2</script>';

test('names full of markup show as text in the outliner, inspector, code panel, Scenes and Embed, and run nothing', async ({ page }) => {
  await openEditor(page);
  await page.evaluate((markup) => {
    const w = window as unknown as { __isoform: { load(json: unknown): void; app: { store: { rename(n: string): void } } } };
    w.__isoform.load({
      format: 'isoform-scene', version: 4,
      root: {
        id: 'n1', kind: 'union', name: `Scene ${markup}`, transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] },
        params: {}, modifiers: [], children: [
          { id: 'n2', kind: 'sphere', name: markup, transform: { position: [0, 0.5, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [0.8, 0.3, 0.2] }, params: { radius: 0.5 }, modifiers: [], children: [] },
          // A version-4 file: its line separator is repaired to a space as it loads.
          { id: 'n3', kind: 'box', name: 'Line\u2028fn pwned() {}', transform: { position: [1.2, 0.5, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [0.2, 0.3, 0.8] }, params: {}, modifiers: [], children: [] },
        ],
      },
    });
    w.__isoform.app.store.rename(`Doc ${markup}`);
  }, MARKUP);
  await idle(page);
  const tree = page.getByRole('tree', { name: 'Scene tree' });
  await expect(tree).toContainText(MARKUP);
  await expect(tree).toContainText('Line fn pwned() {}');
  expect(await page.locator('.outliner img, .outliner script, .inspector img, .scenes-dialog img:not(.thumbnail)').count()).toBe(0);

  await selectInOutliner(page, '<img');
  await expect(page.getByLabel('Name', { exact: true })).toHaveValue(MARKUP);

  await clickVisible(page, page.getByRole('button', { name: 'Code', exact: true }));
  const code = page.getByRole('region', { name: 'Generated WGSL' });
  await expect(code).toBeVisible();
  expect(await code.locator('img, script').count()).toBe(0);
  await page.getByRole('button', { name: 'Code', exact: true }).click();

  await clickVisible(page, page.getByRole('button', { name: 'Scenes' }));
  await expect(page.getByRole('list', { name: 'Your scenes' })).toContainText(`Doc ${MARKUP}`);
  expect(await page.getByRole('list', { name: 'Your scenes' }).locator('script, img[src="x"]').count()).toBe(0);
  await page.keyboard.press('Escape');

  await clickVisible(page, page.getByRole('button', { name: 'Embed' }));
  const snippet = await page.getByLabel('Embed code').inputValue();
  expect(snippet).toContain('alt="Doc &lt;img src=x onerror=&quot;window.pwned=1&quot;>&lt;script>');
  // The scene inside the snippet cannot end its script block early.
  expect(snippet.match(/<\/script>/g)?.length).toBe(2);
  await page.keyboard.press('Escape');
  expect(await page.evaluate(() => (window as unknown as { pwned?: number }).pwned)).toBeUndefined();
});

test('typing 1e309, 0x10 or 1/0 into a number field leaves the document exactly as it was', async ({ page }) => {
  await openEditor(page);
  await selectInOutliner(page, 'Ball');
  const before = await doc(page);
  for (const [label, typed] of [['Radius', '1e309'], ['Radius', '0x10'], ['Radius', '1/0'], ['Position x', '1e309'], ['Position x', '0x10'], ['Position x', '1/0']] as const) {
    const field = page.getByLabel(label, { exact: true });
    await field.click();
    await field.press('Control+a');
    // Key by key, as a person types: the keystrokes before the last ("1e30", "0", "1") parse on their own.
    await field.pressSequentially(typed);
    await expect(page.locator('.field.invalid')).toHaveCount(1);
    expect(await doc(page), `${label} ${typed}`).toEqual(before);
    await field.press('Tab');
    expect(await doc(page), `${label} ${typed} after leaving the field`).toEqual(before);
  }
});

test('two tabs on one scene: the second is told, shows it read-only, and a copy keeps both', async ({ context }) => {
  const first = await context.newPage();
  await openEditor(first);
  await selectInOutliner(first, 'Ball');
  await first.getByLabel('Radius', { exact: true }).fill('0.31');
  await first.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());

  const second = await context.newPage();
  await openEditor(second);
  const bar = second.locator('.read-only-bar');
  await expect(bar).toContainText('This scene is open in another tab');
  // An edit here is refused and says why; nothing reaches the first tab's entry.
  await selectInOutliner(second, 'Ball');
  await second.getByLabel('Radius', { exact: true }).fill('0.2');
  await expect(second.locator('.diagnostics')).toContainText('read-only here');
  const radius = (p: Page) => p.evaluate(() => (window as unknown as { __isoform: { doc: Doc } }).__isoform.doc.root.children.find((c) => c.name === 'Blob')!.children.find((c) => c.name === 'Ball')!.params.radius);
  expect(await radius(second)).toBe(0.31);
  // The read-only view follows what the editing tab saves.
  await first.getByLabel('Radius', { exact: true }).fill('0.32');
  await first.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  await expect.poll(() => radius(second)).toBe(0.32);
  await expect(bar).toContainText('This scene is open in another tab');

  await clickVisible(second, bar.getByRole('button', { name: 'Edit a copy' }));
  await expect(bar).toHaveCount(0);
  await selectInOutliner(second, 'Ball');
  await second.getByLabel('Radius', { exact: true }).fill('0.2');
  expect(await radius(second)).toBe(0.2);
  await second.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  await first.getByLabel('Radius', { exact: true }).fill('0.33');
  await first.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());

  // Both are kept: the original with the first tab's edit, the copy with the second's.
  await clickVisible(first, first.getByRole('button', { name: 'Scenes' }));
  await expect(first.getByRole('list', { name: 'Your scenes' }).getByRole('listitem')).toContainText([/Untitled scene.*open/, /Untitled scene \(copy\)/]);
  expect(await radius(first)).toBe(0.33);
});

test('when the editing tab closes, a read-only tab on its scene may edit it, with the latest saved work', async ({ context }) => {
  const first = await context.newPage();
  await openEditor(first);
  await selectInOutliner(first, 'Ball');
  await first.getByLabel('Radius', { exact: true }).fill('0.27');
  await first.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  const second = await context.newPage();
  await openEditor(second);
  await expect(second.locator('.read-only-bar')).toBeVisible();
  await first.close({ runBeforeUnload: true });
  await expect(second.locator('.read-only-bar')).toHaveCount(0);
  await expect(second.locator('.diagnostics')).toContainText('you can edit it here now');
  await selectInOutliner(second, 'Ball');
  await expect(second.getByLabel('Radius', { exact: true })).toHaveValue('0.27');
  await second.getByLabel('Radius', { exact: true }).fill('0.28');
  await expect(second.locator('.diagnostics')).not.toContainText('read-only');
});

test('a lost device that cannot come back says what was tried, once', async ({ page }) => {
  await openEditor(page);
  await page.evaluate(() => {
    const gpu = navigator.gpu as unknown as { requestAdapter: () => Promise<null> };
    gpu.requestAdapter = async () => null;
    (window as unknown as { __isoform: { app: { loseDevice(): void } } }).__isoform.app.loseDevice();
  });
  const message = page.locator('.viewport-message');
  await expect(message).toContainText('asked the browser for a new one 5 times over 3.75 seconds', { timeout: 15_000 });
  await expect(message).toContainText('WebGPU is present but found no usable adapter');
  await expect(message).not.toContainText('..');
  await expect(message).not.toContainText('--enable-unsafe-webgpu');
});

test('a full storage quota is reported, the work stays in the tab, and a download is offered', async ({ page }) => {
  await openEditor(page);
  await page.evaluate(() => {
    IDBObjectStore.prototype.put = function put() { throw new DOMException('The quota has been exceeded.', 'QuotaExceededError'); };
  });
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.4');
  await page.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  await expect(page.locator('.diagnostics')).toContainText("Autosave failed (the browser's storage for this site is full)");
  const download = page.getByRole('button', { name: 'Download the scene' });
  const [file] = await Promise.all([page.waitForEvent('download'), clickVisible(page, download)]);
  expect(file.suggestedFilename()).toBe('Untitled scene.json');
  const radius = await page.evaluate(() => (window as unknown as { __isoform: { doc: Doc } }).__isoform.doc.root.children.find((c) => c.name === 'Blob')!.children.find((c) => c.name === 'Ball')!.params.radius);
  expect(radius).toBe(0.4);
});

test('a device lost again right after it was restored is not retried forever: the view says presenting fails', async ({ page }) => {
  await openEditor(page);
  const lose = () => page.evaluate(() => (window as unknown as { __isoform: { app: { loseDevice(): void } } }).__isoform.app.loseDevice());
  await lose();
  await expect(page.locator('.diagnostics')).toContainText('the view was restored on a new one');
  await idle(page);
  await lose();
  const message = page.locator('.viewport-message');
  await expect(message).toContainText('lost again');
  await expect(message).toContainText('cannot present it on this system');
  expect(await page.evaluate(() => (window as unknown as { __isoform: { app: { deviceLosses: number } } }).__isoform.app.deviceLosses)).toBe(2);
});
