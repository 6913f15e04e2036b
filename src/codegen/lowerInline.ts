/**
 * The export module: values written as named constants, one pair of
 * functions per node named after it, so the code reads and edits by hand:
 * `<name>_d` gives the distance alone (what sceneDistance and so marching
 * use), `<name>` the full sample (colour, pick id, finish). Children fold in
 * the live module's order (plan.ts: groups of one signature, members in
 * document order; smooth blends keep document order), so an export draws
 * what the editor draws.
 *
 * Parameters (version 6) print as constants named after them, and every
 * number an expression gives as that expression over them. A component
 * prints once, as the functions of its definition, each taking the
 * component's parameters as arguments; each instance calls its root
 * function with its own values.
 */
import {
  call, construct, declComment, div, float, fnDecl, ident, int, intrinsic, let_, member, module, mul, param,
  parseFunctions, ret, RequirementSet, sub, tableDecl, types as t, var_, assign,
  type Decl, type Expr, type Module, type Stmt, type Type,
} from '../ast/index.ts';
import {
  dataBlockOf, extentOf, getModifier, getOp, sampleStruct, sampleType, wgslHelper, type EmitContext, type FieldType, type ParamDecl, type PrimitiveOp,
} from '../ops/index.ts';
import {
  componentsOf, DEFAULT_METALNESS, DEFAULT_ROUGHNESS, dependencyOrder, finishOf, parametersIn, parametersOf, walk,
  type Component, type SceneDocument, type SceneNode,
} from '../scene/index.ts';
import { atlasLayout, meshValues } from './atlas.ts';
import { distanceForm, INNER, renameCalls } from './distanceForm.ts';
import { expressionTextAst, tidy } from './expressions.ts';
import { NodeValues, type ValueScope } from './inlineValues.ts';
import { FAR, paramLocal } from './lowerLive.ts';
import type { Bounds } from './pack.ts';
import { codeProgramOf, DATA_AT, shaderParamDecls, type Shapes } from './plan.ts';
import { NodeNames } from './names.ts';

const DEG = Math.PI / 180;

/**
 * Rows of the rotation matrix for Euler angles in degrees, order XYZ, the same
 * matrix three.js builds (R = Rx * Ry * Rz). The rows of R are the columns of
 * its inverse, which is what the shader needs to bring points into the frame.
 */
export function rotationRows(rotation: readonly [number, number, number]): [number[], number[], number[]] {
  const [x, y, z] = rotation;
  const a = Math.cos(x * DEG), b = Math.sin(x * DEG);
  const c = Math.cos(y * DEG), d = Math.sin(y * DEG);
  const e = Math.cos(z * DEG), f = Math.sin(z * DEG);
  const ae = a * e, af = a * f, be = b * e, bf = b * f;
  // cos(90 degrees) is 6e-17 in doubles: write it as the 0 it means.
  const zero = (v: number) => (Math.abs(v) < 1e-12 ? 0 : v);
  return [
    [zero(c * e), zero(-c * f), zero(d)],
    [zero(af + be * d), zero(ae - bf * d), zero(-b * c)],
    [zero(bf - ae * d), zero(be + af * d), zero(a * c)],
  ];
}

/** The same inverse rotation computed in the shader, where the angles are expressions. */
const inverseRotationXYZ = wgslHelper('The inverse of the rotation by Euler angles in degrees (XYZ, as three.js builds it).', `
fn isoInverseRotationXYZ(degrees: vec3f) -> mat3x3f {
  let r: vec3f = degrees * 0.017453292519943295;
  let a: f32 = cos(r.x);
  let b: f32 = sin(r.x);
  let c: f32 = cos(r.y);
  let d: f32 = sin(r.y);
  let e: f32 = cos(r.z);
  let f: f32 = sin(r.z);
  return mat3x3f(vec3f(c * e, -c * f, d), vec3f(a * f + b * e * d, a * e - b * f * d, -b * c), vec3f(b * f - a * e * d, b * e + a * f * d, a * c));
}`);
const inverseRotationZ = wgslHelper('The inverse of a turn about Z by an angle in degrees.', `
fn isoInverseRotationZ(degrees: f32) -> mat2x2f {
  let a: f32 = degrees * 0.017453292519943295;
  return mat2x2f(cos(a), -sin(a), sin(a), cos(a));
}`);

export interface InlineModule {
  readonly ast: Module;
  readonly functionNames: ReadonlyMap<string, string>;
}

/** What the drawn (expanded) document knows that the export needs: boxes and pick ids, by node id. */
export interface DrawnFacts {
  readonly bounds: Bounds;
  readonly nodes: ReadonlyMap<string, SceneNode>;
  readonly pickIds: ReadonlyMap<string, number>;
}

/**
 * Lowers a visible document (`visibleScene`: hidden nodes gone, instances
 * kept), typed by `shapes`, to the export module.
 */
export function lowerInline(doc: SceneDocument, shapes: Shapes, drawn: DrawnFacts): InlineModule {
  const reqs = new RequirementSet();
  // Every text's words, one table for the module (the live module's values buffer holds them there).
  const textWords: number[] = [];
  const tableAt = new Map<Float32Array, number>();
  const tableWord = (block: Float32Array): number => {
    let at = tableAt.get(block);
    if (at === undefined) {
      while (textWords.length % 4 !== 0) textWords.push(0);
      at = textWords.length / 4;
      for (const x of block) textWords.push(x);
      tableAt.set(block, at);
    }
    return at;
  };
  reqs.add(sampleStruct);
  const fns: Decl[] = [];
  const functionNames = new Map<string, string>();
  const valuesByNode = new Map<string, NodeValues>();
  const vecOf = (f: FieldType) => (f === 'sdf3' ? t.vec3f : t.vec2f);
  const names = new NodeNames();

  // The document's parameters: constants named after them, in dependency order (GLSL reads top down).
  const parameterDecls: Decl[] = [];
  const globalScope: ValueScope = { kind: 'global', parameter: (name) => ident(names.parameter('', name)), params: [], args: [] };
  const table = parametersOf(doc);
  const dependsOn = (n: string) => (table[n]!.expr === undefined ? [] : parametersIn(table[n]!.expr!).filter((d) => d in table));
  for (const name of dependencyOrder(Object.keys(table), dependsOn)) {
    const p = table[name]!;
    const value = p.expr === undefined ? tidy(p.value) : expressionTextAst(p.expr, globalScope.parameter);
    parameterDecls.push({ kind: 'const', name: names.parameter('', name), type: t.f32, value, doc: null });
  }

  const components = new Map<string, { name: string; scope: ValueScope; component: Component }>();
  const lowerComponent = (c: Component): { name: string; component: Component } => {
    const known = components.get(c.id);
    if (known) return known;
    const order = Object.keys(c.parameters);
    const scope: ValueScope = {
      kind: 'component',
      parameter: (name) => ident(names.parameter(c.id, name)),
      params: order.map((name) => ({ name: names.parameter(c.id, name), type: t.f32 })),
      args: order.map((name) => ident(names.parameter(c.id, name))),
    };
    const entry = { name: '', scope, component: c };
    components.set(c.id, entry);
    entry.name = lowerNode(c.root, scope, c.name);
    return entry;
  };

  const lowerNode = (n: SceneNode, scope: ValueScope, hint?: string): string => {
    const values = new NodeValues(n, names, scope);
    valuesByNode.set(n.id, values);
    const ty = shapes.typeOf(n);
    const op = getOp(n.kind);
    const name = names.of(n, hint);
    const fnParams = (vec: Type, first = 'p_parent') => [param(first, vec), ...scope.params.map((p) => param(p.name, p.type))];
    const args = scope.args;
    const local = (name: string) => paramLocal({ op }, name);

    /** `let` statements binding parameters to their named values. */
    const paramLets = (decls: readonly ParamDecl[], params: Readonly<Record<string, unknown>>, exprs: SceneNode['exprs'], prefix: string, own: boolean): Stmt[] =>
      decls.filter((d) => !d.structural).map((d) => {
        const type = d.type === 'vec3' ? 'vec3' : 'float';
        const v = values.param(`${prefix}${d.name}`, exprs, `params.${d.name}`, type, params[d.name]);
        return let_(own ? local(d.name) : d.name, type === 'vec3' ? t.vec3f : t.f32, v);
      });

    const ctx: EmitContext = {
      param: (pname) => ident(local(pname)),
      option: (oname) => n.params[oname] as string | boolean | number,
      require: (r) => reqs.add(r),
    };
    const lets = op.category === 'instance' ? [] : paramLets(shaderParamDecls(n), n.params, n.exprs, '', true);
    const dataBlock = dataBlockOf(op);
    if (dataBlock) {
      // A text: its words go into the module's table, once per distinct block; its field reads from where they start.
      lets.push(let_(local('dataAt'), t.f32, tidy(tableWord(dataBlock(n.params)))));
    }
    if (n.grid) {
      // An imported mesh: its grid's box and place in the atlas, as constants (codegen/atlas.ts).
      const derived = meshValues(n.grid, atlasLayout(doc));
      for (const [key, v] of Object.entries(derived)) {
        lets.push(let_(local(key), typeof v === 'number' ? t.f32 : t.vec3f, typeof v === 'number' ? tidy(v) : construct(t.vec3f, ...v.map(tidy))));
      }
    }
    const colorKeys = [0, 1, 2].map((i) => `material.color[${i}]`);
    const color = values.named('color', t.vec3f, construct(t.vec3f, ...values.vector(n.exprs, 'material.color', n.material.color)), values.hasExpr(n.exprs, ...colorKeys));
    // The finish (roughness, metalness): a named value only where it is not the default, to keep exports short.
    const [roughness, metalness] = finishOf(n.material);
    const finishExprs = values.hasExpr(n.exprs, 'material.roughness', 'material.metalness');
    const finishLiteral = construct(t.vec2f, values.number(n.exprs, 'material.roughness', roughness), values.number(n.exprs, 'material.metalness', metalness));
    const plainFinish = roughness === DEFAULT_ROUGHNESS && metalness === DEFAULT_METALNESS && !finishExprs;
    const finish: Expr = plainFinish || op.category === 'combiner' ? construct(t.vec2f, tidy(roughness), tidy(metalness))
      : values.named('finish', t.vec2f, finishLiteral, finishExprs, 'roughness, metalness');
    const pickId = int(drawn.pickIds.get(n.id) ?? 0, true);

    // --- the node's own field at `p` (core type), on distances and on samples
    let coreD: Stmt[];
    let coreS: Stmt[];
    if (op.category === 'instance') {
      const c = componentsOf(doc).find((x) => x.id === n.component)!;
      const { name: fn } = lowerComponent(c);
      const instanceArgs = instanceArguments(c, n, values, scope);
      coreD = [ret(call(`${fn}_d`, ident('p'), ...instanceArgs))];
      const s = ident('s');
      coreS = [let_('s', sampleType, call(fn, ident('p'), ...instanceArgs)),
        ret(construct(sampleType, member(s, 'd'), mul(member(s, 'color'), color), pickId, member(s, 'finish')))];
    } else if (op.category !== 'combiner') {
      const program = codeProgramOf(n);
      const d = (op as PrimitiveOp).emit({ ...ctx, p: ident('p'), ...(program ? { code: program } : {}) });
      coreD = [ret(d)];
      coreS = [ret(construct(sampleType, d, color, pickId, finish))];
    } else {
      // Children in the live module's order; those that do not fit still get functions, uncalled.
      const ordered = shapes.foldOrder(n);
      const childNames = ordered.map((c) => lowerNode(c, scope));
      for (const c of n.children) if (!ordered.includes(c)) lowerNode(c, scope);
      if (childNames.length === 0) {
        coreD = [ret(float(FAR))];
        coreS = [ret(construct(sampleType, float(FAR), color, int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS))))];
      } else {
        const fold = (suffix: string, type: Type, step: (a: Expr, b: Expr) => Expr): Stmt[] => [
          var_('s', type, call(`${childNames[0]}${suffix}`, ident('p'), ...args)),
          ...childNames.slice(1).map((c) => assign(ident('s'), step(ident('s'), call(`${c}${suffix}`, ident('p'), ...args)))),
        ];
        coreD = [...fold('_d', t.f32, (a, b) => op.combineDistance(ctx, a, b)), ret(ident('s'))];
        const s = ident('s');
        coreS = [...fold('', sampleType, (a, b) => op.combine(ctx, a, b)),
          ret(construct(sampleType, member(s, 'd'), mul(member(s, 'color'), color), member(s, 'id'), member(s, 'finish')))];
      }
    }

    // --- the frame: p = R^-1 (p_parent - position) / scale, in the output dimension
    const three = ty.output === 'sdf3';
    const { position, rotation, scale } = n.transform;
    const posKeys = [0, 1, 2].map((i) => `transform.position[${i}]`);
    const rotKeys = [0, 1, 2].map((i) => `transform.rotation[${i}]`);
    let p: Expr = ident('p_parent');
    const posExpr = values.hasExpr(n.exprs, ...(three ? posKeys : posKeys.slice(0, 2)));
    if (posExpr || (three ? position.some((c) => c !== 0) : position[0] !== 0 || position[1] !== 0)) {
      const parts = values.vector(n.exprs, 'transform.position', position);
      const pos = three ? construct(t.vec3f, ...parts) : construct(t.vec2f, parts[0]!, parts[1]!);
      p = sub(p, values.named('position', three ? t.vec3f : t.vec2f, pos, posExpr));
    }
    if (three && values.hasExpr(n.exprs, ...rotKeys)) {
      reqs.add(inverseRotationXYZ);
      const degrees = values.named('rotation', t.vec3f, construct(t.vec3f, ...values.vector(n.exprs, 'transform.rotation', rotation)), true, 'Euler XYZ, degrees');
      p = intrinsic('mulMatVec', call('isoInverseRotationXYZ', degrees), p);
    } else if (three && rotation.some((c) => c !== 0)) {
      const rows = rotationRows(rotation);
      const m = values.named('rotation', t.mat3, construct(t.mat3, ...rows.map((r) => construct(t.vec3f, ...r.map(tidy)))), false,
        `inverse rotation (Euler XYZ ${rotation.join(', ')} degrees)`);
      p = intrinsic('mulMatVec', m, p);
    } else if (!three && values.hasExpr(n.exprs, rotKeys[2]!)) {
      reqs.add(inverseRotationZ);
      const degrees = values.named('rotation', t.f32, values.number(n.exprs, rotKeys[2]!, rotation[2]), true, 'degrees about Z');
      p = intrinsic('mulMatVec', call('isoInverseRotationZ', degrees), p);
    } else if (!three && rotation[2] !== 0) {
      const a = rotation[2] * DEG;
      const m = values.named('rotation', t.mat2, construct(t.mat2, tidy(Math.cos(a)), tidy(-Math.sin(a)), tidy(Math.sin(a)), tidy(Math.cos(a))), false,
        `inverse rotation (${rotation[2]} degrees about Z)`);
      p = intrinsic('mulMatVec', m, p);
    }
    const scaleExpr = values.hasExpr(n.exprs, 'transform.scale') ? values.named('scale', t.f32, values.number(n.exprs, 'transform.scale', scale), true)
      : scale !== 1 ? float(scale) : null;
    if (scaleExpr) p = div(p, scaleExpr);
    const frame = [let_('p', vecOf(ty.output), p)];
    const scaledD = (d: Expr): Stmt[] => [ret(scaleExpr ? mul(d, scaleExpr) : d)];
    const scaledS = (sample: Expr): Stmt[] => (scaleExpr
      ? [let_('unscaled', sampleType, sample),
        ret(construct(sampleType, mul(member(ident('unscaled'), 'd'), scaleExpr), member(ident('unscaled'), 'color'), member(ident('unscaled'), 'id'), member(ident('unscaled'), 'finish')))]
      : [ret(sample)]);
    const doc_ = `${op.label} "${n.name}"`;
    const body = (stmts: Stmt[]): Stmt[] => [...values.locals, ...stmts];

    if (ty.modifiers.length === 0) {
      const scaleLast = (stmts: Stmt[], scaler: (x: Expr) => Stmt[]): Stmt[] => {
        const last = stmts[stmts.length - 1]!;
        return last.kind === 'return' && last.value ? [...stmts.slice(0, -1), ...scaler(last.value)] : stmts;
      };
      fns.push(fnDecl(`${name}_d`, fnParams(vecOf(ty.output)), t.f32, body([...frame, ...lets, ...scaleLast(coreD, scaledD)]), `${doc_}: distance`));
      fns.push(fnDecl(name, fnParams(vecOf(ty.output)), sampleType, body([...frame, ...lets, ...scaleLast(coreS, scaledS)]), doc_));
      return name;
    }

    fns.push(fnDecl(`${name}_shape_d`, fnParams(vecOf(ty.core), 'p'), t.f32, body([...lets, ...coreD]), `${doc_}: its own field, distance`));
    fns.push(fnDecl(`${name}_shape`, fnParams(vecOf(ty.core), 'p'), sampleType, body([...lets, ...coreS]), `${doc_}: its own field`));
    let innerD = `${name}_shape_d`, innerS = `${name}_shape`;
    // Boxes are computed from values: where an expression can change them (in the exported code too),
    // the export claims no box, which is always true.
    const drawnNode = scope.kind === 'global' && !hasExpressions(n) ? drawn.nodes.get(n.id) : undefined;
    for (const [j, m] of ty.modifiers.entries()) {
      const entry = n.modifiers[m.index]!;
      const mod = getModifier(entry.kind);
      // A modifier that lays its parameters out (a sweep): only where its words start in the module's table.
      const mlets = mod.dataBlock ? [let_(DATA_AT, t.f32, tidy(tableWord(mod.dataBlock(entry.params))))]
        : paramLets(mod.params, entry.params, entry.exprs, `m${m.index}.`, false);
      if (mod.readsExtent) {
        // The box its result lies in, from the document's values (as the live module packs it); none inside a
        // component, whose instances' values may make it larger, nor where an expression can move it.
        const e = extentOf(drawnNode ? drawn.bounds.afterModifier(drawnNode, j) : null);
        for (const [key, v] of [['extentMin', e.min], ['extentMax', e.max]] as const) {
          const c = values.named(`m${m.index}.${key}`, t.vec3f, construct(t.vec3f, ...v.map(tidy)), false);
          mlets.push(let_(key, t.vec3f, c));
        }
      }
      const source = mod.emit({
        dim: m.input === 'sdf3' ? 3 : 2,
        inner: INNER,
        option: (o) => entry.params[o] as string | boolean | number,
        require: (r) => reqs.add(r),
      });
      const vec = m.output === 'sdf3' ? 'vec3f' : 'vec2f';
      const parsed = parseFunctions(`fn wrapper(p: ${vec}) -> Sample {\n${source}\n}`, ['Sample'])[0]!;
      if (parsed.kind !== 'fn') throw new Error(`modifier ${mod.kind} did not produce a function`);
      const fnName = `${name}_m${m.index}`;
      const wrapperParams = [...parsed.params, ...scope.params.map((sp) => param(sp.name, sp.type))];
      fns.push(fnDecl(`${fnName}_d`, wrapperParams, t.f32, body([...mlets, ...distanceForm(parsed.body, innerD, args, `${mod.label} on ${doc_}`)]), `${mod.label} on ${doc_}: distance`));
      fns.push(fnDecl(fnName, wrapperParams, sampleType, body([...mlets, ...renameCalls(parsed.body, INNER, innerS, args)]), `${mod.label} on ${doc_}`));
      innerD = `${fnName}_d`;
      innerS = fnName;
    }
    fns.push(fnDecl(`${name}_d`, fnParams(vecOf(ty.output)), t.f32, body([...frame, ...scaledD(call(innerD, ident('p'), ...args))]), `${doc_}: distance`));
    fns.push(fnDecl(name, fnParams(vecOf(ty.output)), sampleType, body([...frame, ...scaledS(call(innerS, ident('p'), ...args))]), doc_));
    return name;
  };

  const rootName = lowerNode(doc.root, globalScope);
  const included = shapes.typeOf(doc.root).included;
  const farSample = construct(sampleType, float(FAR), construct(t.vec3f, float(0)), int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS)));
  const entry: Decl[] = [
    fnDecl('sceneSample', [param('p', t.vec3f)], sampleType, [ret(included ? call(rootName, ident('p')) : farSample)],
      'The whole scene at p: distance, colour and the picking id of the nearest primitive.'),
    fnDecl('sceneDistance', [param('p', t.vec3f)], t.f32, [ret(included ? call(`${rootName}_d`, ident('p')) : float(FAR))],
      'Signed distance from p to the scene.'),
  ];
  const header: Decl[] = [declComment('Generated by Isoform from an isoform-scene document. Entry points: sceneDistance, sceneSample.')];
  const helpers = reqs.ordered().flatMap((r) => r.build())
    .map((d) => (d.kind === 'table' ? tableDecl(d.name, textWords.length > 0 ? textWords : [0]) : d));
  // Children are lowered before their parents return, so `fns` is already callee-first; constants go
  // by node in document order, the components' after the tree's.
  const consts: Decl[] = [];
  const byId = new Map<string, SceneNode>();
  const order: SceneNode[] = [];
  walk(doc.root, (n) => { byId.set(n.id, n); order.push(n); });
  for (const c of componentsOf(doc)) if (components.has(c.id)) walk(c.root, (n) => { byId.set(n.id, n); order.push(n); });
  for (const n of order) {
    const group = valuesByNode.get(n.id)?.consts;
    if (!group?.length) continue;
    const [first, ...rest] = group as [Decl & { kind: 'const' }, ...Decl[]];
    consts.push({ ...first, doc: `${n.name} (${getOp(n.kind).label}, ${n.id})${first.doc ? `: ${first.doc}` : ''}` }, ...rest);
  }
  const parametersComment: Decl[] = parameterDecls.length > 0 ? [declComment('Parameters: change one and every value made from it follows.')] : [];
  const ast = names.resolve(module([...header, ...parametersComment, ...parameterDecls, ...consts, ...helpers, ...fns, ...entry]), (n) => n.kind.toLowerCase());
  for (const [id, n] of byId) {
    const fn = names.spelledFor(n);
    if (fn !== undefined) functionNames.set(id, fn);
  }
  return { ast, functionNames };
}

/**
 * The arguments an instance passes to its component's functions, in the
 * component's order: its own values (numbers or expressions in its scope),
 * and for the others the default, an expression of the arguments before it.
 */
function instanceArguments(c: Component, n: SceneNode, values: NodeValues, scope: ValueScope): Expr[] {
  const cache = new Map<string, Expr>();
  const argFor = (name: string): Expr => {
    const hit = cache.get(name);
    if (hit) return hit;
    const p = c.parameters[name]!;
    let e: Expr;
    if (typeof n.params[name] === 'number') {
      const key = `params.${name}`;
      e = values.named(`arg_${name}`, t.f32, values.number(n.exprs, key, n.params[name] as number), values.hasExpr(n.exprs, key));
    } else e = p.expr === undefined ? tidy(p.value) : expressionTextAst(p.expr, argFor);
    cache.set(name, e);
    return e;
  };
  return Object.keys(c.parameters).map(argFor);
}

/** Whether any number in a subtree (its nodes' and modifiers') is an expression, or it holds an instance. */
function hasExpressions(n: SceneNode): boolean {
  return n.exprs !== undefined || n.kind === 'instance' || n.modifiers.some((m) => m.exprs !== undefined) || n.children.some(hasExpressions);
}
