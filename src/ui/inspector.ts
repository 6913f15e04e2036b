/**
 * The inspector: fields for the selected node, generated from its op's
 * parameter declarations. Runtime fields (values) and structural ones
 * (rebuild the shader) look different. The panel is rebuilt only when the
 * selection or the node's kind changes; otherwise fields update in place so
 * typing and dragging keep focus.
 */
import { getOp, opsInCategory, type ParamDecl, type ParamValue } from '../ops/index.ts';
import {
  changeKind, findNode, renameNode, setColor, setParam, setTransform,
  type SceneDocument, type SceneNode, type Transform, type Vec3,
} from '../scene/index.ts';
import { h } from './dom.ts';
import { colorField, numberField, selectField, textField, vec3Field, type Field } from './fields.ts';
import type { Store } from './store.ts';

type Updater = (node: SceneNode) => void;

export class Inspector {
  private renderedFor: string | null = null;
  private updaters: Updater[] = [];

  constructor(private readonly root: HTMLElement, private readonly store: Store) {
    store.subscribe((e) => {
      if (e === 'document' || e === 'selection') this.refresh();
    });
    this.refresh();
  }

  private refresh(): void {
    const id = this.store.selection;
    const node = id ? findNode(this.store.doc.root, id) : null;
    const key = node ? `${node.id}:${node.kind}` : '';
    if (key !== this.renderedFor) {
      this.renderedFor = key;
      this.build(node);
    } else if (node) {
      for (const u of this.updaters) u(node);
    }
  }

  private build(node: SceneNode | null): void {
    this.updaters = [];
    this.root.replaceChildren(h('h2', { class: 'panel-title' }, 'Inspector'));
    if (!node) {
      this.root.append(h('p', { class: 'empty-note' }, 'Select a node in the outliner to edit it.'));
      return;
    }
    const op = getOp(node.kind);
    const store = this.store;
    const id = node.id;
    const edit = (label: string, f: (d: SceneDocument) => ReturnType<typeof setParam>, key: string | null) =>
      store.apply(label, f, key);
    const commit = () => store.commit();
    const add = <T>(field: Field<T>, read: (n: SceneNode) => T) => {
      this.root.append(field.element);
      this.updaters.push((n) => field.update(read(n)));
    };

    this.root.append(h('div', { class: 'node-heading' }, h('span', { class: `badge ${op.category}` }, op.label), h('code', {}, node.id)));
    add(textField({ label: 'Name', value: node.name, onChange: (v) => edit('Rename', (d) => renameNode(d, id, v), null) }), (n) => n.name);
    add(selectField({
      label: 'Kind', value: node.kind, structural: true,
      help: 'Changing the kind rebuilds the shader.',
      options: opsInCategory(op.category).map((o) => ({ value: o.kind, label: o.label })),
      onChange: (v) => edit('Change kind', (d) => changeKind(d, id, v), null),
    }), (n) => n.kind);

    if (op.params.length > 0) this.root.append(h('h3', { class: 'section' }, 'Parameters'));
    for (const decl of op.params) add(this.paramField(node, decl, commit), (n) => n.params[decl.name] as never);

    this.root.append(h('h3', { class: 'section' }, 'Transform'));
    const tf = <V>(label: string, changes: (v: V) => Partial<Transform>, key: string) =>
      (v: V) => edit(label, (d) => setTransform(d, id, changes(v)), `${id}:${key}`);
    add(vec3Field({ label: 'Position', value: node.transform.position, step: 0.01,
      onInput: tf('Move', (v: Vec3) => ({ position: v }), 'position'), onCommit: commit }), (n) => n.transform.position);
    add(vec3Field({ label: 'Rotation', value: node.transform.rotation, step: 1, help: 'Degrees about X, then Y, then Z.',
      onInput: tf('Rotate', (v: Vec3) => ({ rotation: v }), 'rotation'), onCommit: commit }), (n) => n.transform.rotation);
    add(numberField({ label: 'Scale', value: node.transform.scale, step: 0.01, range: [0.1, 4],
      onInput: tf('Scale', (v: number) => ({ scale: v }), 'scale'), onCommit: commit }), (n) => n.transform.scale);

    this.root.append(h('h3', { class: 'section' }, 'Material'));
    add(colorField({
      label: op.category === 'combiner' ? 'Tint' : 'Colour', value: node.material.color,
      onInput: (v) => edit('Colour', (d) => setColor(d, id, v), `${id}:color`), onCommit: commit,
    }), (n) => n.material.color);
  }

  private paramField(node: SceneNode, decl: ParamDecl, commit: () => void): Field<never> {
    const id = node.id;
    const set = (v: ParamValue) => this.store.apply(`Set ${decl.label}`, (d) => setParam(d, id, decl.name, v), `${id}:${decl.name}`);
    const value = node.params[decl.name];
    switch (decl.type) {
      case 'float':
        return numberField({
          label: decl.label, value: value as number, step: decl.step, range: decl.range, help: decl.help, onInput: set, onCommit: commit,
        }) as Field<never>;
      case 'vec3':
        return vec3Field({ label: decl.label, value: value as number[], help: decl.help, onInput: set, onCommit: commit }) as Field<never>;
      case 'enum':
        return selectField({ label: decl.label, value: value as string, options: decl.options, help: decl.help, onChange: set }) as Field<never>;
      case 'bool':
        return selectField({
          label: decl.label, value: String(value), help: decl.help,
          options: [{ value: 'true', label: 'On' }, { value: 'false', label: 'Off' }],
          onChange: (v) => set(v === 'true'),
        }) as unknown as Field<never>;
      case 'int':
        return selectField({
          label: decl.label, value: String(value), help: decl.help,
          options: Array.from({ length: decl.max - decl.min + 1 }, (_, i) => ({ value: String(decl.min + i), label: String(decl.min + i) })),
          onChange: (v) => set(Number(v)),
        }) as unknown as Field<never>;
    }
  }
}
