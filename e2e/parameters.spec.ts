/**
 * What a person brings, by real clicks and keys: a parameter that drives 50
 * nodes moves them all with no pipeline build; `=width / 2` typed into the
 * inspector; rename rewrites, delete is refused while used; a gizmo drag on a
 * number that is one parameter moves the parameter, on another expression it
 * is refused and the view says why; Make component, a second instance from
 * the Add palette (no build), Open, Close and Unlink; a code node's source
 * edited, an error shown at its line and column, then fixed.
 */
import { expect, test, type Page } from '@playwright/test';
import { addFromPalette, canvasShot, clickVisible, idle, onScreen, openEditor, pipelineBuilds, pixelDifference, selectInOutliner, type Vec3 } from './helpers.ts';

interface Hooks {
  load(json: unknown): void;
  doc: { parameters?: Record<string, { value: number; expr?: string }>; root: Node; components?: { id: string; name: string }[] };
  app: { gizmo: { controls: { axis: string | null } } | null };
}
interface Node { id: string; kind: string; name: string; params: Record<string, unknown>; exprs?: Record<string, string>; transform: { position: Vec3 }; children: Node[]; component?: string }

const hooks = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.doc);
const t = (position: unknown[]) => ({ position, rotation: [0, 0, 0], scale: 1 });
const leaf = (id: string, kind: string, params: Record<string, unknown>, position: unknown[], color = [0.7, 0.5, 0.3]) => ({
  id, kind, name: id, transform: t(position), material: { color }, params, modifiers: [], children: [],
});

/** A ground and 50 spheres whose radius is `size` and whose height follows it. */
function fifty(): unknown {
  const balls = Array.from({ length: 50 }, (_, i) => leaf(`n${i + 3}`, 'sphere', { radius: { expr: 'size' } }, [(i % 10) * 0.5 - 2.25, { expr: 'size' }, Math.floor(i / 10) * 0.5 - 1]));
  return {
    format: 'isoform-scene', version: 6, parameters: { size: { value: 0.15, min: 0.05, max: 0.3, step: 0.01 }, lift: { value: 0.5 } },
    root: { id: 'n1', kind: 'union', name: 'Scene', transform: t([0, 0, 0]), material: { color: [1, 1, 1] }, params: {}, modifiers: [],
      children: [leaf('n2', 'plane', { normal: [0, 1, 0], height: 0 }, [0, 0, 0], [0.3, 0.3, 0.3]), ...balls] },
    camera: { position: [0, 3.2, 4.2], target: [0, 0, 0], fov: 45 },
  };
}

async function load(page: Page, json: unknown): Promise<void> {
  await page.evaluate((j) => (window as unknown as { __isoform: Hooks }).__isoform.load(j), json);
  await idle(page);
}

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('a parameter slider moves the 50 nodes it drives without a pipeline build; =expressions, rename and delete in the panels', async ({ page }) => {
  await load(page, fifty());
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  const row = page.locator('.parameter-row[data-parameter="size"]');
  const slider = row.getByRole('slider', { name: 'size slider' });
  await expect(slider).toBeVisible();
  const box = (await slider.boundingBox())!;
  // On top where the drag starts, as a person's pointer would find it.
  expect(await slider.evaluate((el, p) => document.elementFromPoint(p.x, p.y) === el, { x: box.x + box.width * 0.4, y: box.y + box.height / 2 })).toBe(true);
  await page.mouse.move(box.x + box.width * 0.4, box.y + box.height / 2);
  await page.mouse.down();
  for (const f of [0.55, 0.7, 0.9]) await page.mouse.move(box.x + box.width * f, box.y + box.height / 2);
  await page.mouse.up();
  await idle(page);
  const size = (await hooks(page)).parameters!.size!.value;
  expect(size).toBeGreaterThan(0.2);
  const doc = await hooks(page);
  expect(doc.root.children.slice(1).every((n) => n.params.radius === size && n.transform.position[1] === size)).toBe(true);
  expect(await pipelineBuilds(page)).toBe(builds);
  expect(pixelDifference(before, await canvasShot(page))).toBeGreaterThan(0.02);

  // Typing =lift / 2 into a field of the inspector makes it an expression, shown with its value.
  await selectInOutliner(page, 'n7');
  const z = page.getByLabel('Position z');
  await clickVisible(page, z);
  await z.fill('=lift / 2');
  await z.press('Enter');
  await idle(page);
  expect((await hooks(page)).root.children[5]!.exprs!['transform.position[2]']).toBe('lift / 2');
  await expect(page.locator('.inspector .vec-note').first()).toContainText('z = lift / 2 = 0.25');
  // Rename rewrites every expression; delete is refused while used, saying where.
  await clickVisible(page, page.getByRole('button', { name: 'Rename lift' }));
  const input = page.getByLabel('New name for lift');
  await input.fill('raise');
  await input.press('Enter');
  await idle(page);
  expect((await hooks(page)).root.children[5]!.exprs!['transform.position[2]']).toBe('raise / 2');
  await clickVisible(page, page.getByRole('button', { name: 'Delete raise' }));
  await expect(page.locator('.parameters-panel .field-error').first()).toContainText('raise is still used by n7 (root.children[5].transform.position[2])');
  expect(Object.keys((await hooks(page)).parameters!)).toEqual(['size', 'raise']);
});

test('a gizmo drag on a number that is one parameter moves the parameter; on another expression it is refused and the view says why', async ({ page }) => {
  await load(page, {
    format: 'isoform-scene', version: 6, parameters: { x: { value: 0 } },
    root: { id: 'n1', kind: 'union', name: 'Scene', transform: t([0, 0, 0]), material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [
      // Unions, which have no parameter handles to catch the press before the gizmo does.
      { ...leaf('n2', 'union', {}, [{ expr: 'x' }, 0.5, 0]), children: [leaf('n5', 'sphere', { radius: 0.3 }, [0, 0, 0])] },
      { ...leaf('n3', 'union', {}, [{ expr: 'x + 1' }, 0.5, 0]), children: [leaf('n6', 'box', { halfExtents: [0.2, 0.2, 0.2] }, [0, 0, 0])] },
      leaf('n4', 'sphere', { radius: 0.2 }, [{ expr: 'x' }, 1.2, 0]),
    ] },
    camera: { position: [0, 1.5, 4.5], target: [0.3, 0.5, 0], fov: 45 },
  });
  const drag = async (centre: Vec3) => {
    let found = 0;
    for (let s = 0.15; s < 1.2; s += 0.05) {
      const p = await onScreen(page, [centre[0] + s, centre[1], centre[2]]);
      await page.mouse.move(p.x, p.y);
      if (await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.gizmo?.controls.axis ?? null) === 'X') { found = s; break; }
    }
    expect(found).toBeGreaterThan(0);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) {
      const p = await onScreen(page, [centre[0] + found + 0.1 * i, centre[1], centre[2]]);
      await page.mouse.move(p.x, p.y);
    }
    await page.mouse.up();
    await idle(page);
  };
  await selectInOutliner(page, 'n2');
  await idle(page);
  await drag([0, 0.5, 0]);
  const x = (await hooks(page)).parameters!.x!.value;
  expect(x).toBeGreaterThan(0.3);
  // Everything that follows x followed it.
  expect((await hooks(page)).root.children[2]!.transform.position[0]).toBe(x);
  expect((await hooks(page)).root.children[1]!.transform.position[0]).toBeCloseTo(x + 1, 6);
  await selectInOutliner(page, 'n3');
  await idle(page);
  await drag([x + 1, 0.5, 0]);
  await expect(page.locator('.viewport-notice')).toContainText('Position X of n3 is the expression "x + 1": a drag cannot change it');
  expect((await hooks(page)).parameters!.x!.value).toBe(x);
});

test('Make component, a second instance from the Add palette with no build, Open and Close, Unlink; a code node\'s source with an error, then fixed', async ({ page }) => {
  // The starter scene: make its blend a component, with its blend thickness as a parameter.
  await page.getByRole('treeitem', { name: /^Blob/ }).locator('> .tree-row').click({ button: 'right' });
  await clickVisible(page, page.getByRole('menuitem', { name: /Make component/ }));
  const dialog = page.getByRole('dialog', { name: 'Make component' });
  await expect(dialog).toBeVisible();
  await dialog.getByLabel('Make Blob k a parameter').check();
  await clickVisible(page, dialog.getByRole('button', { name: 'Make component' }));
  await expect(dialog).toBeHidden();
  await idle(page);
  let doc = await hooks(page);
  expect(doc.components!.map((c) => c.name)).toEqual(['Blob']);
  const instance = doc.root.children[1]!;
  expect(instance).toMatchObject({ kind: 'instance', component: doc.components![0]!.id });
  const builds = await pipelineBuilds(page);
  await clickVisible(page, page.getByRole('button', { name: 'Add…', exact: true }));
  const palette = page.getByRole('dialog', { name: 'Add palette' });
  await palette.getByRole('combobox').fill('blob');
  await clickVisible(page, palette.getByRole('option', { name: 'Blob', exact: true }).first());
  await idle(page);
  doc = await hooks(page);
  expect(doc.root.children.filter((n) => n.kind === 'instance')).toHaveLength(2);
  expect(await pipelineBuilds(page)).toBe(builds);
  // Open: the tree is the definition's; Close goes back.
  await page.getByRole('treeitem', { name: /^Blob/ }).first().locator('> .tree-row').click();
  await clickVisible(page, page.locator('.inspector').getByRole('button', { name: 'Open', exact: true }));
  await expect(page.locator('.focus-bar')).toContainText('Scene › Blob');
  await expect(page.getByRole('treeitem', { name: /^Ball/ })).toBeVisible();
  await clickVisible(page, page.locator('.focus-bar').getByRole('button', { name: 'Close' }));
  await expect(page.locator('.focus-bar')).toBeHidden();
  await page.getByRole('treeitem', { name: /^Blob/ }).first().locator('> .tree-row').click();
  await clickVisible(page, page.locator('.inspector').getByRole('button', { name: 'Unlink', exact: true }));
  await idle(page);
  expect((await hooks(page)).root.children.filter((n) => n.kind === 'instance')).toHaveLength(1);

  // A code node: its source in the Code panel, an error at its line and column, then a fix.
  await addFromPalette(page, 'Code');
  await clickVisible(page, page.locator('.inspector').getByRole('button', { name: 'Edit source' }));
  const source = page.getByRole('textbox', { name: 'Code node source' });
  await expect(source).toBeVisible();
  const good = await source.inputValue();
  await source.fill(good.replace('length(p) - radius', 'length(p) - raduis'));
  await expect(page.locator('.code-status')).toContainText('3:22: unknown name "raduis" — the last good program is still drawn');
  const kept = (await hooks(page)).root.children.at(-1)! as Node & { source?: string };
  expect(kept.kind).toBe('code');
  const codeBuilds = await pipelineBuilds(page);
  await source.fill(good.replace('length(p) - radius', 'length(p) - radius * 0.5'));
  await expect(page.locator('.code-status')).toContainText('compiled');
  await idle(page);
  expect(((await hooks(page)).root.children.at(-1)! as Node & { source?: string }).source).toContain('radius * 0.5');
  expect(await pipelineBuilds(page)).toBe(codeBuilds + 1);
});
