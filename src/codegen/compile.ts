/**
 * Scene -> AST. One function per node, named after the node; wrappers call
 * their children's functions with the point in the child's parent frame.
 *
 * Two value sources share this lowering: `buffer` reads runtime values from
 * the values storage buffer (the editor: value edits never change the code),
 * `inline` writes them as named constants (export: the module stands alone).
 */
import {
  arrayType, bindingDecl, call, constDecl, construct, declComment, div, fnDecl, float, ident, if_, index, int, intrinsic, let_,
  lt, member, module, mul, neg, param, parseFunctions, ret, RequirementSet, sub, types as t, var_, vec3, assign,
  type Decl, type Expr, type Module, type Stmt,
} from '../ast/index.ts';
import { getModifier, getOp, sampleStruct, sampleType, type EmitContext, type FieldType, type ParamDecl } from '../ops/index.ts';
import { DEFAULT_METALNESS, DEFAULT_ROUGHNESS, finishOf, shownScene, typecheckScene, walk, type Diagnostic, type SceneDocument, type SceneNode } from '../scene/index.ts';

export type { Diagnostic };
import {
  buildLayout, rotationRows, SLOT_BOUNDS, SLOT_COLOR, SLOT_FINISH, SLOT_PARAMS, SLOT_ROTATION, SLOT_TRANSFORM, type ValueLayout,
} from './layout.ts';

export interface CompileOptions {
  /** `buffer` (default): values from the storage buffer; `inline`: named constants. */
  readonly values?: 'buffer' | 'inline';
  /**
   * Bounding-sphere culling in combiners that allow it (buffer mode only).
   * Off by default: on SwiftShader, which runs every branch its SIMD lanes
   * reach, the tests make frames 2-3 times slower; real GPUs are untested.
   */
  readonly cull?: boolean;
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

/**
 * A constant as it reads best: eight significant digits (beyond f32's seven)
 * and no negative zero, so 0.49999999999999994 prints as 0.5.
 */
const tidy = (x: number): Expr => float(Number(x.toPrecision(8)) + 0);

function constLiteral(decl: ParamDecl | 'vec3' | 'float', v: unknown): Expr {
  const type = typeof decl === 'string' ? decl : decl.type;
  if (type === 'vec3') {
    const a = v as readonly number[];
    return construct(t.vec3f, tidy(a[0]!), tidy(a[1]!), tidy(a[2]!));
  }
  return tidy(v as number);
}

/** Lowers a validated document to a WGSL-ready AST module. */
export function lowerScene(input: SceneDocument, options: CompileOptions = {}): SceneModule {
  // Hidden nodes are not drawn, picked or exported: codegen never sees them.
  const doc = shownScene(input);
  const inline = options.values === 'inline';
  const typing = typecheckScene(doc);
  const layout = buildLayout(doc.root, { typing, bounds: !inline && !!options.cull });
  const reqs = new RequirementSet();
  reqs.add(sampleStruct);
  const diagnostics: Diagnostic[] = [...typing.diagnostics];
  const fns: Decl[] = [];
  const pickIds = layout.nodes.map((n) => n.id);
  const functionNames = new Map<string, string>();
  const layoutById = new Map(layout.nodes.map((nl, i) => [nl.id, { nl, pickId: i + 1 }]));

  const slot = (base: number, at: number, swizzle: string): Expr => member(index(valuesIdent, base + at), swizzle);
  const vecOf = (t2: FieldType) => (t2 === 'sdf3' ? t.vec3f : t.vec2f);

  // Inlined values, grouped by node under a comment naming it, in layout order.
  const constsByNode = new Map<string, Decl[]>();

  const lowerNode = (n: SceneNode): string => {
    const { nl, pickId } = layoutById.get(n.id)!;
    const own: Decl[] = [];
    constsByNode.set(n.id, own);
    const consts = { push: (d: Decl) => own.push(d) };
    const ty = typing.nodes.get(n.id)!;
    const op = getOp(n.kind);
    const name = functionName(n, inline);
    functionNames.set(n.id, name);
    const constName = (field: string) => `${n.id}_${field.replace('.', '_')}`;

    /** `let` statements binding runtime parameters (keys from the layout) to locals named `local`. */
    const paramLets = (keys: readonly string[], decls: readonly ParamDecl[], local: (key: string) => string): Stmt[] =>
      keys.map((key) => {
        const k = nl.params.indexOf(key);
        const decl = decls.find((x) => x.name === key.replace(/^m\d+\./, ''))!;
        const type = decl.type === 'vec3' ? t.vec3f : t.f32;
        if (inline) {
          const value = /^m\d+\./.test(key) ? n.modifiers[Number(key.slice(1, key.indexOf('.')))]!.params[decl.name] : n.params[key];
          consts.push(constDecl(constName(key), type, constLiteral(decl, value), null));
          return let_(local(key), type, ident(constName(key)));
        }
        return let_(local(key), type, slot(nl.base, SLOT_PARAMS + k, decl.type === 'vec3' ? 'xyz' : 'x'));
      });

    // --- the node's own field, at local point `p` (of the core type)
    const core: Stmt[] = [];
    const ownKeys = nl.params.filter((k) => !/^m\d+\./.test(k));
    core.push(...paramLets(ownKeys, op.params, (k) => k));
    const color: Expr = inline ? ident(constName('color')) : slot(nl.base, SLOT_COLOR, 'xyz');
    if (inline) consts.push(constDecl(constName('color'), t.vec3f, constLiteral('vec3', n.material.color), null));
    // The finish (roughness, metalness): a named constant only where it is not the default, to keep exports short.
    const [roughness, metalness] = finishOf(n.material);
    const finishLiteral = construct(t.vec2f, tidy(roughness), tidy(metalness));
    const plainFinish = roughness === DEFAULT_ROUGHNESS && metalness === DEFAULT_METALNESS;
    if (inline && !plainFinish && op.category !== 'combiner') consts.push(constDecl(constName('finish'), t.vec2f, finishLiteral, 'roughness, metalness'));
    const finish: Expr = !inline ? slot(nl.base, SLOT_FINISH, 'xy') : plainFinish ? finishLiteral : ident(constName('finish'));
    const ctx: EmitContext = {
      param: (pname) => {
        if (!nl.params.includes(pname)) throw new Error(`${n.kind} has no runtime parameter "${pname}"`);
        return ident(pname);
      },
      option: (oname) => n.params[oname] as string | boolean | number,
      require: (r) => reqs.add(r),
    };
    let coreResult: Expr;
    if (op.category !== 'combiner') {
      coreResult = construct(sampleType, op.emit({ ...ctx, p: ident('p') }), color, int(pickId, true), finish);
    } else {
      const childNames = ty.children.map(lowerNode);
      // Children that do not fit still get functions (their ids stay pickable), but are not called.
      for (const c of n.children) if (!ty.children.includes(c)) lowerNode(c);
      if (childNames.length === 0) {
        coreResult = construct(sampleType, float(FAR), color, int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS)));
      } else {
        const s = ident('s');
        const used = op.signature.minChildren > childNames.length ? childNames.slice(0, 1) : childNames;
        core.push(var_('s', sampleType, call(used[0]!, ident('p'))));
        used.slice(1).forEach((c, k) => {
          const step = assign(s, op.combine(ctx, s, call(c, ident('p'))));
          const beyond = inline || !options.cull ? null : op.cullBeyond?.(ctx, s) ?? null;
          if (!beyond) { core.push(step); return; }
          // Skip a child whose bounding sphere (in this frame) is beyond what could change the result.
          const child = layoutById.get(ty.children[k + 1]!.id)!.nl;
          const sphere = index(valuesIdent, child.base + SLOT_BOUNDS);
          const centre = member(sphere, ty.core === 'sdf3' ? 'xyz' : 'xy');
          const gap = sub(intrinsic('length', sub(ident('p'), centre)), member(sphere, 'w'));
          core.push(if_(lt(gap, beyond), [step]));
        });
        coreResult = construct(sampleType, member(s, 'd'), mul(member(s, 'color'), color), member(s, 'id'), member(s, 'finish'));
      }
    }

    // --- the frame: p = R^-1 (p_parent - position) / scale, in the output dimension
    const frame: Stmt[] = [];
    const three = ty.output === 'sdf3';
    const { position, rotation, scale } = n.transform;
    let p: Expr = ident('p_parent');
    let scaleExpr: Expr | null;
    if (inline) {
      if (three ? position.some((c) => c !== 0) : position[0] !== 0 || position[1] !== 0) {
        const pos = three ? constLiteral('vec3', position) : construct(t.vec2f, float(position[0]), float(position[1]));
        consts.push(constDecl(constName('position'), three ? t.vec3f : t.vec2f, pos, null));
        p = sub(p, ident(constName('position')));
      }
      if (three && rotation.some((c) => c !== 0)) {
        const rows = rotationRows(rotation);
        consts.push(constDecl(constName('rotation'), t.mat3, construct(t.mat3, ...rows.map((r) => constLiteral('vec3', r))),
          `inverse rotation (Euler XYZ ${rotation.join(', ')} degrees)`));
        p = intrinsic('mulMatVec', ident(constName('rotation')), p);
      } else if (!three && rotation[2] !== 0) {
        const a = (rotation[2] * Math.PI) / 180;
        consts.push(constDecl(constName('rotation'), t.mat2, construct(t.mat2,
          tidy(Math.cos(a)), tidy(-Math.sin(a)), tidy(Math.sin(a)), tidy(Math.cos(a))),
        `inverse rotation (${rotation[2]} degrees about Z)`));
        p = intrinsic('mulMatVec', ident(constName('rotation')), p);
      }
      scaleExpr = scale !== 1 ? float(scale) : null;
      if (scaleExpr) p = div(p, scaleExpr);
    } else {
      frame.push(let_('frame', t.vec4f, index(valuesIdent, nl.base + SLOT_TRANSFORM)));
      scaleExpr = member(ident('frame'), 'w');
      if (three) {
        frame.push(let_('rotation', t.mat3, construct(t.mat3,
          slot(nl.base, SLOT_ROTATION, 'xyz'), slot(nl.base, SLOT_ROTATION + 1, 'xyz'), slot(nl.base, SLOT_ROTATION + 2, 'xyz'))));
        p = div(intrinsic('mulMatVec', ident('rotation'), sub(p, member(ident('frame'), 'xyz'))), scaleExpr);
      } else {
        // cos and sin of the Z angle; the inverse rotation has columns (c, -s) and (s, c).
        frame.push(let_('cs', t.vec2f, construct(t.vec2f, slot(nl.base, SLOT_ROTATION, 'w'), slot(nl.base, SLOT_ROTATION + 1, 'w'))));
        const cs = ident('cs');
        const rot2 = construct(t.mat2, member(cs, 'x'), neg(member(cs, 'y')), member(cs, 'y'), member(cs, 'x'));
        p = div(intrinsic('mulMatVec', rot2, sub(p, member(ident('frame'), 'xy'))), scaleExpr);
      }
    }
    frame.push(let_('p', vecOf(ty.output), p));
    const scaledSample = (sample: Expr): Stmt[] => (scaleExpr
      ? [let_('r', sampleType, sample),
        ret(construct(sampleType, mul(member(ident('r'), 'd'), scaleExpr), member(ident('r'), 'color'), member(ident('r'), 'id'), member(ident('r'), 'finish')))]
      : [ret(sample)]);
    const doc = `${op.label} "${inline ? n.name : n.id}"`;

    if (ty.modifiers.length === 0) {
      const body = [...frame, ...core];
      if (coreResult.kind === 'construct' && scaleExpr) {
        // Scale the distance in place: Sample(d * scale, colour, id, finish).
        const [d, ...rest] = coreResult.args;
        body.push(ret(construct(sampleType, mul(d!, scaleExpr), ...rest)));
      } else body.push(...scaledSample(coreResult));
      fns.push(fnDecl(name, [param('p_parent', vecOf(ty.output))], sampleType, body, doc));
      return name;
    }

    const shapeName = `${name}_shape`;
    fns.push(fnDecl(shapeName, [param('p', vecOf(ty.core))], sampleType, [...core, ret(coreResult)], `${doc}: its own field`));
    let inner = shapeName;
    for (const m of ty.modifiers) {
      const entry = n.modifiers[m.index]!;
      const mod = getModifier(entry.kind);
      const keys = nl.params.filter((k) => k.startsWith(`m${m.index}.`));
      const lets = paramLets(keys, mod.params, (k) => k.slice(k.indexOf('.') + 1));
      const source = mod.emit({
        dim: m.input === 'sdf3' ? 3 : 2,
        inner,
        option: (o) => entry.params[o] as string | boolean | number,
        require: (r) => reqs.add(r),
      });
      const fnName = `${name}_m${m.index}`;
      const vec = m.output === 'sdf3' ? 'vec3f' : 'vec2f';
      const parsed = parseFunctions(`fn ${fnName}(p: ${vec}) -> Sample {\n${source}\n}`, ['Sample'])[0]!;
      if (parsed.kind !== 'fn') throw new Error(`modifier ${mod.kind} did not produce a function`);
      fns.push(fnDecl(fnName, [...parsed.params], sampleType, [...lets, ...parsed.body], `${mod.label} on ${doc}`));
      inner = fnName;
    }
    fns.push(fnDecl(name, [param('p_parent', vecOf(ty.output))], sampleType,
      [...frame, ...scaledSample(call(inner, ident('p')))], doc));
    return name;
  };

  const rootName = lowerNode(doc.root);
  const rootTyping = typing.nodes.get(doc.root.id)!;
  const rootCall = rootTyping.included ? call(rootName, ident('p')) : construct(sampleType, float(FAR), vec3(float(0)), int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS)));
  const entry: Decl[] = [
    fnDecl('sceneSample', [param('p', t.vec3f)], sampleType, [ret(rootCall)],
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
  const consts: Decl[] = [];
  const byId = new Map<string, SceneNode>();
  walk(doc.root, (n) => { byId.set(n.id, n); });
  for (const nl of layout.nodes) {
    const group = constsByNode.get(nl.id);
    if (!group?.length) continue;
    const n = byId.get(nl.id)!;
    const [first, ...rest] = group as [Decl & { kind: 'const' }, ...Decl[]];
    consts.push(constDecl(first.name, first.type, first.value, `${n.name} (${getOp(n.kind).label}, ${n.id})`), ...rest);
  }
  const ast = module([...header, ...binding, ...consts, ...helpers, ...fns, ...entry]);
  return { ast, layout, diagnostics, pickIds, functionNames };
}
