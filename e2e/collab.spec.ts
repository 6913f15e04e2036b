/**
 * Editing together: three browser contexts in one room of a real
 * `isoform serve` child process. Edits made at once by mouse and keyboard in
 * each converge to one document; each picture is a fresh load's; a remote
 * value edit builds no pipeline; a view link cannot edit; and when the server
 * is killed the editors keep working and merge once it is back.
 */
import { expect, test, type Browser, type Page } from '@playwright/test';
import { addFromPalette, canvasShot, clickVisible, idle, pixelDifference, selectInOutliner } from './helpers.ts';
import { invite, startServer, type ServerProcess } from '../tests/helpers/syncServer.ts';
import { roomLink, type RoomLink } from '../src/sync/links.ts';

type Doc = { root: { name: string; children: Doc['root'][] }; camera: unknown };
interface Hooks {
  doc: Doc;
  pipelineBuilds: number;
  room: { status: { state: string; unsynced: number } } | null;
  app: { store: { fullDoc: unknown } };
  load(json: unknown): void;
}
const hooks = <T>(page: Page, f: (h: Hooks, a: unknown) => T, arg?: unknown) =>
  page.evaluate(([src, a]) => new Function('h', 'a', `return (${src})(h, a)`)((window as unknown as { __isoform: Hooks }).__isoform, a), [f.toString(), arg] as const) as Promise<T>;
/** The shared document without the view (each person has their own camera). */
const content = (page: Page) => hooks(page, (h) => JSON.stringify({ ...(h.app.store.fullDoc as object), camera: null }));
const names = (page: Page) => hooks(page, (h) => {
  const out: string[] = [];
  const walk = (n: Doc['root']) => { out.push(n.name); n.children.forEach(walk); };
  walk(h.doc.root);
  return out.join(',');
});

let server: ServerProcess;
let links: { edit: RoomLink; view: RoomLink };
const EDITOR = 'http://localhost:4173/';

test.beforeAll(async () => {
  server = await startServer();
  links = invite('public/examples/hello-sdf.json', server.port, EDITOR);
});
test.afterAll(async () => {
  await server?.kill('SIGKILL');
});

async function join(browser: Browser, link: RoomLink): Promise<Page> {
  const context = await browser.newContext();
  const page = await context.newPage();
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await page.goto(roomLink(EDITOR, link));
  await page.waitForFunction(() => (window as unknown as { __isoform?: Hooks }).__isoform?.room != null, null, { timeout: 30_000 });
  await idle(page);
  return page;
}

test('three editors in one room: edits made at once converge, each picture is a fresh load\'s, a remote value edit builds nothing', async ({ browser }) => {
  test.setTimeout(150_000);
  const [a, b, c] = [await join(browser, links.edit), await join(browser, links.edit), await join(browser, links.edit)];
  await expect(a.getByRole('status', { name: 'Room' })).toHaveText('Connected');
  // At once, by hand: A types a radius, B deletes the cross, C adds a torus.
  await selectInOutliner(a, 'Ball');
  await selectInOutliner(b, 'Cross');
  const buildsC = await hooks(c, (h) => h.pipelineBuilds);
  await a.getByLabel('Radius', { exact: true }).fill('0.8');
  await a.getByLabel('Radius', { exact: true }).press('Enter');
  await b.keyboard.press('Delete');
  await addFromPalette(c, 'Torus');
  // Everyone ends with the same document.
  await expect.poll(async () => new Set([await content(a), await content(b), await content(c)]).size, { timeout: 20_000 }).toBe(1);
  const tree = await names(a);
  expect(tree).toContain('Torus');
  expect(tree).not.toContain('Cross');
  expect(tree).not.toContain('Bar X');
  // The picture each shows is what a fresh editor draws from that document (nothing selected: a selection is tinted).
  for (const p of [a, b, c]) {
    await p.evaluate(() => (window as unknown as { __isoform: { select(id: null): void } }).__isoform.select(null));
    await idle(p);
  }
  const fresh = await (await browser.newContext()).newPage();
  await fresh.goto('/');
  await idle(fresh);
  const json = await hooks(a, (h) => h.app.store.fullDoc);
  await hooks(fresh, (h, j) => h.load(j), json);
  await idle(fresh);
  const want = await canvasShot(fresh);
  for (const p of [a, b, c]) expect(pixelDifference(await canvasShot(p), want)).toBeLessThan(0.02);

  // Presence: A sees the two others; B's selection is outlined in A's outliner; A follows B's view.
  await expect(a.getByRole('group', { name: 'People in the room' }).getByRole('button')).toHaveCount(2);
  const unselected = await canvasShot(a);
  await selectInOutliner(b, 'Torus');
  await expect(a.getByRole('treeitem', { name: /^Torus/ }).locator('> .tree-row')).toHaveClass(/peer-selected/);
  // And in A's viewport, in B's colour: a uniform, no build.
  const buildsA = await hooks(a, (h) => h.pipelineBuilds);
  await expect.poll(async () => pixelDifference(unselected, await canvasShot(a)), { timeout: 10_000 }).toBeGreaterThan(0.002);
  expect(await hooks(a, (h) => h.pipelineBuilds)).toBe(buildsA);
  const bName = await b.evaluate(() => localStorage.getItem('isoform:name'));
  await clickVisible(a, a.getByRole('button', { name: `Follow ${bName}` }));
  const view = { position: [5, 4, 6], target: [0, 0.5, 0], fov: 45, projection: 'perspective' };
  await b.evaluate((v) => (window as unknown as { __isoform: { app: { camera: { setState(c: unknown): void } } } }).__isoform.app.camera.setState(v), view);
  await expect.poll(() => a.evaluate(() => (window as unknown as { __isoform: { app: { camera: { state(): { position: number[] } } } } }).__isoform.app.camera.state().position.map((x) => Math.round(x * 100) / 100)), { timeout: 10_000 }).toEqual([5, 4, 6]);
  await clickVisible(a, a.getByRole('button', { name: `Stop following ${bName}` }));

  // A value edit from A is a values edit on C: no pipeline build there.
  const before = await hooks(c, (h) => h.pipelineBuilds);
  expect(before).toBeGreaterThan(buildsC);
  await selectInOutliner(a, 'Ball');
  await a.getByLabel('Radius', { exact: true }).fill('0.6');
  await a.getByLabel('Radius', { exact: true }).press('Enter');
  await expect.poll(() => content(c), { timeout: 10_000 }).toBe(await content(a));
  await idle(c);
  expect(await hooks(c, (h) => h.pipelineBuilds)).toBe(before);

  // A view link sees all this and cannot change it.
  const v = await join(browser, links.view);
  await expect(v.getByRole('status', { name: 'Room' })).toHaveText('Connected, view only');
  expect(await content(v)).toBe(await content(a));
  await selectInOutliner(v, 'Torus');
  await v.keyboard.press('Delete');
  await expect(v.locator('.diagnostics')).toContainText('This is a view link');
  expect(await names(v)).toContain('Torus');
});

test('the server killed mid-session: editors keep working offline, say so, and merge when it is back', async ({ browser }) => {
  test.setTimeout(150_000);
  const [a, b] = [await join(browser, links.edit), await join(browser, links.edit)];
  await server.kill('SIGKILL');
  await expect(a.getByRole('status', { name: 'Room' })).toHaveText(/^(Offline|Reconnecting)/, { timeout: 20_000 });
  await selectInOutliner(a, 'Ball');
  await a.getByLabel('Radius', { exact: true }).fill('0.45');
  await a.getByLabel('Radius', { exact: true }).press('Enter');
  await expect(a.getByRole('status', { name: 'Room' })).toHaveText(/^Offline \(1 unsynced change\)|^Reconnecting/);
  await addFromPalette(b, 'Box');
  server = await startServer(server.dataDir, server.port);
  await expect.poll(async () => (await content(a)) === (await content(b)), { timeout: 60_000 }).toBe(true);
  await expect(a.getByRole('status', { name: 'Room' })).toHaveText('Connected', { timeout: 20_000 });
  expect(await names(a)).toContain('Box');
  // What the server keeps has both: a new editor gets it.
  const c = await join(browser, links.edit);
  expect(await content(c)).toBe(await content(a));
});

test('Share → Invite makes a room from the open scene; its view link, revoked there, opens nothing', async ({ browser }) => {
  test.setTimeout(120_000);
  const context = await browser.newContext();
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  const page = await context.newPage();
  await page.setViewportSize({ width: 1200, height: 520 });
  await page.goto('/');
  await idle(page);
  await clickVisible(page, page.getByRole('button', { name: 'Invite', exact: true }));
  const dialog = page.getByRole('dialog', { name: 'Invite' });
  await dialog.getByLabel('Sync server').fill(`ws://127.0.0.1:${server.port}`);
  await clickVisible(page, dialog.getByRole('button', { name: 'Create room' }));
  const view = await dialog.getByLabel('Can view link').inputValue();
  const edit = await dialog.getByLabel('Can edit link').inputValue();
  expect(edit).toMatch(/^http:\/\/localhost:4173\/#room=/);
  await clickVisible(page, dialog.getByRole('button', { name: 'Copy' }).first());
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(edit);
  // Open the room here: this tab edits the room's scene, the one it had.
  const before = await content(page);
  await clickVisible(page, dialog.getByRole('button', { name: 'Open the room here' }));
  await expect(page.getByRole('status', { name: 'Room' })).toHaveText('Connected', { timeout: 20_000 });
  expect(await content(page)).toBe(before);
  // Revoke the view link: a new tab with it is refused, and says so.
  await clickVisible(page, page.getByRole('button', { name: 'Invite', exact: true }));
  await clickVisible(page, dialog.getByRole('button', { name: 'Revoke' }).nth(1));
  await expect(dialog.getByRole('status')).toContainText('link is revoked');
  const late = await (await browser.newContext()).newPage();
  await late.goto(view);
  await expect(late.locator('.diagnostics')).toContainText('The sync server refused this link: this link was revoked', { timeout: 30_000 });
  await expect(late.getByRole('status', { name: 'Room' })).toHaveText(/^Refused/);
});
