import { expect, test, type Page } from '@playwright/test';
import { idle, openEditor, pipelineBuilds, selectInOutliner } from './helpers.ts';

interface Node { id: string; kind: string; name: string; children: Node[]; transform: { position: number[] } }
const doc = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: { root: Node } } }).__isoform.doc) as Promise<{ root: Node }>;
const names = async (page: Page) => (await doc(page)).root.children.map((c) => c.name);
const selected = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { app: { store: { selected: string[] } } } }).__isoform.app.store.selected);

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('Ctrl+C and Ctrl+V copy a subtree through the system clipboard, into another tab too', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await selectInOutliner(page, 'Blob');
  await page.locator('canvas.viewport-canvas').focus();
  await page.keyboard.press('Control+c');
  await expect(page.locator('.diagnostics')).toContainText('Copied the node');
  const text = await page.evaluate(() => navigator.clipboard.readText());
  expect(JSON.parse(text).format).toBe('isoform-nodes');

  // Pasting with the ring selected puts the copy after the ring, with fresh ids, selected.
  await selectInOutliner(page, 'Ring');
  await page.keyboard.press('Control+v');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring', 'Blob']);
  const pasted = (await doc(page)).root.children[3]!;
  expect(pasted.id).toBe('n7');
  expect(pasted.children.map((c) => c.id)).toEqual(['n8', 'n9']);
  expect(await selected(page)).toEqual(['n7']);
  await page.keyboard.press('Control+z');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring']);

  // Another tab, another document: the same clipboard.
  const other = await context.newPage();
  await openEditor(other);
  await other.getByRole('button', { name: 'Scenes' }).click();
  await other.getByRole('button', { name: 'Open New scene' }).click();
  await selectInOutliner(other, 'Scene');
  await other.keyboard.press('Control+v');
  expect(await names(other)).toEqual(['Ground', 'Blob', 'Ring', 'Blob']);
  await idle(other);

  // Text that is not nodes pastes nothing.
  await other.evaluate(() => navigator.clipboard.writeText('hello'));
  await other.keyboard.press('Control+v');
  expect(await names(other)).toEqual(['Ground', 'Blob', 'Ring', 'Blob']);
});

test('Shift+D duplicates next to the original; Delete removes the whole selection in one step; Ctrl+G groups; F frames', async ({ page }) => {
  await selectInOutliner(page, 'Ring');
  await page.keyboard.press('Shift+D');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring', 'Ring copy']);
  expect(await selected(page)).toEqual(['n7']);
  await page.getByRole('treeitem', { name: /^Ball/ }).locator('> .tree-row').click({ modifiers: ['Shift'] });
  expect(await selected(page)).toEqual(['n7', 'n4']);
  await page.keyboard.press('Delete');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring']);
  expect((await doc(page)).root.children[1]!.children.map((c) => c.name)).toEqual(['Block']);
  await page.keyboard.press('Control+z');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring', 'Ring copy']);

  // Ctrl+G groups siblings into a new union, where the first of them was.
  await page.getByRole('treeitem', { name: /^Ground/ }).locator('> .tree-row').click();
  await page.getByRole('treeitem', { name: /^Ring copy/ }).locator('> .tree-row').click({ modifiers: ['Shift'] });
  await page.keyboard.press('Control+g');
  expect(await names(page)).toEqual(['Group', 'Blob', 'Ring']);
  expect((await doc(page)).root.children[0]!.children.map((c) => c.name)).toEqual(['Ground', 'Ring copy']);
  await page.keyboard.press('Control+z');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Ring', 'Ring copy']);

  // F turns the camera onto the ring (centre 0, 0.2, 1.1) without a rebuild.
  await idle(page);
  const builds = await pipelineBuilds(page);
  await page.getByRole('treeitem', { name: /^Ring Torus/ }).locator('> .tree-row').click();
  await page.keyboard.press('f');
  const target = await page.evaluate(() => (window as unknown as { __isoform: { app: { camera: { state(): { target: number[] } } } } }).__isoform.app.camera.state().target);
  expect(target[0]).toBeCloseTo(0, 5);
  expect(target[1]).toBeCloseTo(0.2, 5);
  expect(target[2]).toBeCloseTo(1.1, 5);
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds);
});

// 60 edits: each commit re-renders the panels and rebuilds what changed, so this is most of a minute on CI.
test('60 random edits, then 60 undos give the starting document, and 60 redos the end', async ({ page }) => {
  test.setTimeout(90_000);
  const result = await page.evaluate(() => {
    type Hooks = {
      doc: unknown;
      app: { store: { apply(label: string, f: (d: never) => unknown, key?: string | null): string | null; undo(): void; redo(): void; commit(): void }; nodes: { addNode(kind: string, at: null): void }; duplicateSelection(): void };
      select(id: string | null): void;
      edits: Record<string, (...a: unknown[]) => unknown>;
    };
    const w = (window as unknown as { __isoform: Hooks }).__isoform;
    let seed = 7;
    const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
    const pick = <T>(a: readonly T[]): T => a[Math.floor(rand() * a.length)]!;
    type N = { id: string; kind: string; children: N[] };
    const all = (): N[] => { const out: N[] = []; const visit = (n: N) => { out.push(n); n.children.forEach(visit); }; visit((w.doc as { root: N }).root); return out; };
    const start = JSON.stringify(w.doc);
    let applied = 0;
    for (let i = 0; applied < 60 && i < 600; i++) {
      const nodes = all();
      const n = pick(nodes);
      const before = w.doc;
      const r = rand();
      if (r < 0.25) w.app.store.apply('move', (d) => w.edits.setTransform!(d, n.id, { position: [rand() * 2 - 1, rand(), rand() * 2 - 1] }) as never);
      else if (r < 0.4) w.app.store.apply('colour', (d) => w.edits.setColor!(d, n.id, [rand(), rand(), rand()]) as never);
      else if (r < 0.5) w.app.store.apply('rename', (d) => w.edits.renameNode!(d, n.id, `N${i}`) as never);
      else if (r < 0.65) { w.select(n.id); w.app.nodes.addNode(pick(['sphere', 'box', 'torus', 'union', 'smoothUnion', 'capsule']), null); }
      else if (r < 0.75 && nodes.length > 3 && n.id !== (w.doc as { root: N }).root.id) w.app.store.apply('delete', (d) => w.edits.deleteNode!(d, n.id) as never);
      else if (r < 0.85) w.app.store.apply('modifier', (d) => w.edits.addModifier!(d, n.id, pick(['round', 'onion', 'twist', 'mirror'])) as never);
      else if (r < 0.95 && n.kind === 'sphere') w.app.store.apply('radius', (d) => w.edits.setParam!(d, n.id, 'radius', 0.1 + rand()) as never);
      else if (n.children.length === 0) { w.select(n.id); w.app.duplicateSelection(); }
      w.app.store.commit();
      if (w.doc !== before) applied++;
    }
    const end = JSON.stringify(w.doc);
    for (let i = 0; i < applied; i++) w.app.store.undo();
    const undone = JSON.stringify(w.doc);
    for (let i = 0; i < applied; i++) w.app.store.redo();
    return { applied, startOk: undone === start, endOk: JSON.stringify(w.doc) === end, changed: end !== start };
  });
  expect(result).toEqual({ applied: 60, startOk: true, endOk: true, changed: true });
  await idle(page);
});

test('the ? overlay lists the shortcuts; the code panel shows the WGSL with the selected node highlighted', async ({ page }) => {
  await page.keyboard.press('?');
  const overlay = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(overlay).toBeVisible();
  await expect(overlay).toContainText('Shift+D');
  await page.keyboard.press('Escape');
  await expect(overlay).toBeHidden();

  await page.getByRole('button', { name: 'Code', exact: true }).click();
  const code = page.getByRole('region', { name: 'Generated WGSL' });
  await expect(code).toContainText('fn sceneDistance(p: vec3f) -> f32');
  await selectInOutliner(page, 'Ring');
  // Nodes are evaluated by their plan's functions (one per signature: the ball and the ring differ).
  await expect(code.locator('.code-line.selected').first()).toHaveText(/^fn torus_0_d\(p: vec3f, rec: u32\)/);
  // A structural edit shows the new code: a sphere now, evaluated by the function the ball uses.
  await page.getByLabel('Kind').selectOption('sphere');
  await expect(code.locator('.code-line.selected').first()).toHaveText(/^fn sphere_0_d\(/);
  await expect(code).not.toContainText('fn torus_0_d(');
});

test('modifiers reorder by dragging their headings; one undo step puts them back', async ({ page }) => {
  await selectInOutliner(page, 'Ring');
  const add = page.getByLabel('Add', { exact: true });
  for (const kind of ['twist', 'round', 'onion']) {
    await add.selectOption(kind);
    await idle(page);
  }
  const stack = () => page.locator('.modifier .modifier-label').allTextContents();
  expect(await stack()).toEqual(['1. Twist', '2. Round', '3. Onion']);
  const heading = (kind: string) => page.locator(`.modifier[data-modifier="${kind}"] .modifier-heading`);
  // Onion onto the upper half of Twist: first.
  await heading('onion').dragTo(page.locator('.modifier[data-modifier="twist"]'), { targetPosition: { x: 40, y: 4 } });
  await expect.poll(stack).toEqual(['1. Onion', '2. Twist', '3. Round']);
  // Onion onto the lower half of Round: last again.
  const round = page.locator('.modifier[data-modifier="round"]');
  const box = (await round.boundingBox())!;
  await heading('onion').dragTo(round, { targetPosition: { x: 40, y: box.height - 4 } });
  await expect.poll(stack).toEqual(['1. Twist', '2. Round', '3. Onion']);
  await page.keyboard.press('Control+z');
  await expect.poll(stack).toEqual(['1. Onion', '2. Twist', '3. Round']);
});
