/**
 * The inspector: fields for the selected node, generated from its op's
 * parameter declarations. Runtime fields (values) and structural ones
 * (rebuild the shader) look different. Any runtime number may be an
 * expression: typing `=width / 2` makes it one, the field shows the
 * expression with its value, typing a number makes it a number again, and
 * a drag (slider, scrubbing) on it moves the parameter it names
 * (`dragNumbers`). The panel is rebuilt only when the selection or the
 * node's kind changes; otherwise fields update in place so typing and
 * dragging keep focus. Instances and code nodes get their own sections
 * (inspectorSections.ts), the modifier stack its own (inspectorModifiers.ts).
 */
import { getOp, opsInCategory, type ParamDecl, type ParamValue } from '../../ops/index.ts';
import {
  changeKind, dragNumbers, findNode, renameNode, setColor, setExpression, setFinish, setParam, setTransform,
  finishOf, gridBytes, gridCell, nodeParamDecls, type EditResult, type SceneDocument, type SceneNode, type Transform, type Vec3,
} from '../../scene/index.ts';
import { h } from '../dom.ts';
import { colorField, numberField, selectField, textAreaField, textField, vec3Field, type Field } from './fields.ts';
import { buildModifiers } from './inspectorModifiers.ts';
import { pointsField } from './pointsField.ts';
import { codeSection, instanceSection, type SectionHost } from './inspectorSections.ts';
import type { Store } from '../pipeline/store.ts';

type Updater = (node: SceneNode) => void;
export type Edit = (label: string, f: (d: SceneDocument) => EditResult, key: string | null) => string | null;
export type AddField = <T>(field: Field<T>, read: (n: SceneNode) => T, extra?: (n: SceneNode) => void) => void;

const exprAt = (n: SceneNode, key: string): string | null => n.exprs?.[key] ?? null;
const exprsAt = (n: SceneNode, key: string): (string | null)[] => [0, 1, 2].map((i) => exprAt(n, `${key}[${i}]`));

/** What the inspector asks of the editor beyond the store: open a code node's source. */
export interface InspectorHost {
  readonly editSource: (id: string) => void;
}

export class Inspector {
  private renderedFor: string | null = null;
  private updaters: Updater[] = [];

  constructor(private readonly root: HTMLElement, private readonly store: Store, private readonly host: InspectorHost = { editSource: () => {} }) {
    store.subscribe((e) => {
      if (e === 'document' || e === 'selection' || e === 'focus') this.refresh();
    });
    this.refresh();
  }

  private refresh(): void {
    const id = this.store.selection;
    const node = id ? findNode(this.store.doc.root, id) : null;
    // Adding, removing or reordering modifiers (or a code node's inputs) changes the panel's layout, so it rebuilds too.
    const key = node ? `${this.store.focus}:${node.id}:${node.kind}:${node.modifiers.map((m) => m.kind).join(',')}:${node.kind === 'code' || node.kind === 'instance' ? Object.keys(node.params).join(',') : ''}` : '';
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
    const edit: Edit = (label, f, key) => store.apply(`${label} (${findNode(store.doc.root, id)?.name ?? node.name})`, f, key);
    const commit = () => store.commit();
    const add: AddField = (field, read, extra) => {
      this.root.append(field.element);
      this.updaters.push((n) => { field.update(read(n)); extra?.(n); });
    };
    const expression = (key: string) => (text: string) => edit('Set expression', (d) => setExpression(d, id, key, text), `${id}:expr:${key}`);
    const drag = (key: string) => (v: number) => edit('Drag', (d) => dragNumbers(d, id, { [key]: v }), `${id}:drag:${key}`);

    this.root.append(h('div', { class: 'node-heading' }, h('span', { class: `badge ${op.category}` }, op.label), h('code', {}, node.id)));
    add(textField({ label: 'Name', value: node.name, onChange: (v) => edit('Rename', (d) => renameNode(d, id, v), null) }), (n) => n.name);
    if (node.kind !== 'code' && !node.grid && op.category !== 'instance') {
      add(selectField({
        label: 'Kind', value: node.kind, structural: true,
        help: 'Changing the kind rebuilds the shader.',
        options: opsInCategory(op.category).filter((o) => o.kind !== 'code' && !(o.category === 'primitive' && o.fromFile)).map((o) => ({ value: o.kind, label: o.label })),
        onChange: (v) => edit('Change kind', (d) => changeKind(d, id, v), null),
      }), (n) => n.kind);
    }

    const host: SectionHost = { root: this.root, store, edit, commit, add, updaters: this.updaters, numberFieldFor: (...a) => this.paramField(...a), editSource: this.host.editSource };
    if (op.category === 'instance') instanceSection(node, host);
    else if (node.kind === 'code') codeSection(node, host);
    else if (node.grid) {
      // An imported mesh: what it came from and how it is held (docs/import.md); its shape is its grid.
      const g = node.grid;
      const cell = gridCell(g)[0];
      this.root.append(h('h3', { class: 'section' }, 'Imported mesh'), h('dl', { class: 'mesh-facts', 'aria-label': 'Imported mesh' },
        h('dt', {}, 'File'), h('dd', {}, g.file ?? 'unnamed'),
        h('dt', {}, 'Triangles'), h('dd', {}, `${g.triangles.toLocaleString('en')}, ${g.closed ? 'closed' : 'not closed'}${g.shell ? `; a shell ${g.shell.toPrecision(3)} thick (it has no inside)` : ''}`),
        h('dt', {}, 'Grid'), h('dd', {}, `${g.size.join(' × ')} samples of ${cell.toPrecision(3)}, ${(gridBytes(g) / 2 ** 20).toFixed(1)} MB on the GPU, ${(g.data.length / 1024).toFixed(0)} KB in the file`),
        h('dt', {}, 'Box'), h('dd', {}, `[${g.min.map((v) => Number(v.toPrecision(4))).join(', ')}] to [${g.max.map((v) => Number(v.toPrecision(4))).join(', ')}]`)));
    } else {
      const decls = nodeParamDecls(node);
      if (decls.length > 0) this.root.append(h('h3', { class: 'section' }, 'Parameters'));
      for (const decl of decls) {
        const set = (v: ParamValue) => edit(`Set ${decl.label}`, (d) => setParam(d, id, decl.name, v), `${id}:${decl.name}`);
        const field = this.paramField(decl, node.params[decl.name]!, set, commit, node, `params.${decl.name}`, expression, drag);
        add(field, (n) => n.params[decl.name] as never, (n) => this.showExprs(field, n, decl, `params.${decl.name}`, n.params[decl.name]));
      }
    }

    buildModifiers(node, this.store.doc, { root: this.root, edit, commit, updaters: this.updaters, paramField: (...a) => this.paramField(...a), showExprs: (...a) => this.showExprs(...a) });

    this.root.append(h('h3', { class: 'section' }, 'Transform'));
    const tf = <V>(label: string, changes: (v: V) => Partial<Transform>, key: string) =>
      (v: V) => edit(label, (d) => setTransform(d, id, changes(v)), `${id}:${key}`);
    const vecExpr = (key: string) => (i: number, text: string) => expression(`${key}[${i}]`)(text);
    const position = vec3Field({ label: 'Position', value: node.transform.position, step: 0.01, exprs: exprsAt(node, 'transform.position'), onExpression: vecExpr('transform.position'),
      onInput: tf('Move', (v: Vec3) => ({ position: v }), 'position'), onCommit: commit });
    add(position, (n) => n.transform.position, (n) => position.update(n.transform.position, exprsAt(n, 'transform.position')));
    const rotation = vec3Field({ label: 'Rotation', value: node.transform.rotation, step: 1, help: 'Degrees about X, then Y, then Z.', exprs: exprsAt(node, 'transform.rotation'),
      onExpression: vecExpr('transform.rotation'), onInput: tf('Rotate', (v: Vec3) => ({ rotation: v }), 'rotation'), onCommit: commit });
    add(rotation, (n) => n.transform.rotation, (n) => rotation.update(n.transform.rotation, exprsAt(n, 'transform.rotation')));
    const scale = numberField({ label: 'Scale', value: node.transform.scale, step: 0.01, range: [0.1, 4], expr: exprAt(node, 'transform.scale'),
      onExpression: expression('transform.scale'), onDrag: drag('transform.scale'), onInput: tf('Scale', (v: number) => ({ scale: v }), 'scale'), onCommit: commit });
    add(scale, (n) => n.transform.scale, (n) => scale.update(n.transform.scale, exprAt(n, 'transform.scale')));

    this.root.append(h('h3', { class: 'section' }, 'Material'));
    const tint = op.category === 'combiner' || op.category === 'instance';
    add(colorField({
      label: tint ? 'Tint' : 'Colour', value: node.material.color,
      onInput: (v) => edit('Colour', (d) => setColor(d, id, v), `${id}:color`), onCommit: commit,
    }), (n) => n.material.color);
    const colorNote = h('p', { class: 'expr-value field-note', hidden: true });
    this.root.append(colorNote);
    const showColorExprs = (n: SceneNode) => {
      const parts = exprsAt(n, 'material.color').map((e, i) => (e === null ? '' : `${'RGB'[i]} = ${e}`)).filter(Boolean);
      colorNote.hidden = parts.length === 0;
      colorNote.textContent = parts.length ? `${parts.join(' · ')} (picking a colour replaces them)` : '';
    };
    showColorExprs(node);
    this.updaters.push(showColorExprs);
    if (!tint) {
      for (const [key, label, index, help] of [
        ['roughness', 'Roughness', 0, '0: a mirror-like polish, 1: chalk. Smooth blends mix it with their neighbours.'],
        ['metalness', 'Metalness', 1, '0: plastic, stone, paint; 1: a metal, whose reflections take its colour.'],
      ] as const) {
        const field = numberField({ label, value: finishOf(node.material)[index], step: 0.01, range: [0, 1], help, expr: exprAt(node, `material.${key}`),
          onExpression: expression(`material.${key}`), onDrag: drag(`material.${key}`),
          onInput: (v) => edit(label, (d) => setFinish(d, id, { [key]: v }), `${id}:${key}`), onCommit: commit });
        add(field, (n) => finishOf(n.material)[index], (n) => field.update(finishOf(n.material)[index], exprAt(n, `material.${key}`)));
      }
    }
  }

  /** Brings a parameter field's expression (or expressions) up to date. */
  private showExprs(field: Field<never>, n: SceneNode, decl: ParamDecl, key: string, value: unknown): void {
    const f = field as unknown as { update(v: unknown, e?: unknown): void };
    if (decl.type === 'float') f.update(value, exprAt(n, key));
    else if (decl.type === 'vec3') f.update(value, exprsAt(n, key));
  }

  /**
   * A field for one parameter. `key` is its path in the owner's exprs (for
   * a modifier's, the path with the modifier: `modifiers[0].params.k`);
   * `expression` and `drag` make the edits for a key.
   */
  paramField(
    decl: ParamDecl, value: ParamValue, set: (v: ParamValue) => string | null, commit: () => void,
    node?: SceneNode, key?: string, expression?: (key: string) => (text: string) => string | null, drag?: (key: string) => (v: number) => string | null,
    exprs?: Readonly<Record<string, string>>,
  ): Field<never> {
    const own = exprs ?? node?.exprs;
    const local = key?.replace(/^modifiers\[\d+\]\./, '');
    switch (decl.type) {
      case 'float':
        return numberField({
          label: decl.label, value: value as number, step: decl.step, range: decl.range, help: decl.help, onInput: set, onCommit: commit,
          ...(key && expression ? { expr: own?.[local!] ?? null, onExpression: expression(key) } : {}),
          ...(key && drag ? { onDrag: drag(key) } : {}),
        }) as unknown as Field<never>;
      case 'vec3':
        return vec3Field({
          label: decl.label, value: value as number[], help: decl.help, onInput: set, onCommit: commit,
          ...(key && expression ? { exprs: [0, 1, 2].map((i) => own?.[`${local}[${i}]`] ?? null), onExpression: (i: number, text: string) => expression(`${key}[${i}]`)(text) } : {}),
        }) as unknown as Field<never>;
      case 'enum':
        return selectField({ label: decl.label, value: value as string, options: decl.options, structural: decl.structural, help: decl.help, onChange: set }) as Field<never>;
      case 'string':
        return textAreaField({
          label: decl.label, value: value as string, help: decl.help, multiline: decl.multiline, maxLength: decl.maxLength, onInput: set, onCommit: commit,
        }) as unknown as Field<never>;
      case 'points':
        return pointsField({
          label: decl.label, value: value as readonly (readonly [number, number, number])[], help: decl.help, minPoints: decl.minPoints, maxPoints: decl.maxPoints,
          onInput: set, onCommit: commit,
        }) as unknown as Field<never>;
      case 'bool':
        return selectField({
          label: decl.label, value: String(value), help: decl.help, structural: decl.structural,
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
