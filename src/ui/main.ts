/** Editor entry point. */
import {
  addModifier, addNode, createDefaultScene, createEmptyScene, deleteNode, duplicateNodes, formatErrors, makeNode, noticeText, openShareFragment, parseDocument, renameNode, setColor, setParam,
  serializeDocument, setParameterValue, setTransform, SHARE_PREFIX, validateDocument, type SceneDocument,
} from '../scene/index.ts';
import { App } from './app.ts';
import { h, downloadText } from './dom.ts';
import { DocumentLibrary } from './storage/library.ts';
import { fetchExample, ScenesDialog } from './dialogs/scenes.ts';
import { startOffline } from './storage/offline.ts';
import { joinRoom, statusText, type RoomSession } from './storage/room.ts';
import { Presence } from './storage/presence.ts';
import { parseRoomLink, ROOM_PREFIX } from '../sync/links.ts';
import { installSplitters } from './splitters.ts';
import './styles.css';

const q = <T extends Element>(sel: string) => {
  const el = document.querySelector<T>(sel);
  if (!el) throw new Error(`index.html lacks ${sel}`);
  return el;
};

const app = new App({
  toolbar: q('.toolbar'),
  outliner: q('.outliner'),
  inspector: q('.inspector'),
  diagnostics: q('.diagnostics'),
  viewport: q('.viewport'),
  canvas: q<HTMLCanvasElement>('.viewport-canvas'),
  message: q('.viewport-message'),
}, createDefaultScene());

installSplitters(q('.app'));

const READ_ONLY_REASON = 'This scene is open in another tab, so it is read-only here: choose "Edit a copy" to change it';

/**
 * The bar over the viewport of a tab that shows a scene another tab edits:
 * it says so and offers a copy to edit. Gone once another document is opened.
 */
function showReadOnlyBar(library: DocumentLibrary): void {
  document.querySelector('.read-only-bar')?.remove();
  const copy = h('button', { type: 'button', class: 'primary' }, 'Edit a copy');
  const bar = h('div', { class: 'read-only-bar', role: 'status' },
    h('span', {}, 'This scene is open in another tab. You are viewing it read-only; nothing you do here is saved over it.'), copy);
  copy.addEventListener('click', () => {
    const name = `${app.store.name} (copy)`;
    const doc = app.store.fullDoc;
    bar.remove();
    app.store.load(doc, name, 'library');
    void library.copyOpen(doc, name);
    app.store.say({ kind: 'info', text: `Editing a copy, "${name}"; the other tab keeps the original` });
  });
  document.querySelector('.viewport')?.prepend(bar);
  const off = app.store.subscribe((e) => {
    if (e === 'opened' && !app.store.readOnly) {
      bar.remove();
      off();
    }
  });
}

function openReadOnly(library: DocumentLibrary, doc: SceneDocument, name: string): void {
  app.store.load(doc, name, 'library');
  app.store.setReadOnly(READ_ONLY_REASON);
  showReadOnlyBar(library);
}

/**
 * Brings back the document that was open last (if any), then keeps every
 * document in the library: the open one saves into its entry on each change,
 * anything opened from elsewhere gets a new entry.
 */
async function startLibrary(): Promise<DocumentLibrary | null> {
  const library = await DocumentLibrary.open();
  const dialog = new ScenesDialog(library, {
    newScene: () => app.store.load(createDefaultScene(), 'Untitled scene', 'new'),
    emptyScene: () => app.store.load(createEmptyScene(), 'Untitled scene', 'new'),
    openEntry: async (key) => {
      if (!library) return;
      const r = await library.load(key);
      if (r.ok && r.elsewhere) openReadOnly(library, r.doc, r.name);
      else if (r.ok) app.store.load(r.doc, r.name, 'library');
      else app.store.say({ kind: 'error', text: `${r.error}. The open document is unchanged.` });
    },
    openExample: async (ex) => {
      let r: ReturnType<typeof parseDocument>;
      try {
        r = parseDocument(await fetchExample(ex));
      } catch (e) {
        app.store.say({ kind: 'error', text: `The example "${ex.title}" could not be loaded (${(e as Error).message}). The open document is unchanged.` });
        return;
      }
      if (!r.ok) {
        app.store.say({ kind: 'error', text: `The example "${ex.title}" is invalid: ${formatErrors(r.errors)}` });
        return;
      }
      app.store.load(r.doc, ex.title, 'example');
      app.store.say({ kind: 'info', text: `Opened the example "${ex.title}" as a new scene` });
    },
    renamedOpen: (name) => app.store.rename(name),
  });
  app.showScenes = () => void dialog.open();
  scenes = dialog;
  if (!library) {
    app.store.say({ kind: 'info', text: 'This browser keeps no storage here, so work is not autosaved.' });
    await openSharedLink(null);
    await openRoomLink();
    return null;
  }
  const r = await library.restore();
  if (r.kind === 'restored' && r.elsewhere) openReadOnly(library, r.doc, r.name);
  else if (r.kind === 'restored') app.store.load(r.doc, r.name, 'library');
  else if (r.kind === 'unreadable') {
    app.store.say({ kind: 'error', text: `The autosaved scene "${r.name}" could not be read: ${r.message}. It is kept, unchanged, in Scenes; starting from the default scene.` });
  }
  library.thumbnailer = () => app.thumbnail();
  library.onChangedElsewhere = (doc, name) => {
    if (app.store.readOnly) openReadOnly(library, doc, name);
  };
  library.onFreed = (doc, name) => {
    app.store.load(doc, name, 'library');
    app.store.say({ kind: 'info', text: `The other tab let go of "${name}": you can edit it here now` });
  };
  library.onConflict = (copyName) => {
    app.store.rename(copyName);
    app.store.say({ kind: 'error', text: `This scene was changed in another tab since this one opened it. Nothing was overwritten: your changes here are kept as "${copyName}".` });
  };
  library.onError = (reason) => {
    const keep = h('button', { type: 'button' }, 'Download the scene');
    keep.addEventListener('click', () => downloadText(`${app.store.name.replace(/[^A-Za-z0-9 _-]+/g, '').trim() || 'scene'}.json`, serializeDocument(app.store.fullDoc), 'application/json'));
    app.store.say({ kind: 'error', text: `Autosave failed (${reason}). Your work is still here in this tab; download it to keep it.` });
    document.querySelector('.autosave-failed')?.remove();
    const bar = h('div', { class: 'read-only-bar autosave-failed', role: 'alert' }, h('span', {}, `Autosave failed: ${reason}.`), keep);
    document.querySelector('.viewport')?.prepend(bar);
  };
  app.store.subscribe((e) => {
    // A room's document lives in its own store (the room's Yjs document in IndexedDB), not in Scenes.
    if (app.store.source === 'room') return;
    if (e === 'opened') {
      if (app.store.source !== 'library') void library.begin(app.store.fullDoc, app.store.name, app.store.origin);
      // The new entry's thumbnail, once the new scene is on screen (scripts, loading scene after scene, skip it).
      if (app.store.source !== 'script') void hooks.ready.then(() => app.idle()).then(() => library.updateThumbnail());
    } else if (e === 'document' || e === 'name' || e === 'camera') {
      library.schedule(app.store.fullDoc, app.store.name);
    }
  });
  await openSharedLink(library);
  await openRoomLink();
  return library;
}
let room: RoomSession | null = null;
let presence: Presence | null = null;

function leaveRoom(): void {
  presence?.destroy();
  presence = null;
  room?.leave();
  room = null;
  app.toolbar.showRoom(null);
}

/**
 * A `#room=...` link joins that room: the scene is the room's, edited with
 * everyone in it. Opening another document leaves the room.
 */
async function openRoomLink(name?: string): Promise<void> {
  if (!location.hash.startsWith(ROOM_PREFIX)) return;
  const link = parseRoomLink(location.href);
  if ('error' in link) {
    app.store.say({ kind: 'error', text: `This room link cannot be used: ${link.error}` });
    return;
  }
  app.toolbar.showRoom('Connecting…', 'connecting');
  try {
    room = await joinRoom(app.store, link, (s) => app.toolbar.showRoom(statusText(s), s.state), name);
    presence = new Presence(room.awareness, {
      store: app.store, avatars: app.toolbar.avatars, outliner: q('.outliner'),
      camera: () => app.camera.state(), setCamera: (c) => app.camera.setState(c),
      showSelections: (s) => app.pipeline.setPeerSelections(s),
    });
    app.store.say({ kind: 'info', text: `Joined the shared scene${room.status.readOnly ? ' (view only)' : ''}: edits here reach everyone in it` });
  } catch (e) {
    app.toolbar.showRoom('Refused', 'refused');
    app.store.say({ kind: 'error', text: `${(e as Error).message}. The open document is unchanged.` });
  }
}

// Moving the view here stops following someone's.
app.camera.controls.addEventListener('start', () => presence?.stopFollowing());

app.onJoinRoom = (link) => {
  leaveRoom();
  location.hash = new URL(link).hash;
  void openRoomLink(app.store.name);
};

app.store.subscribe((e) => {
  if (e === 'opened' && room && app.store.source !== 'room') leaveRoom();
});

/** A `#scene=...` link opens its scene as a new entry; the work it replaces stays in the library, and a bad link changes nothing. */
async function openSharedLink(library: DocumentLibrary | null): Promise<void> {
  if (!location.hash.startsWith(SHARE_PREFIX)) return;
  const hash = location.hash;
  const r = openShareFragment(hash);
  // The fragment has done its job; edits from here on are the person's own document.
  history.replaceState(null, '', location.pathname + location.search);
  if (!r.ok) {
    app.store.say({ kind: 'error', text: `${r.error}. The open document is unchanged.` });
    return;
  }
  const previous = library?.openKey ? app.store.name : null;
  app.store.load(r.doc, 'Shared scene', 'link', `link:${linkDigest(hash)}`);
  app.store.say({ kind: 'info', text: `Opened the scene from the link${previous ? `; your previous work is kept in Scenes as "${previous}"` : ''}${noticeText(r.notices)}` });
}

/** A short digest of a share link's fragment (FNV-1a), so the same link finds its entry again. */
function linkDigest(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 0x01000193) >>> 0;
  return `${h.toString(16)}-${text.length}`;
}

let scenes: ScenesDialog | null = null;
const autosaving = startLibrary();
startOffline();

/** Hooks for tests and benchmarks; not an API for scene authors. */
const hooks = {
  app,
  get doc() { return app.store.doc; },
  get stats() { return app.renderer?.stats ?? null; },
  get pipelineBuilds() { return app.renderer?.stats.pipelineBuilds ?? 0; },
  get wgsl() { return app.compiled?.wgsl ?? ''; },
  ready: autosaving.then(() => app.start()),
  /** Writes any pending autosave now and resolves when it is stored. */
  flushAutosave: async () => { await (await autosaving)?.flush(); },
  get library() { return autosaving; },
  /** The room this editor is in (a `#room=` link), or null, and who else is there. */
  get room() { return room; },
  get presence() { return presence; },
  get scenes() { return scenes; },
  select: (id: string | null) => app.store.select(id),
  /** Pure document edits, for tests that drive the store directly (`app.store.apply(label, (d) => edits.setParam(d, …))`). */
  edits: { addModifier, addNode, deleteNode, duplicateNodes, makeNode, renameNode, setColor, setParam, setParameterValue, setTransform },
  breakNextCompile: () => app.breakNextCompile(),
  /** Replaces the document with a JSON value (benchmarks load their scenes this way). */
  load(json: unknown): void {
    const r = validateDocument(json);
    if (!r.ok) throw new Error(formatErrors(r.errors));
    app.store.load(r.doc, 'Loaded scene', 'script');
  },
  /** Draws `count` frames one after another and returns each one's milliseconds until the GPU finished. */
  async timeFrames(count: number): Promise<number[]> {
    const r = app.renderer;
    if (!r) return [];
    const times: number[] = [];
    for (let i = 0; i < count; i++) {
      const t0 = performance.now();
      r.draw();
      await r.finished();
      times.push(performance.now() - t0);
    }
    return times;
  },
  /** Resolves once every build has settled, the last frame is drawn and the GPU is done. */
  async idle(): Promise<void> {
    await hooks.ready;
    await app.idle();
  },
};
(window as unknown as { __isoform: typeof hooks }).__isoform = hooks;
