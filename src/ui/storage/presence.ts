/**
 * Who else is in the room (Yjs awareness, through Hocuspocus's provider):
 * each person's name and colour, their selection and their view. Avatars sit
 * in the toolbar; a click on one follows that person's camera until the view
 * is moved here. The nodes others have selected are outlined in their colour
 * in the outliner and in the viewport.
 */
import type { CameraState } from '../../scene/index.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

/** The part of y-protocols' Awareness this uses. */
export interface AwarenessLike {
  readonly clientID: number;
  getStates(): Map<number, Record<string, unknown>>;
  setLocalStateField(field: string, value: unknown): void;
  on(event: 'change', f: () => void): void;
  off(event: 'change', f: () => void): void;
}

export interface PeerState {
  readonly id: number;
  readonly name: string;
  readonly color: string;
  readonly selection: readonly string[];
  readonly camera: CameraState | null;
}

const COLOURS = ['#e8590c', '#2f9e44', '#1c7ed6', '#ae3ec9', '#f08c00', '#0ca678', '#d6336c', '#5c7cfa'];
const NAME_KEY = 'isoform:name';

/** This person's name in rooms (kept in this browser), made up the first time. */
export function localName(): string {
  try {
    const kept = localStorage.getItem(NAME_KEY);
    if (kept) return kept;
    const made = `Guest ${Math.floor(1000 + Math.random() * 9000)}`;
    localStorage.setItem(NAME_KEY, made);
    return made;
  } catch {
    return 'Guest';
  }
}

export const colourOf = (id: number): string => COLOURS[id % COLOURS.length]!;

function peerOf(id: number, s: Record<string, unknown>): PeerState | null {
  const user = s.user as { name?: unknown; color?: unknown } | undefined;
  if (!user || typeof user.name !== 'string') return null;
  const selection = Array.isArray(s.selection) ? s.selection.filter((x): x is string => typeof x === 'string') : [];
  const c = s.camera as CameraState | undefined;
  const camera = c && Array.isArray(c.position) && Array.isArray(c.target) && typeof c.fov === 'number' ? c : null;
  return { id, name: user.name.slice(0, 40), color: typeof user.color === 'string' && /^#[0-9a-f]{6}$/i.test(user.color) ? user.color : colourOf(id), selection, camera };
}

export interface PresenceHost {
  readonly store: Store;
  /** Where the avatars go (the toolbar). */
  readonly avatars: HTMLElement;
  readonly outliner: HTMLElement;
  /** This person's view now, and a way to set it (following someone). */
  camera(): CameraState;
  setCamera(c: CameraState): void;
  /** Outlines others' selections in the viewport, each in its person's colour (0xRRGGBB). */
  showSelections(selections: readonly { readonly ids: readonly string[]; readonly color: number }[]): void;
}

export class Presence {
  private following: number | null = null;
  private cameraTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly unsubscribe: () => void;
  private readonly changed = () => this.render();

  constructor(private readonly awareness: AwarenessLike, private readonly host: PresenceHost) {
    awareness.setLocalStateField('user', { name: localName(), color: colourOf(awareness.clientID) });
    awareness.setLocalStateField('selection', [...host.store.selected]);
    awareness.setLocalStateField('camera', host.camera());
    awareness.on('change', this.changed);
    this.unsubscribe = host.store.subscribe((e) => {
      if (e === 'selection') awareness.setLocalStateField('selection', [...host.store.selected]);
      if (e === 'camera') this.publishCamera();
      // The outliner draws its rows again on document and selection changes: the outlines go back on.
      if (e === 'document' || e === 'selection' || e === 'solo' || e === 'focus') this.outline();
    });
    this.render();
  }

  /** Everyone else in the room, in the order they joined. */
  peers(): PeerState[] {
    const out: PeerState[] = [];
    for (const [id, s] of this.awareness.getStates()) {
      if (id === this.awareness.clientID) continue;
      const p = peerOf(id, s);
      if (p) out.push(p);
    }
    return out.sort((a, b) => a.id - b.id);
  }

  /** Stops following (the view was moved here). */
  stopFollowing(): void {
    if (this.following === null) return;
    this.following = null;
    this.render();
  }

  private publishCamera(): void {
    if (this.cameraTimer) return;
    this.cameraTimer = setTimeout(() => {
      this.cameraTimer = null;
      this.awareness.setLocalStateField('camera', this.host.camera());
    }, 100);
  }

  /** What the avatars and the selections were last drawn from: a peer's camera moving alone redraws neither. */
  private avatarsKey = '';
  private followedView = '';
  private selectionsKey = '';

  private render(): void {
    const peers = this.peers();
    if (this.following !== null && !peers.some((p) => p.id === this.following)) this.following = null;
    const followed = peers.find((p) => p.id === this.following);
    const view = followed?.camera ? JSON.stringify(followed.camera) : '';
    // Their view, once each time it changes (anyone else's change leaves this one's view alone).
    if (followed?.camera && view !== this.followedView) this.host.setCamera(followed.camera);
    this.followedView = view;
    const avatarsKey = JSON.stringify([this.following, peers.map((p) => [p.id, p.name, p.color])]);
    if (avatarsKey !== this.avatarsKey) {
      this.avatarsKey = avatarsKey;
      this.drawAvatars(peers);
    }
    const selections = peers.filter((p) => p.selection.length > 0).map((p) => ({ ids: p.selection, color: parseInt(p.color.slice(1), 16) }));
    const selectionsKey = JSON.stringify(selections);
    if (selectionsKey !== this.selectionsKey) {
      this.selectionsKey = selectionsKey;
      this.outline();
      // A uniform write and a frame: only when a selection changed, not at each step of someone's orbit.
      this.host.showSelections(selections);
    }
  }

  private drawAvatars(peers: readonly PeerState[]): void {
    this.host.avatars.replaceChildren(...peers.map((p) => {
      const following = p.id === this.following;
      const b = h('button', {
        type: 'button', class: 'avatar', 'aria-pressed': String(following),
        title: `${p.name}${following ? ' (following: click to stop)' : ': click to follow their view'}`,
        'aria-label': `${following ? 'Stop following' : 'Follow'} ${p.name}`,
      }, p.name.trim().slice(0, 1).toUpperCase() || '?');
      b.style.setProperty('--peer-color', p.color);
      b.addEventListener('click', () => {
        this.following = following ? null : p.id;
        this.render();
      });
      return b;
    }));
  }

  /** Outlines in the outliner the nodes others have selected, each in its person's colour. */
  private outline(): void {
    const byNode = new Map<string, PeerState[]>();
    for (const p of this.peers()) for (const id of p.selection) byNode.set(id, [...(byNode.get(id) ?? []), p]);
    for (const row of this.host.outliner.querySelectorAll<HTMLElement>('li[role="treeitem"]')) {
      const who = byNode.get(row.dataset.nodeId ?? '');
      const target = row.querySelector<HTMLElement>(':scope > .tree-row') ?? row;
      target.classList.toggle('peer-selected', !!who);
      if (who) {
        target.style.setProperty('--peer-color', who[0]!.color);
        target.dataset.peers = who.map((p) => p.name).join(', ');
        target.title = `Selected by ${target.dataset.peers}`;
      } else if (target.dataset.peers !== undefined) {
        delete target.dataset.peers;
        target.removeAttribute('title');
      }
    }
  }

  destroy(): void {
    this.awareness.off('change', this.changed);
    this.unsubscribe();
    if (this.cameraTimer) clearTimeout(this.cameraTimer);
    this.host.avatars.replaceChildren();
    this.host.showSelections([]);
  }
}
