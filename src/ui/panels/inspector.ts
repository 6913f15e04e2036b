/**
 * The inspector: fields for the selected node, generated from its op's
 * parameter declarations. Runtime fields (values) and structural ones
 * (rebuild the shader) look different. The panel is rebuilt only when the
 * selection or the node's kind changes; otherwise fields update in place so
 * typing and dragging keep focus.
 */
import { getModifier, getOp, modifierKinds, opsInCategory, type ParamDecl, type ParamValue } from '../../ops/index.ts';
import {
  addModifier, changeKind, findNode, moveModifier, removeModifier, renameNode, setColor, setFinish, setModifierParam, setParam, setTransform,
  finishOf, typecheckScene, type EditResult, type SceneDocument, type SceneNode, type Transform, type Vec3,
} from '../../scene/index.ts';
import { h } from '../dom.ts';
import { colorField, numberField, selectField, textField, vec3Field, type Field } from './fields.ts';
import type { Store } from '../pipeline/store.ts';

const MODIFIER_TYPE = 'application/x-isoform-modifier';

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
    // Adding, removing or reordering modifiers changes the panel's layout, so it rebuilds too.
    const key = node ? `${node.id}:${node.kind}:${node.modifiers.map((m) => m.kind).join(',')}` : '';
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
    // Each step names its node, so Undo and the history say what they take back ("Set Radius (Ball)").
    const edit = (label: string, f: (d: SceneDocument) => EditResult, key: string | null) =>
      store.apply(`${label} (${findNode(store.doc.root, id)?.name ?? node.name})`, f, key);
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
    for (const decl of op.params) {
      const set = (v: ParamValue) => edit(`Set ${decl.label}`, (d) => setParam(d, id, decl.name, v), `${id}:${decl.name}`);
      add(this.paramField(decl, node.params[decl.name]!, set, commit), (n) => n.params[decl.name] as never);
    }

    this.buildModifiers(node, edit, commit, add);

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
    if (op.category !== 'combiner') {
      add(numberField({ label: 'Roughness', value: finishOf(node.material)[0], step: 0.01, range: [0, 1],
        help: '0: a mirror-like polish, 1: chalk. Smooth blends mix it with their neighbours.',
        onInput: (v) => edit('Roughness', (d) => setFinish(d, id, { roughness: v }), `${id}:roughness`), onCommit: commit }), (n) => finishOf(n.material)[0]);
      add(numberField({ label: 'Metalness', value: finishOf(node.material)[1], step: 0.01, range: [0, 1],
        help: '0: plastic, stone, paint; 1: a metal, whose reflections take its colour.',
        onInput: (v) => edit('Metalness', (d) => setFinish(d, id, { metalness: v }), `${id}:metalness`), onCommit: commit }), (n) => finishOf(n.material)[1]);
    }
  }

  /**
   * Drag a modifier's heading onto another modifier to move it there (the
   * upper half: before it, the lower: after it), as the arrow buttons do.
   */
  private installModifierDrag(
    box: HTMLElement, id: string, index: number,
    edit: (label: string, f: (d: SceneDocument) => EditResult, key: string | null) => string | null,
  ): void {
    const heading = box.querySelector<HTMLElement>('.modifier-heading')!;
    heading.draggable = true;
    heading.addEventListener('dragstart', (e) => {
      e.dataTransfer?.setData(MODIFIER_TYPE, String(index));
      if (e.dataTransfer) e.dataTransfer.effectAllowed = 'move';
      box.classList.add('dragging');
    });
    heading.addEventListener('dragend', () => box.classList.remove('dragging'));
    const target = (e: DragEvent) => {
      const r = box.getBoundingClientRect();
      return e.clientY - r.top < r.height / 2 ? index : index + 1;
    };
    box.addEventListener('dragover', (e) => {
      if (!e.dataTransfer?.types.includes(MODIFIER_TYPE)) return;
      e.preventDefault();
      const before = target(e) === index;
      box.classList.toggle('drop-before', before);
      box.classList.toggle('drop-after', !before);
    });
    box.addEventListener('dragleave', () => box.classList.remove('drop-before', 'drop-after'));
    box.addEventListener('drop', (e) => {
      box.classList.remove('drop-before', 'drop-after');
      const from = Number(e.dataTransfer?.getData(MODIFIER_TYPE));
      if (!e.dataTransfer?.types.includes(MODIFIER_TYPE) || !Number.isInteger(from)) return;
      e.preventDefault();
      // Moving down, the slot shifts up by the entry taken out.
      let to = target(e);
      if (to > from) to -= 1;
      if (to !== from) edit('Move modifier', (d) => moveModifier(d, id, from, to - from), null);
    });
  }

  /** The modifier stack: each entry with its parameters, move and remove buttons, then an Add menu. */
  private buildModifiers(
    node: SceneNode,
    edit: (label: string, f: (d: SceneDocument) => EditResult, key: string | null) => string | null,
    commit: () => void,
    add: <T>(field: Field<T>, read: (n: SceneNode) => T) => void,
  ): void {
    const id = node.id;
    this.root.append(h('h3', { class: 'section' }, 'Modifiers'));
    const applied = new Set(typecheckScene(this.store.doc).nodes.get(id)?.modifiers.map((m) => m.index));
    node.modifiers.forEach((m, i) => {
      const mod = getModifier(m.kind);
      const button = (label: string, title: string, run: () => void, disabled = false) => {
        const b = h('button', { class: 'icon-button', title, 'aria-label': title }, label);
        b.disabled = disabled;
        b.addEventListener('click', run);
        return b;
      };
      const box = h('div', { class: `modifier${applied.has(i) ? '' : ' skipped'}`, 'data-modifier': m.kind },
        h('div', { class: 'modifier-heading' },
          h('span', { class: 'modifier-label', title: mod.description }, `${i + 1}. ${mod.label}`),
          button('↑', 'Move up', () => edit('Move modifier', (d) => moveModifier(d, id, i, -1), null), i === 0),
          button('↓', 'Move down', () => edit('Move modifier', (d) => moveModifier(d, id, i, 1), null), i === node.modifiers.length - 1),
          button('✕', `Remove ${mod.label}`, () => edit(`Remove ${mod.label}`, (d) => removeModifier(d, id, i), null))));
      if (!applied.has(i)) box.append(h('p', { class: 'modifier-note' }, 'Skipped: it does not fit the field here (see Diagnostics).'));
      this.installModifierDrag(box, id, i, edit);
      this.root.append(box);
      for (const decl of mod.params) {
        const set = (v: ParamValue) => edit(`Set ${mod.label} ${decl.label}`, (d) => setModifierParam(d, id, i, decl.name, v), `${id}:m${i}:${decl.name}`);
        const field = this.paramField(decl, m.params[decl.name]!, set, commit);
        box.append(field.element);
        this.updaters.push((n) => { const v = n.modifiers[i]?.params[decl.name]; if (v !== undefined) field.update(v as never); });
      }
    });
    const typeLabel = (k: string) => {
      const sig = getModifier(k).signature;
      const from = sig.input.map((t) => (t === 'sdf3' ? '3D' : '2D')).join('/');
      return sig.output === 'same' ? from : `${from} → ${sig.output === 'sdf3' ? '3D' : '2D'}`;
    };
    add(selectField({
      label: 'Add', value: '', structural: true, help: 'Adds a modifier at the end of the stack; it applies after the ones above.',
      options: [{ value: '', label: 'Add a modifier…' }, ...modifierKinds.map((k) => ({ value: k, label: `${getModifier(k).label} (${typeLabel(k)})` }))],
      onChange: (v) => (v ? edit(`Add ${getModifier(v).label}`, (d) => addModifier(d, id, v), null) : null),
    }), () => '');
  }

  private paramField(decl: ParamDecl, value: ParamValue, set: (v: ParamValue) => string | null, commit: () => void): Field<never> {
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
