/**
 * The thesis's "Hello SDF" dice (a rounded box intersected with a ball, minus
 * three cylinders), built from an empty scene with the mouse and shortcuts
 * only: the add palette, the outliner, parameter handles, Shift+D and the rotate
 * gizmo with Ctrl snapping. No coordinate is typed. Then every step is undone.
 */
import { expect, test, type Page } from '@playwright/test';
import { canvasShot, idle, onScreen, openEditor, pixelDifference, selectInOutliner, type Vec3, addFromPalette } from './helpers.ts';

type Node = { id: string; name: string; kind: string; params: Record<string, unknown>; transform: { position: Vec3; rotation: Vec3; scale: number }; children: Node[] };
interface Hooks { app: { store: { doc: { root: Node }; canUndo: boolean; selection: string | null }; gizmo: { controls: { axis: string | null } } | null; handles: { screenPoints(): { param: string; component: number | null; x: number; y: number }[] } } }
const app = 'window.__isoform.app';

const doc = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.doc);
const selectedNode = (page: Page) => page.evaluate(() => {
  const a = (window as unknown as { __isoform: Hooks }).__isoform.app;
  const find = (n: Node): Node | null => (n.id === a.store.selection ? n : n.children.map(find).find(Boolean) ?? null);
  return find(a.store.doc.root)!;
});
const shape = (n: Node): string => `${n.kind}${n.children.length ? `[${n.children.map(shape).join(',')}]` : ''}`;

async function add(page: Page, label: string): Promise<void> {
  await addFromPalette(page, label);
  await idle(page);
}

/** Drags the selected node's handle for `param` to the world point `to`, in a few steps. */
async function dragHandle(page: Page, param: string, to: (t: number) => Vec3): Promise<void> {
  const handles = await page.evaluate(`${app}.handles.screenPoints()`) as { param: string; x: number; y: number }[];
  const h = handles.find((x) => x.param === param)!;
  expect(h, `a ${param} handle`).toBeDefined();
  await page.mouse.move(h.x, h.y);
  await page.mouse.down();
  for (const t of [0.25, 0.5, 0.75, 1]) {
    const s = await onScreen(page, to(t));
    await page.mouse.move(s.x, s.y, { steps: 2 });
  }
  await page.mouse.up();
  await idle(page);
}

/**
 * Turns the selected node a quarter turn about a world axis with the rotate
 * gizmo, Ctrl held to snap: finds the axis's ring by hovering, then drags
 * along it until the node's rotation reads ±90 about that axis.
 */
async function quarterTurn(page: Page, centre: Vec3, axis: 'X' | 'Z'): Promise<void> {
  // The ring of X lies in the YZ plane, that of Z in XY; pick a point of it that faces the camera.
  const ring = (r: number, a: number): Vec3 => (axis === 'X'
    ? [centre[0], centre[1] + r * Math.sin(a), centre[2] + r * Math.cos(a)]
    : [centre[0] + r * Math.cos(a), centre[1] + r * Math.sin(a), centre[2]]);
  const start = axis === 'X' ? 0.35 : -0.35;
  let radius = 0;
  for (let r = 0.2; r < 2 && !radius; r += 0.04) {
    const s = await onScreen(page, ring(r, start));
    await page.mouse.move(s.x, s.y);
    if (await page.evaluate(`${app}.gizmo.controls.axis`) === axis) radius = r;
  }
  expect(radius, `the ${axis} ring`).toBeGreaterThan(0);
  const component = axis === 'X' ? 0 : 2;
  await page.keyboard.down('Control');
  await page.mouse.down();
  for (let a = start; a < start + 3; a += 0.06) {
    const s = await onScreen(page, ring(radius, a));
    await page.mouse.move(s.x, s.y);
    const rot = (await selectedNode(page)).transform.rotation;
    if (Math.abs(Math.abs(rot[component]) - 90) < 1e-6) break;
  }
  await page.mouse.up();
  await page.keyboard.up('Control');
  await idle(page);
  const rot = (await selectedNode(page)).transform.rotation;
  expect(Math.abs(rot[component])).toBe(90);
}

test('Hello SDF: the dice from an empty scene by mouse and keyboard, then undone step by step', async ({ page }) => {
  test.setTimeout(240_000);
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
  await page.getByRole('button', { name: 'Scenes' }).click();
  await page.getByRole('listitem', { name: 'Empty scene' }).getByRole('button').first().click();
  await idle(page);
  const empty = await doc(page);
  expect(empty.root.children).toEqual([]);
  const blank = await canvasShot(page);

  // Subtraction > Intersection > Round box: each new combiner is selected and waits for children, so the
  // next node goes inside it, at its origin. The first lands where the camera looks: the empty scene has no
  // surface there, so at the camera's target.
  await add(page, 'Subtraction');
  await add(page, 'Intersection');
  await add(page, 'Round box');
  const centre: Vec3 = [0, 0.4, 0];
  const at = (x: number, y: number, z: number): Vec3 => [centre[0] + x, centre[1] + y, centre[2] + z];
  // Softer edges: the rounding handle sits on the edge between +X and +Y; pull it inwards along the diagonal.
  await dragHandle(page, 'radius', (t) => at(0.5 - 0.09 * t, 0.5 - 0.09 * t, 0));
  const box = await selectedNode(page);
  expect(box.params.radius as number).toBeGreaterThan(0.2);

  // The ball, into the intersection, made bigger with its radius handle (up, right and back from the centre).
  await selectInOutliner(page, 'Intersection');
  await add(page, 'Sphere');
  const k = 1 / Math.sqrt(3);
  await dragHandle(page, 'radius', (t) => [centre[0] + (0.5 + 0.2 * t) * k, centre[1] + (0.5 + 0.2 * t) * k, centre[2] - (0.5 + 0.2 * t) * k]);
  expect(Math.abs(((await selectedNode(page)).params.radius as number) - 0.7)).toBeLessThan(0.03);

  // The first cylinder, into the subtraction: thinner with its radius handle, longer with its height handle.
  await selectInOutliner(page, 'Subtraction');
  await add(page, 'Cylinder');
  await dragHandle(page, 'radius', (t) => at(0.4 - 0.15 * t, 0, 0));
  await dragHandle(page, 'halfHeight', (t) => at(0, 0.5 + 0.35 * t, 0));
  const bar = await selectedNode(page);
  expect(Math.abs((bar.params.radius as number) - 0.25)).toBeLessThan(0.03);
  expect(bar.params.halfHeight as number).toBeGreaterThan(0.75);

  // Two copies, turned a quarter about X and about Z with the rotate gizmo. Shift+D starts moving the copy
  // with the pointer; a key (E here, Enter below) puts it down where it is, on the original.
  await page.keyboard.press('Shift+D');
  await page.keyboard.press('e');
  await quarterTurn(page, centre, 'X');
  await page.locator(`li[data-node-id="${bar.id}"] > .tree-row`).click();
  await page.keyboard.press('Shift+D');
  await page.keyboard.press('Enter');
  await quarterTurn(page, centre, 'Z');

  const built = await doc(page);
  expect(shape(built.root)).toBe('union[subtraction[intersection[roundBox,sphere],cylinder,cylinder,cylinder]]');
  const cut = built.root.children[0]!.children.slice(1).map((c) => c.transform.rotation.map((r) => Math.abs(r)).join(','));
  expect(cut.sort()).toEqual(['0,0,0', '0,0,90', '90,0,0']);
  // Every node is where the add palette put it: nothing was typed.
  const positions: string[] = [];
  const visit = (n: Node) => { positions.push(n.transform.position.join(',')); n.children.forEach(visit); };
  built.root.children.forEach(visit);
  expect([...new Set(positions)].sort()).toEqual(['0,0,0', '0,0.4,0']);

  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Move', exact: true }).click();
  await idle(page);
  await page.screenshot({ path: test.info().outputPath('hello-sdf.png') });
  expect(await page.evaluate(() => document.querySelector('.diagnostics')?.textContent)).toContain('No problems');

  // Undo it all: back to the empty scene and its picture.
  for (let i = 0; i < 40 && await page.evaluate(`${app}.store.canUndo`); i++) await page.keyboard.press('Control+z');
  expect(await page.evaluate(`${app}.store.canUndo`)).toBe(false);
  expect(await doc(page)).toEqual(empty);
  await idle(page);
  expect(pixelDifference(await canvasShot(page), blank)).toBeLessThan(0.001);
});
