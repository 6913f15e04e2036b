/**
 * Scene -> AST. One function per node, named after the node; wrappers call
 * their children's functions with the point in the child's parent frame.
 *
 * Two value sources share this lowering: `buffer` reads runtime values from
 * the values storage buffer (the editor: value edits never change the code),
 * `inline` writes them as named constants (export: the module stands alone).
 */
import {
  arrayType, bindingDecl, call, constDecl, construct, declComment, div, fnDecl, float, ident, index, int, let_,
  member, module, mul, param, ret, RequirementSet, sub, types as t, var_, assign,
  type Decl, type Expr, type Module, type Stmt,
} from '../ast/index.ts';
import { getOp, sampleStruct, sampleType, type EmitContext, type ParamDecl } from '../ops/index.ts';
import type { SceneDocument, SceneNode } from '../scene/index.ts';
import { buildLayout, rotationRows, SLOT_COLOR, SLOT_PARAMS, SLOT_ROTATION, SLOT_TRANSFORM, type ValueLayout } from './layout.ts';

export interface Diagnostic {
  readonly nodeId: string | null;
  readonly severity: 'error' | 'warning';
  readonly message: string;
}

export interface CompileOptions {
  /** `buffer` (default): values from the storage buffer; `inline`: named constants. */
  readonly values?: 'buffer' | 'inline';
  /** Where the values buffer is bound (buffer mode). */
  readonly valuesGroup?: number;
  readonly valuesBinding?: number;
}

export interface SceneModule {
  readonly ast: Module;
  readonly layout: ValueLayout;
  readonly diagnostics: readonly Diagnostic[];
  /** Node ids by picking id - 1 (the `id` field of a Sample). */
  readonly pickIds: readonly string[];
  /** Name of the function that evaluates each node. */
  readonly functionNames: ReadonlyMap<string, string>;
}

/** Distance returned where there is nothing (an empty combiner). */
export const FAR = 1e9;

const valuesIdent = ident('values');

function identifierPart(name: string): string {
  const s = name.replace(/[^A-Za-z0-9]+/g, '_').replace(/^_+|_+$/g, '').toLowerCase();
  return s === '' || /^[0-9]/.test(s) ? `node${s}` : s;
}

/** The function name for a node; export mode adds its user-given name for readability. */
function functionName(n: SceneNode, inline: boolean): string {
  return inline ? `${identifierPart(n.name)}_${n.id}` : `${n.kind}_${n.id}`;
}

function constLiteral(decl: ParamDecl | 'vec3' | 'float', v: unknown): Expr {
  const type = typeof decl === 'string' ? decl : decl.type;
  if (type === 'vec3') {
    const a = v as readonly number[];
    return construct(t.vec3f, float(a[0]!), float(a[1]!), float(a[2]!));
  }
  return float(v as number);
}

/** Lowers a validated document to a WGSL-ready AST module. */
export function lowerScene(doc: SceneDocument, options: CompileOptions = {}): SceneModule {
  const inline = options.values === 'inline';
  const layout = buildLayout(doc.root);
  const reqs = new RequirementSet();
  reqs.add(sampleStruct);
  const diagnostics: Diagnostic[] = [];
  const consts: Decl[] = [];
  const fns: Decl[] = [];
  const pickIds = layout.nodes.map((n) => n.id);
  const functionNames = new Map<string, string>();
  let nodeIndex = 0;

  const slot = (base: number, at: number, swizzle: string): Expr => member(index(valuesIdent, base + at), swizzle);

  const lowerNode = (n: SceneNode): string => {
    const nl = layout.nodes[nodeIndex++]!;
    const pickId = nodeIndex;
    const op = getOp(n.kind);
    const name = functionName(n, inline);
    functionNames.set(n.id, name);
    const body: Stmt[] = [];
    const constName = (field: string) => `${n.id}_${field}`;

    // The node frame: p = R^-1 (p_parent - position) / scale. Export mode drops identity parts.
    const { position, rotation, scale } = n.transform;
    let p: Expr = ident('p_parent');
    let scaleExpr: Expr | null;
    if (inline) {
      if (position.some((c) => c !== 0)) {
        consts.push(constDecl(constName('position'), t.vec3f, constLiteral('vec3', position), `${n.name} (${n.kind}, ${n.id})`));
        p = sub(p, ident(constName('position')));
      }
      if (rotation.some((c) => c !== 0)) {
        const rows = rotationRows(rotation);
        consts.push(constDecl(constName('rotation'), t.mat3, construct(t.mat3, ...rows.map((r) => constLiteral('vec3', r))),
          `inverse rotation of ${n.name} (Euler XYZ ${rotation.join(', ')} degrees)`));
        p = mul(ident(constName('rotation')), p);
      }
      scaleExpr = scale !== 1 ? float(scale) : null;
      if (scaleExpr) p = div(p, scaleExpr);
    } else {
      body.push(let_('frame', t.vec4f, index(valuesIdent, nl.base + SLOT_TRANSFORM)));
      body.push(let_('rotation', t.mat3, construct(t.mat3,
        slot(nl.base, SLOT_ROTATION, 'xyz'), slot(nl.base, SLOT_ROTATION + 1, 'xyz'), slot(nl.base, SLOT_ROTATION + 2, 'xyz'))));
      scaleExpr = member(ident('frame'), 'w');
      p = div(mul(ident('rotation'), sub(p, member(ident('frame'), 'xyz'))), scaleExpr);
    }
    body.push(let_('p', t.vec3f, p));

    const paramExpr = (pname: string): Expr => {
      const k = nl.params.indexOf(pname);
      if (k < 0) throw new Error(`${n.kind} has no runtime parameter "${pname}"`);
      return ident(inline ? constName(pname) : pname);
    };
    for (const [k, pname] of nl.params.entries()) {
      const decl = op.params.find((x) => x.name === pname)!;
      if (inline) consts.push(constDecl(constName(pname), decl.type === 'vec3' ? t.vec3f : t.f32, constLiteral(decl, n.params[pname]), null));
      else body.push(let_(pname, decl.type === 'vec3' ? t.vec3f : t.f32, slot(nl.base, SLOT_PARAMS + k, decl.type === 'vec3' ? 'xyz' : 'x')));
    }
    const color: Expr = inline ? ident(constName('color')) : slot(nl.base, SLOT_COLOR, 'xyz');
    if (inline) consts.push(constDecl(constName('color'), t.vec3f, constLiteral('vec3', n.material.color), null));

    const ctx: EmitContext = {
      param: paramExpr,
      option: (oname) => n.params[oname] as string | boolean,
      require: (r) => reqs.add(r),
    };
    const scaled = (d: Expr): Expr => (scaleExpr ? mul(d, scaleExpr) : d);

    if (op.category === 'primitive') {
      const d = op.emit({ ...ctx, p: ident('p') });
      body.push(ret(construct(sampleType, scaled(d), color, int(pickId, true))));
    } else {
      const childNames = n.children.map(lowerNode);
      if (childNames.length < op.signature.minChildren) {
        diagnostics.push({ nodeId: n.id, severity: 'warning', message: `${n.name} (${op.label}) has no children, so it is empty` });
        body.push(ret(construct(sampleType, float(FAR), color, int(0, true))));
      } else {
        const s = ident('s');
        body.push(var_('s', sampleType, call(childNames[0]!, ident('p'))));
        for (const c of childNames.slice(1)) body.push(assign(s, op.combine(ctx, s, call(c, ident('p')))));
        body.push(ret(construct(sampleType, scaled(member(s, 'd')), mul(member(s, 'color'), color), member(s, 'id'))));
      }
    }
    fns.push(fnDecl(name, [param('p_parent', t.vec3f)], sampleType, body, `${op.label} "${inline ? n.name : n.id}"`));
    return name;
  };

  const rootName = lowerNode(doc.root);
  const entry: Decl[] = [
    fnDecl('sceneSample', [param('p', t.vec3f)], sampleType, [ret(call(rootName, ident('p')))],
      'The whole scene at p: distance, colour and the picking id of the nearest primitive.'),
    fnDecl('sceneDistance', [param('p', t.vec3f)], t.f32, [ret(member(call('sceneSample', ident('p')), 'd'))],
      'Signed distance from p to the scene.'),
  ];
  const header: Decl[] = [declComment('Generated by Isoform from an isoform-scene document. Entry points: sceneDistance, sceneSample.')];
  const binding: Decl[] = inline ? [] : [
    bindingDecl('values', 'storage', options.valuesGroup ?? 0, options.valuesBinding ?? 1, arrayType(t.vec4f, null)),
  ];
  const helpers = reqs.ordered().flatMap((r) => r.build());
  // Children are lowered before their parents return, so `fns` is already callee-first.
  const ast = module([...header, ...binding, ...consts, ...helpers, ...fns, ...entry]);
  return { ast, layout, diagnostics, pickIds, functionNames };
}
