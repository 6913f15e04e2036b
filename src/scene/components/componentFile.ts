/**
 * A component on its own, to keep in a library or share as a file
 * (`.isoform-component.json`): the component, and every component its
 * definition uses (instances inside it), in the document's form.
 *
 *   { "format": "isoform-component", "version": 6, "component": { ...a component... }, "uses": [ ...components... ] }
 *
 * Reading one validates it as a scene that holds one instance of it, so it
 * is checked exactly as a document is, and errors name its JSON paths.
 */
import { quote } from '../file/checker.ts';
import { findComponent } from './components.ts';
import { componentJson } from '../file/documentJson.ts';
import { CURRENT_VERSION, FORMAT, identityTransform, componentsOf, type Component, type SceneDocument, type SceneNode } from '../types.ts';
import { formatErrors, validateDocument } from '../file/validate.ts';

export const COMPONENT_FORMAT = 'isoform-component';
export const COMPONENT_FILE_SUFFIX = '.isoform-component.json';

/** The components a component's definition uses, directly or not, each once, dependencies first. */
export function componentClosure(doc: SceneDocument, id: string): Component[] {
  const out: Component[] = [];
  const visit = (cid: string, trail: string[]): void => {
    if (out.some((c) => c.id === cid) || trail.includes(cid)) return;
    const c = findComponent(doc, cid);
    if (!c) return;
    const walkNode = (n: SceneNode) => { if (n.kind === 'instance' && n.component) visit(n.component, [...trail, cid]); n.children.forEach(walkNode); };
    walkNode(c.root);
    out.push(c);
  };
  visit(id, []);
  return out;
}

/** The component file's text for one component of a document. */
export function componentFileText(doc: SceneDocument, id: string): string | null {
  const all = componentClosure(doc, id);
  const main = all.find((c) => c.id === id);
  if (!main) return null;
  const uses = all.filter((c) => c.id !== id);
  return `${JSON.stringify({ format: COMPONENT_FORMAT, version: CURRENT_VERSION, component: componentJson(main), uses: uses.map(componentJson) }, null, 2)}\n`;
}

export type ParsedComponent =
  | { readonly ok: true; readonly component: Component; readonly uses: readonly Component[] }
  | { readonly ok: false; readonly error: string };

/** Reads component file text; every problem is named by its path in the file. */
export function parseComponentFile(text: string): ParsedComponent {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    return { ok: false, error: 'the file is not JSON, so not an Isoform component' };
  }
  const top = json as { format?: unknown; version?: unknown; component?: unknown; uses?: unknown };
  if (typeof json !== 'object' || json === null || top.format !== COMPONENT_FORMAT) {
    return { ok: false, error: `this is not an Isoform component (its format must be ${quote(COMPONENT_FORMAT)})` };
  }
  const uses = Array.isArray(top.uses) ? top.uses : [];
  const main = top.component as { id?: unknown } | undefined;
  const holder = {
    format: FORMAT, version: top.version,
    components: [main, ...uses],
    root: {
      id: 'componentFileHolder', kind: 'union', name: 'Component', transform: identityTransform, material: { color: [1, 1, 1] }, params: {}, modifiers: [],
      children: [{ id: 'componentFileInstance', kind: 'instance', name: 'Instance', component: main?.id, transform: identityTransform, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [] }],
    },
  };
  const r = validateDocument(holder);
  if (!r.ok) {
    const errors = r.errors.map((e) => ({ ...e, path: e.path.replace(/^components\[0\]/, 'component').replace(/^components\[(\d+)\]/, (_, i: string) => `uses[${Number(i) - 1}]`) }));
    return { ok: false, error: `the component is not valid: ${formatErrors(errors)}` };
  }
  const [component, ...rest] = componentsOf(r.doc);
  return { ok: true, component: component!, uses: rest };
}

