/**
 * The editor's workflow, with real clicks at real coordinates (each target
 * checked visible and on top first): the add palette, one-step booleans, the
 * command palette and the `?` overlay drawn from the command table, the view
 * kept in the document, named undo steps and the history, Shift+D's move,
 * and the side panels' widths.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { addFromPalette, canvasShot, clickVisible, idle, onScreen, openEditor, pixelDifference, selectInOutliner, type Vec3 } from './helpers.ts';

type Node = { id: string; name: string; kind: string; transform: { position: Vec3 }; children: Node[] };
type Camera = { position: Vec3; target: Vec3; fov: number; projection: string };
interface Hooks {
  doc: { root: Node; camera: Camera };
  app: {
    store: { selection: string | null; undoLabel: string | null };
    camera: { state(): Camera };
    commands: { commands: { id: string; label: string; keys?: string[] }[] };
    lastShareLink: string | null;
  };
  flushAutosave(): Promise<void>;
}
const hooks = <T>(page: Page, f: (h: Hooks) => T) => page.evaluate(f as never) as Promise<T>;
const doc = (page: Page) => hooks(page, (h) => (window as unknown as { __isoform: Hooks }).__isoform.doc);
const shape = (n: Node): string => `${n.kind}${n.children.length ? `[${n.children.map(shape).join(',')}]` : ''}`;

async function emptyScene(page: Page): Promise<void> {
  await clickVisible(page, page.getByRole('button', { name: 'Scenes' }));
  await clickVisible(page, page.getByRole('listitem', { name: 'Empty scene' }).getByRole('button').first());
  await idle(page);
}

/** Drags in the viewport from its centre by (dx, dy) pixels (left button: orbit). */
async function dragViewport(page: Page, dx: number, dy: number): Promise<void> {
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  // From the sky at the right edge, under the buttons: nothing to pick or drag there.
  const x = box.x + box.width * 0.92, y = box.y + box.height * 0.55;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 3 });
  await page.mouse.move(x + dx, y + dy, { steps: 3 });
  await page.mouse.up();
  await idle(page);
}

test.beforeEach(async ({ page }) => {
  await openEditor(page);
});

test('Add: "death" finds the Death Star, which lands on the surface under the view centre, beside the selection', async ({ page }) => {
  await selectInOutliner(page, 'Block');
  await page.keyboard.press('Shift+A');
  const palette = page.getByRole('dialog', { name: 'Add palette' });
  await expect(palette).toBeVisible();
  await page.keyboard.type('death');
  await expect(palette.getByRole('option').first()).toHaveText(/Death star/);
  await expect(palette.locator('.palette-footer')).toContainText('bite');
  await clickVisible(page, palette.getByRole('option', { name: /Death star/ }).first());
  await idle(page);
  const d = await doc(page);
  // Beside Block, in its parent (the blob), not inside it.
  const blob = d.root.children.find((c) => c.name === 'Blob')!;
  expect(blob.children.map((c) => c.name)).toEqual(['Ball', 'Block', 'Death star']);
  const star = blob.children[2]!;
  // On the surface under the centre: not at the origin, and on screen near the middle of the viewport.
  expect(star.transform.position).not.toEqual([0, 0, 0]);
  const at = await onScreen(page, star.transform.position);
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  expect(Math.abs(at.x - (box.x + box.width / 2))).toBeLessThan(4);
  expect(Math.abs(at.y - (box.y + box.height / 2))).toBeLessThan(4);
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toHaveAttribute('title', /^Undo: Add Death star/);
  // The palette opened from the keyboard again shows it first, as recent.
  await page.keyboard.press('Shift+A');
  await expect(palette.getByRole('option').first()).toHaveText(/Death star/);
  await page.keyboard.press('Escape');
  await expect(palette).toBeHidden();
});

test('the holed cube: a box, a cylinder, Subtract from… in the node menu, a click on the box', async ({ page }) => {
  await emptyScene(page);
  await addFromPalette(page, 'Box', 'cube');
  await addFromPalette(page, 'Cylinder');
  // Through the middle of the box, and taller than it.
  for (const [label, value] of [['Position x', '0'], ['Position y', '0.4'], ['Position z', '0'], ['Radius', '0.2'], ['Half height', '0.8']] as const) {
    const f = page.getByLabel(label, { exact: true });
    await f.fill(value);
    await f.press('Enter');
  }
  await idle(page);
  const before = await canvasShot(page);
  await page.getByRole('treeitem', { name: /^Cylinder/ }).locator('> .tree-row').click({ button: 'right' });
  await clickVisible(page, page.getByRole('menuitem', { name: /^Subtract from/ }));
  await expect(page.locator('.mode-banner')).toContainText('Click the node to subtract Cylinder from');
  // A point of the box's side, away from the cylinder and the gizmo.
  const side = await onScreen(page, [-0.35, 0.15, 0.5]);
  await page.mouse.click(side.x, side.y);
  // The pick is read back from the GPU: the banner goes once it has answered.
  await expect(page.locator('.mode-banner')).toBeHidden();
  await idle(page);
  expect(shape((await doc(page)).root)).toBe('union[subtraction[box,cylinder]]');
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toHaveAttribute('title', /^Undo: Subtract Cylinder from Box/);
  // The hole shows: the top face's middle is now open.
  expect(pixelDifference(before, await canvasShot(page))).toBeGreaterThan(0.003);
  // The same from the keyboard alone: undo, then the palette's command and the tree.
  await page.keyboard.press('Control+z');
  await selectInOutliner(page, 'Cylinder');
  await page.keyboard.press('F3');
  await page.keyboard.type('subtract from');
  await page.keyboard.press('Enter');
  await selectInOutliner(page, 'Box');
  await idle(page);
  expect(shape((await doc(page)).root)).toBe('union[subtraction[box,cylinder]]');
});

test('every command is in the command palette, and the ? overlay lists every command that has a key', async ({ page }) => {
  const commands = await hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.commands.commands.map((c) => ({ id: c.id, label: c.label, keys: c.keys ?? [] })));
  expect(commands.length).toBeGreaterThan(150);
  await page.keyboard.press('Control+k');
  const palette = page.getByRole('dialog', { name: 'Command palette' });
  await expect(palette).toBeVisible();
  // Typing each label finds its command (in the page: 170 searches, each as a keystroke would run it).
  const missing = await page.evaluate((list) => {
    const input = document.querySelector<HTMLInputElement>('dialog.palette[open] input')!;
    return list.filter((c) => {
      input.value = c.label;
      input.dispatchEvent(new Event('input'));
      return !input.closest('dialog')!.querySelector(`[role="option"][data-id="${c.id}"]`);
    }).map((c) => c.id);
  }, commands);
  expect(missing).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(palette).toBeHidden();

  // The help button opens the overlay (and so does ?).
  await clickVisible(page, page.getByRole('button', { name: 'Help: keys, mouse and commands' }));
  const overlay = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(overlay).toBeVisible();
  const listed = await overlay.locator('tr[data-command]').evaluateAll((rows) => rows.map((r) => r.getAttribute('data-command')));
  expect(listed.sort()).toEqual(commands.filter((c) => c.keys.length > 0).map((c) => c.id).sort());
  await expect(overlay.getByRole('table', { name: 'Mouse and camera' })).toContainText('orbit the camera');
  await page.keyboard.press('Escape');
  await page.keyboard.press('?');
  await expect(overlay).toBeVisible();
});

test('the view is kept: reload, share link and save give it back; undo does not move it', async ({ page, context, browser }) => {
  await page.addInitScript(() => { delete (window as unknown as Record<string, unknown>).showSaveFilePicker; });
  const start = await hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.camera.state());
  await selectInOutliner(page, 'Ring');
  await page.getByLabel('Name').fill('Halo');
  await page.getByLabel('Name').press('Enter');
  await dragViewport(page, -60, 20);
  await clickVisible(page, page.getByRole('button', { name: 'Projection' }));
  await expect.poll(async () => (await doc(page)).camera.projection).toBe('orthographic');
  const view = (await doc(page)).camera;
  expect(view.position).not.toEqual(start.position);
  // Undo takes the rename back, not the view.
  await page.keyboard.press('Control+z');
  expect((await doc(page)).camera).toEqual(view);
  expect((await doc(page)).root.children[2]!.name).toBe('Ring');

  // Reload: the autosaved scene opens where the view was.
  await hooks(page, (h) => (window as unknown as { __isoform: Hooks }).__isoform.flushAutosave());
  await page.reload();
  await page.waitForFunction(() => '__isoform' in window);
  await idle(page);
  const reloaded = await hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.camera.state());
  expect(reloaded.projection).toBe('orthographic');
  reloaded.position.forEach((v, i) => expect(v).toBeCloseTo(view.position[i]!, 4));

  // A share link opens at the view, in someone else's browser.
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.getByRole('button', { name: 'Share link' }).click();
  await expect.poll(() => hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.lastShareLink)).not.toBeNull();
  const link = (await hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.lastShareLink))!;
  const other = await (await browser.newContext()).newPage();
  await other.goto(link);
  await other.waitForFunction(() => '__isoform' in window);
  await idle(other);
  const shared = await hooks(other, () => (window as unknown as { __isoform: Hooks }).__isoform.app.camera.state());
  expect(shared.projection).toBe('orthographic');
  shared.target.forEach((v, i) => expect(v).toBeCloseTo(view.target[i]!, 4));
  await other.close();

  // Save writes it into the file, and Reset view goes back to the start.
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  const saved = JSON.parse(readFileSync(await (await download).path(), 'utf8'));
  expect(saved.camera.projection).toBe('orthographic');
  saved.camera.position.forEach((v: number, i: number) => expect(v).toBeCloseTo(view.position[i]!, 4));
  await page.keyboard.press('Home');
  await expect.poll(async () => (await doc(page)).camera.position.map((v, i) => Math.abs(v - start.position[i]!) < 1e-4)).toEqual([true, true, true]);
});

test('History lists the steps by name and jumps; Shift+D moves the copy until a click, Esc puts it back', async ({ page }) => {
  // Most of it is pipeline builds (jumping to Start and back rebuilds): room for a loaded machine.
  test.setTimeout(120_000);
  // Wide enough for the toolbar's History button; low, as the picture's size is most of the time here.
  await page.setViewportSize({ width: 1010, height: 380 });
  await selectInOutliner(page, 'Ring');
  await page.keyboard.press('Shift+D');
  await expect(page.locator('.mode-banner')).toContainText('Moving Ring copy');
  const ring = (await doc(page)).root.children[2]!.transform.position;
  // Esc: the copy stays, on the original.
  await page.keyboard.press('Escape');
  const copy = () => doc(page).then((d) => d.root.children.find((c) => c.name === 'Ring copy')!);
  expect((await copy()).transform.position).toEqual(ring);
  // Again, and this time it follows the pointer to the right, and a click puts it down.
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  await page.mouse.move(box.x + 100, box.y + box.height - 60);
  await page.keyboard.press('Shift+D');
  await page.mouse.move(box.x + 140, box.y + box.height - 60, { steps: 4 });
  await page.mouse.move(box.x + 200, box.y + box.height - 60, { steps: 4 });
  await page.mouse.click(box.x + 200, box.y + box.height - 60);
  await idle(page);
  const moved = (await doc(page)).root.children.find((c) => c.name === 'Ring copy copy')!;
  expect(moved.transform.position[0]).toBeGreaterThan(ring[0] + 0.1);
  // The click put it down and picked nothing: the copy is still selected.
  expect(await hooks(page, () => (window as unknown as { __isoform: Hooks }).__isoform.app.store.selection)).toBe(moved.id);
  await expect(page.getByRole('button', { name: 'Undo', exact: true })).toHaveAttribute('title', /^Undo: Duplicate Ring copy/);

  await clickVisible(page, page.getByRole('button', { name: 'History' }));
  const list = page.getByRole('list', { name: 'Undo history' });
  await expect(list.getByRole('button')).toHaveText(['Start', 'Duplicate Ring', 'Duplicate Ring copy']);
  await clickVisible(page, list.getByRole('button', { name: 'Start' }));
  await expect.poll(async () => (await doc(page)).root.children.length).toBe(3);
  await expect(list.getByRole('button', { name: 'Start' })).toHaveAttribute('aria-current', 'step');
  await clickVisible(page, list.getByRole('button', { name: 'Duplicate Ring copy' }));
  await expect.poll(async () => (await doc(page)).root.children.length).toBe(5);
});

test('at 760 px the whole Add palette shows and works by mouse; the outliner widens and keeps its width', async ({ page }) => {
  await page.setViewportSize({ width: 760, height: 600 });
  await selectInOutliner(page, 'Ball');
  await clickVisible(page, page.getByRole('button', { name: 'Add…', exact: true }));
  const palette = page.getByRole('dialog', { name: 'Add palette' });
  const box = (await palette.boundingBox())!;
  expect(box.x).toBeGreaterThanOrEqual(0);
  expect(box.y).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width).toBeLessThanOrEqual(760);
  expect(box.y + box.height).toBeLessThanOrEqual(600);
  // The list scrolls inside the palette: its last item can be scrolled to and clicked.
  const last = palette.getByRole('option').last();
  await last.scrollIntoViewIfNeeded();
  const name = (await last.locator('.palette-label').textContent())!;
  await clickVisible(page, last);
  await idle(page);
  // The last item is a modifier: the selected ball has it now.
  const ball = (await doc(page)).root.children[1]!.children[0] as Node & { modifiers: { kind: string }[] };
  expect(ball.modifiers.length, name).toBe(1);

  // At 760 px the toolbar's narrow-window button opens every command, for the mouse.
  await clickVisible(page, page.getByRole('button', { name: 'More commands' }));
  await expect(page.getByRole('dialog', { name: 'Command palette' })).toBeVisible();
  await page.keyboard.press('Escape');

  // Wider, the outliner's edge drags it wider, and the width stays after a reload.
  await page.setViewportSize({ width: 1100, height: 600 });
  const bar = page.getByRole('separator', { name: 'Outliner width' });
  const b = (await bar.boundingBox())!;
  await page.mouse.move(b.x + b.width / 2, b.y + 200);
  await page.mouse.down();
  await page.mouse.move(b.x + 80, b.y + 200, { steps: 4 });
  await page.mouse.up();
  const wide = (await page.locator('.outliner').boundingBox())!.width;
  expect(wide).toBeGreaterThan(280);
  await page.reload();
  await page.waitForFunction(() => '__isoform' in window);
  expect(Math.abs((await page.locator('.outliner').boundingBox())!.width - wide)).toBeLessThan(2);
});
