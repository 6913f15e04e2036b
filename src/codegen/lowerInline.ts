/**
 * The export module: values written as named constants, one pair of
 * functions per node named after it, so the code reads and edits by hand:
 * `<name>_d` gives the distance alone (what sceneDistance and so marching
 * use), `<name>` the full sample (colour, pick id, finish). Children fold in
 * the live module's order (plan.ts: groups of one signature, members in
 * document order; smooth blends keep document order), so an export draws
 * what the editor draws.
 */
import {
  call, constDecl, construct, declComment, div, float, fnDecl, ident, int, intrinsic, let_, member, module, mul, param,
  parseFunctions, ret, RequirementSet, sub, types as t, var_, assign,
  type Decl, type Expr, type Module, type Stmt,
} from '../ast/index.ts';
import { extentOf, getModifier, getOp, sampleStruct, sampleType, type EmitContext, type FieldType, type ParamDecl } from '../ops/index.ts';
import { DEFAULT_METALNESS, DEFAULT_ROUGHNESS, finishOf, walk, type SceneDocument, type SceneNode } from '../scene/index.ts';
import { distanceForm, INNER, renameCalls } from './distanceForm.ts';
import { FAR } from './lowerLive.ts';
import { Bounds, pickIdsOf } from './pack.ts';
import type { Shapes } from './plan.ts';
import { NodeNames } from './names.ts';

const DEG = Math.PI / 180;

/**
 * A constant as it reads best: eight significant digits (beyond f32's seven)
 * and no negative zero, so 0.49999999999999994 prints as 0.5.
 */
const tidy = (x: number): Expr => float(Number(x.toPrecision(8)) + 0);

function constLiteral(type: 'vec3' | 'float', v: unknown): Expr {
  if (type === 'vec3') {
    const a = v as readonly number[];
    return construct(t.vec3f, tidy(a[0]!), tidy(a[1]!), tidy(a[2]!));
  }
  return tidy(v as number);
}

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

export interface InlineModule {
  readonly ast: Module;
  readonly functionNames: ReadonlyMap<string, string>;
}

/** Lowers a shown, type-checked document to the export module. */
export function lowerInline(doc: SceneDocument, shapes: Shapes): InlineModule {
  const reqs = new RequirementSet();
  reqs.add(sampleStruct);
  const fns: Decl[] = [];
  const functionNames = new Map<string, string>();
  const pickId = new Map(pickIdsOf(doc).map((id, i) => [id, i + 1]));
  const constsByNode = new Map<string, Decl[]>();
  const vecOf = (f: FieldType) => (f === 'sdf3' ? t.vec3f : t.vec2f);
  const names = new NodeNames();
  const bounds = new Bounds(shapes);

  const lowerNode = (n: SceneNode): string => {
    const own: Decl[] = [];
    constsByNode.set(n.id, own);
    const ty = shapes.typeOf(n);
    const op = getOp(n.kind);
    const name = names.of(n);
    const constName = (field: string) => names.constant(n, field);

    /** `let` statements binding parameters to their named constants. */
    const paramLets = (decls: readonly ParamDecl[], values: Readonly<Record<string, unknown>>, prefix: string): Stmt[] =>
      decls.filter((d) => !d.structural).map((d) => {
        const type = d.type === 'vec3' ? t.vec3f : t.f32;
        own.push(constDecl(constName(`${prefix}${d.name}`), type, constLiteral(d.type === 'vec3' ? 'vec3' : 'float', values[d.name]), null));
        return let_(d.name, type, ident(constName(`${prefix}${d.name}`)));
      });

    const ctx: EmitContext = {
      param: (pname) => ident(pname),
      option: (oname) => n.params[oname] as string | boolean | number,
      require: (r) => reqs.add(r),
    };
    const lets = paramLets(op.params, n.params, '');
    own.push(constDecl(constName('color'), t.vec3f, constLiteral('vec3', n.material.color), null));
    const color = ident(constName('color'));
    // The finish (roughness, metalness): a named constant only where it is not the default, to keep exports short.
    const [roughness, metalness] = finishOf(n.material);
    const finishLiteral = construct(t.vec2f, tidy(roughness), tidy(metalness));
    const plainFinish = roughness === DEFAULT_ROUGHNESS && metalness === DEFAULT_METALNESS;
    if (!plainFinish && op.category !== 'combiner') own.push(constDecl(constName('finish'), t.vec2f, finishLiteral, 'roughness, metalness'));
    const finish: Expr = plainFinish ? finishLiteral : ident(constName('finish'));

    // --- the node's own field at `p` (core type), on distances and on samples
    let coreD: Stmt[];
    let coreS: Stmt[];
    if (op.category !== 'combiner') {
      const d = op.emit({ ...ctx, p: ident('p') });
      coreD = [ret(d)];
      coreS = [ret(construct(sampleType, d, color, int(pickId.get(n.id) ?? 0, true), finish))];
    } else {
      // Children in the live module's order; those that do not fit still get functions, uncalled.
      const ordered = shapes.childGroups(n).flatMap((g) => g.members);
      const childNames = ordered.map(lowerNode);
      for (const c of n.children) if (!ordered.includes(c)) lowerNode(c);
      if (childNames.length === 0) {
        coreD = [ret(float(FAR))];
        coreS = [ret(construct(sampleType, float(FAR), color, int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS))))];
      } else {
        const fold = (suffix: string, type: typeof t.f32, step: (a: Expr, b: Expr) => Expr): Stmt[] => [
          var_('s', type, call(`${childNames[0]}${suffix}`, ident('p'))),
          ...childNames.slice(1).map((c) => assign(ident('s'), step(ident('s'), call(`${c}${suffix}`, ident('p'))))),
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
    let p: Expr = ident('p_parent');
    if (three ? position.some((c) => c !== 0) : position[0] !== 0 || position[1] !== 0) {
      const pos = three ? constLiteral('vec3', position) : construct(t.vec2f, float(position[0]), float(position[1]));
      own.push(constDecl(constName('position'), three ? t.vec3f : t.vec2f, pos, null));
      p = sub(p, ident(constName('position')));
    }
    if (three && rotation.some((c) => c !== 0)) {
      const rows = rotationRows(rotation);
      own.push(constDecl(constName('rotation'), t.mat3, construct(t.mat3, ...rows.map((r) => constLiteral('vec3', r))),
        `inverse rotation (Euler XYZ ${rotation.join(', ')} degrees)`));
      p = intrinsic('mulMatVec', ident(constName('rotation')), p);
    } else if (!three && rotation[2] !== 0) {
      const a = rotation[2] * DEG;
      own.push(constDecl(constName('rotation'), t.mat2, construct(t.mat2,
        tidy(Math.cos(a)), tidy(-Math.sin(a)), tidy(Math.sin(a)), tidy(Math.cos(a))),
      `inverse rotation (${rotation[2]} degrees about Z)`));
      p = intrinsic('mulMatVec', ident(constName('rotation')), p);
    }
    const scaleExpr = scale !== 1 ? float(scale) : null;
    if (scaleExpr) p = div(p, scaleExpr);
    const frame = [let_('p', vecOf(ty.output), p)];
    const scaledD = (d: Expr): Stmt[] => [ret(scaleExpr ? mul(d, scaleExpr) : d)];
    const scaledS = (sample: Expr): Stmt[] => (scaleExpr
      ? [let_('unscaled', sampleType, sample),
        ret(construct(sampleType, mul(member(ident('unscaled'), 'd'), scaleExpr), member(ident('unscaled'), 'color'), member(ident('unscaled'), 'id'), member(ident('unscaled'), 'finish')))]
      : [ret(sample)]);
    const doc = `${op.label} "${n.name}"`;

    if (ty.modifiers.length === 0) {
      const scaleLast = (body: Stmt[], scaler: (x: Expr) => Stmt[]): Stmt[] => {
        const last = body[body.length - 1]!;
        return last.kind === 'return' && last.value ? [...body.slice(0, -1), ...scaler(last.value)] : body;
      };
      fns.push(fnDecl(`${name}_d`, [param('p_parent', vecOf(ty.output))], t.f32, [...frame, ...lets, ...scaleLast(coreD, scaledD)], `${doc}: distance`));
      fns.push(fnDecl(name, [param('p_parent', vecOf(ty.output))], sampleType, [...frame, ...lets, ...scaleLast(coreS, scaledS)], doc));
      return name;
    }

    fns.push(fnDecl(`${name}_shape_d`, [param('p', vecOf(ty.core))], t.f32, [...lets, ...coreD], `${doc}: its own field, distance`));
    fns.push(fnDecl(`${name}_shape`, [param('p', vecOf(ty.core))], sampleType, [...lets, ...coreS], `${doc}: its own field`));
    let innerD = `${name}_shape_d`, innerS = `${name}_shape`;
    for (const [j, m] of ty.modifiers.entries()) {
      const entry = n.modifiers[m.index]!;
      const mod = getModifier(entry.kind);
      const mlets = paramLets(mod.params, entry.params, `m${m.index}.`);
      if (mod.readsExtent) {
        // The box its result lies in, from the document's values (as the live module packs it).
        const e = extentOf(bounds.afterModifier(n, j));
        for (const [key, v] of [['extentMin', e.min], ['extentMax', e.max]] as const) {
          own.push(constDecl(constName(`m${m.index}.${key}`), t.vec3f, constLiteral('vec3', v), null));
          mlets.push(let_(key, t.vec3f, ident(constName(`m${m.index}.${key}`))));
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
      fns.push(fnDecl(`${fnName}_d`, [...parsed.params], t.f32, [...mlets, ...distanceForm(parsed.body, innerD, [], `${mod.label} on ${doc}`)], `${mod.label} on ${doc}: distance`));
      fns.push(fnDecl(fnName, [...parsed.params], sampleType, [...mlets, ...renameCalls(parsed.body, INNER, innerS, [])], `${mod.label} on ${doc}`));
      innerD = `${fnName}_d`;
      innerS = fnName;
    }
    fns.push(fnDecl(`${name}_d`, [param('p_parent', vecOf(ty.output))], t.f32, [...frame, ...scaledD(call(innerD, ident('p')))], `${doc}: distance`));
    fns.push(fnDecl(name, [param('p_parent', vecOf(ty.output))], sampleType, [...frame, ...scaledS(call(innerS, ident('p')))], doc));
    return name;
  };

  const rootName = lowerNode(doc.root);
  const included = shapes.typeOf(doc.root).included;
  const farSample = construct(sampleType, float(FAR), construct(t.vec3f, float(0)), int(0, true), construct(t.vec2f, float(DEFAULT_ROUGHNESS), float(DEFAULT_METALNESS)));
  const entry: Decl[] = [
    fnDecl('sceneSample', [param('p', t.vec3f)], sampleType, [ret(included ? call(rootName, ident('p')) : farSample)],
      'The whole scene at p: distance, colour and the picking id of the nearest primitive.'),
    fnDecl('sceneDistance', [param('p', t.vec3f)], t.f32, [ret(included ? call(`${rootName}_d`, ident('p')) : float(FAR))],
      'Signed distance from p to the scene.'),
  ];
  const header: Decl[] = [declComment('Generated by Isoform from an isoform-scene document. Entry points: sceneDistance, sceneSample.')];
  const helpers = reqs.ordered().flatMap((r) => r.build());
  // Children are lowered before their parents return, so `fns` is already callee-first.
  const consts: Decl[] = [];
  const byId = new Map<string, SceneNode>();
  walk(doc.root, (n) => { byId.set(n.id, n); });
  for (const id of pickIdsOf(doc)) {
    const group = constsByNode.get(id);
    if (!group?.length) continue;
    const n = byId.get(id)!;
    const [first, ...rest] = group as [Decl & { kind: 'const' }, ...Decl[]];
    consts.push(constDecl(first.name, first.type, first.value, `${n.name} (${getOp(n.kind).label}, ${n.id})`), ...rest);
  }
  const ast = names.resolve(module([...header, ...consts, ...helpers, ...fns, ...entry]), (n) => n.kind.toLowerCase());
  for (const [id, n] of byId) {
    const fn = names.spelledFor(n);
    if (fn !== undefined) functionNames.set(id, fn);
  }
  return { ast, functionNames };
}
