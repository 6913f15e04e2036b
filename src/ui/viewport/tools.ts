/**
 * The viewport's tools over the picture, in the order their pointer handlers
 * must go: the gizmo first (a press on it is not also a pick), then the
 * light and slice handles, then the parameter handles; and the notice that
 * says why a drag was refused.
 */
import type { Store } from '../pipeline/store.ts';
import { Gizmo, type FlatOf } from './gizmo.ts';
import { ParamHandles } from './handles.ts';
import { ViewportNotice } from './notice.ts';
import { ViewHandles } from './viewHandles.ts';
import type { ViewportCamera } from './viewport.ts';

export interface ToolsHost {
  readonly viewport: HTMLElement;
  readonly overlayBar: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly camera: ViewportCamera;
  readonly store: Store;
  readonly flatOf: FlatOf;
  /** The picture drops to a lower resolution while something moves. */
  setInteracting(on: boolean): void;
}

export interface ViewportTools {
  readonly gizmo: Gizmo;
  /** Absent where the gizmo is (no WebGL for its overlay). */
  readonly viewHandles: ViewHandles | null;
  readonly handles: ParamHandles | null;
}

export function viewportTools(host: ToolsHost): ViewportTools {
  const gizmo = new Gizmo(host.viewport, host.overlayBar, host.canvas, host.camera, host.store, host.flatOf);
  if (gizmo.unavailable) return { gizmo, viewHandles: null, handles: null };
  // Before the parameter handles: a press on the sun or the slice plane's dots is theirs.
  const viewHandles = new ViewHandles(host.viewport, host.canvas, () => host.camera.camera, gizmo.scene, () => gizmo.render());
  viewHandles.onDragging = (on) => host.setInteracting(on);
  const handles = new ParamHandles(host.viewport, host.canvas, () => host.camera.camera, host.store, host.flatOf, gizmo.scene,
    () => gizmo.render(), () => gizmo.controls.dragging);
  handles.onDragging = (on) => host.setInteracting(on);
  gizmo.controls.addEventListener('dragging-changed', (e) => host.setInteracting(!!e.value));
  // A drag on a number given by an expression (other than one parameter) is refused: the view says why.
  const notice = new ViewportNotice(host.viewport);
  gizmo.onRefused = (why) => notice.show(`Not moved: ${why}`);
  handles.onRefused = (why) => notice.show(`Not changed: ${why}`);
  return { gizmo, viewHandles, handles };
}
