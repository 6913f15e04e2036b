/**
 * The editor's live module: a program plan (plan.ts) lowered to WGSL AST.
 * Every node plan gives two functions of (point, record slot): `<fn>_d`, the
 * distance alone, which is what marching, normals, shadows and occlusion ask
 * for, and `<fn>_s`, the full sample (colour, pick id, finish) asked for once
 * per pixel. A group is evaluated by its member's functions: at the static
 * slots' fixed places, then in a loop over the extras; a pruned union loops
 * over its grid cell's lists instead (grid.ts).
 */
import {
  add, arrayType, bindingDecl, bitcast, call, construct, declComment, div, float, fnDecl, for_, ident, index, int, intrinsic, let_,
  lt, member, module, mul, param, parseFunctions, privateDecl, ret, RequirementSet, sub, types as t, var_, assign, binary, if_,
  type Decl, type Expr, type Module, type Stmt, type Type,
} from '../ast/index.ts';
import { getModifier, sampleStruct, sampleType, wgslHelper, type CombinerOp, type EmitContext, type PrimitiveOp } from '../ops/index.ts';
import { distanceForm, INNER, renameCalls } from './distanceForm.ts';
import { FRAME_POSITION, FRAME_ROTATION, FRAME_SCALE, type Field, type NodePlan, type ProgramPlan } from './plan.ts';

/** Distance returned where there is nothing (an empty combiner), and the fold identities. */
export const FAR = 1e9;

/** The module's count of primitive distance evaluations, per invocation (the cost view reads it). */
export const COST = 'fieldCost';

type Mode = 'd' | 's';

const values = ident('values');
const rec = ident('rec');
const u = (n: number): Expr => int(n, true);
const at = (offset: number): Expr => (offset === 0 ? rec : add(rec, u(offset)));
const vecT = (dim: 2 | 3): Type => (dim === 3 ? t.vec3f : t.vec2f);
const u32 = t.u32;
const vec4u: Type = { kind: 'vec', size: 4, elem: 'u32' };
const vec3u: Type = { kind: 'vec', size: 3, elem: 'u32' };

/** Rotation of v by the unit quaternion q (the CPU's quatRotate in frames.ts). */
const qrot = wgslHelper('Rotates v by the unit quaternion q.', `
fn qrot(q: vec4f, v: vec3f) -> vec3f {
  let t: vec3f = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}`);

/** One u32 of the values buffer, by word index (grids and their lists are stored as words). */
const wordAt = (i: Expr): Expr => bitcast(u32, index(index(values, div(i, u(4))), binary('%', i, u(4))));
const word = (i: Expr): Expr => call('valueWord', i);

const swizzle = (f: Field): string => 'xyzw'.slice(f.comp, f.comp + f.size);
const slotName = (slot: number) => `slot${slot}`;

/** `let slotN = values[rec + N];` for each slot the fields use, then a local per field name. */
function loadFields(fields: readonly Field[], local: (f: Field) => string | null): { stmts: Stmt[]; expr: (key: string) => Expr } {
  const stmts: Stmt[] = [];
  const slots = [...new Set(fields.map((f) => f.slot))].sort((a, b) => a - b);
  for (const s of slots) stmts.push(let_(slotName(s), t.vec4f, index(values, at(s))));
  const byKey = new Map(fields.map((f) => [f.key, f]));
  const raw = (f: Field) => (f.size === 4 ? ident(slotName(f.slot)) : member(ident(slotName(f.slot)), swizzle(f)));
  for (const f of fields) {
    const name = local(f);
    if (name) stmts.push(let_(name, f.size === 1 ? t.f32 : f.size === 2 ? t.vec2f : f.size === 3 ? t.vec3f : t.vec4f, raw(f)));
  }
  return { stmts, expr: (key) => raw(byKey.get(key)!) };
}

const isModifierKey = (key: string) => /^m\d+\./.test(key);

/** The local a parameter is bound to: its own name, or `in_<name>` where the document names it (a code node's inputs). */
export const paramLocal = (p: { readonly op: { readonly category: string } }, name: string): string =>
  ((p.op as PrimitiveOp).documentParams ? `in_${name}` : name);
const frameKeys = new Set([FRAME_POSITION, FRAME_ROTATION, FRAME_SCALE]);

function farSample(d: Expr): Expr {
  return construct(sampleType, d, construct(t.vec3f, float(0)), u(0), construct(t.vec2f, float(0.5), float(0)));
}

export interface LiveModule {
  readonly ast: Module;
  /** Function (distance) of each plan, by plan key. */
  readonly functionOf: ReadonlyMap<string, string>;
  /** `node_<i>` entry functions of the nodes asked for, by id. */
  readonly nodeEntries: ReadonlyMap<string, string>;
}

/** Lowers a plan to the live WGSL module, values in `array<vec4f, capacity>` at @group(group) @binding(binding). */
export function lowerLive(
  plan: ProgramPlan, capacity: number, group = 0, bindingSlot = 1,
  entries: ReadonlyMap<string, { readonly plan: NodePlan; readonly slot: number }> | null = null,
): LiveModule {
  const reqs = new RequirementSet();
  reqs.add(sampleStruct);
  const fns: Decl[] = [];
  const functionOf = new Map<string, string>();
  let usesWord = false;

  const ctxFor = (p: NodePlan): EmitContext => ({
    param: (name) => ident(paramLocal(p, name)),
    option: (name) => p.options[name] as string | boolean | number,
    require: (r) => reqs.add(r),
  });

  /** The node's own field at point `x` (of its core dimension): a primitive, or its children folded. */
  const core = (p: NodePlan, mode: Mode, x: Expr, scale: Expr | null = null): Stmt[] => {
    const ctx = ctxFor(p);
    if (p.op.category !== 'combiner') {
      // A scale that could not be folded into the parameters (a code node's) multiplies the distance back.
      const raw = (p.op as PrimitiveOp).emit({ ...ctx, p: x, ...(p.code ? { code: p.code } : {}) });
      const d = scale ? mul(raw, scale) : raw;
      // The cost view counts primitives evaluated: what pruning saves shows there.
      if (mode === 'd') return [assign(ident(COST), add(ident(COST), float(1))), ret(d)];
      return [
        let_('mat', t.vec4f, index(values, at(p.material))),
        ret(construct(sampleType, d, member(ident('mat'), 'xyz'), bitcast(u32, member(ident('mat'), 'w')), member(index(values, at(p.material + 1)), 'xy'))),
      ];
    }
    const op = p.op as CombinerOp;
    const acc = ident('acc');
    const combine = (a: Expr, b: Expr) => (mode === 'd' ? op.combineDistance(ctx, a, b) : op.combine(ctx, a, b));
    const evalMember = (gi: number, slot: Expr) => call(`${p.groups[gi]!.member.fn}_${mode}`, x, slot);
    const out: Stmt[] = [];
    const type = mode === 'd' ? t.f32 : sampleType;
    const far = (sign: number) => (mode === 'd' ? float(sign * FAR) : farSample(float(sign * FAR)));
    if (p.groups.length === 0) {
      out.push(ret(far(1)));
      return out;
    }
    let start = 0;
    if (p.ordered) {
      out.push(...gridStart(p, mode, x), ...orderedLoop(p, mode, x, combine, type, far(1)));
      start = p.groups.length;
    } else if (p.grid !== null) out.push(...gridStart(p, mode, x));
    else if (op.grouping.kind === 'any' && p.groups[0]!.mode !== 'single') out.push(var_('acc', type, far(op.grouping.identity === 'outside' ? 1 : -1)));
    else {
      // A lone first child starts the fold (for `any`, folding it into the identity gives it back unchanged).
      out.push(var_('acc', type, evalMember(0, at(p.groups[0]!.first))));
      start = 1;
    }
    for (let gi = start; gi < p.groups.length; gi++) {
      const g = p.groups[gi]!;
      if (g.mode === 'single') {
        out.push(assign(acc, combine(acc, evalMember(gi, at(g.first)))));
        continue;
      }
      const h = ident(`grp${gi}`);
      out.push(let_(`grp${gi}`, vec4u, bitcast(vec4u, index(values, at(g.header!)))));
      if (g.mode === 'pruned') {
        // This cell's list for the group: (first word, count), then the members' indices.
        usesWord = true;
        const entry = add(ident('cellTable'), u(2 * gi));
        out.push(
          let_(`list${gi}`, u32, word(entry)),
          for_('i', u32, u(0), word(add(entry, u(1))), [
            assign(acc, combine(acc, evalMember(gi, add(member(h, 'x'), mul(word(add(ident(`list${gi}`), ident('i'))), u(g.stride)))))),
          ]),
        );
        continue;
      }
      if (mode === 's' && g.staticCount > 0) {
        // Samples are asked for once a pixel: one loop over the static slots in use and the extras
        // keeps the sample path to one copy of the member.
        const i = ident('i');
        const slot = intrinsic('select', lt(i, member(h, 'z')), add(at(g.first), mul(i, u(g.stride))),
          add(member(h, 'x'), mul(sub(i, member(h, 'z')), u(g.stride))));
        out.push(for_('i', u32, u(0), add(member(h, 'z'), member(h, 'y')), [assign(acc, combine(acc, evalMember(gi, slot)))]));
        continue;
      }
      for (let j = 0; j < g.staticCount; j++) {
        // The group's members fill its static slots in order: slot j is in use when j < the count in use;
        // one out of use (its group has fewer members now) leaves the accumulator as it was.
        const enabled = lt(u(j), member(h, 'z'));
        out.push(assign(acc, intrinsic('select', enabled, combine(acc, evalMember(gi, at(g.first + j * g.stride))), acc)));
      }
      out.push(for_('i', u32, u(0), member(h, 'y'), [
        assign(acc, combine(acc, evalMember(gi, add(member(h, 'x'), mul(ident('i'), u(g.stride)))))),
      ]));
    }
    if (mode === 'd') out.push(ret(acc));
    else {
      // A combiner's colour tints what its children give.
      const tint = member(index(values, at(p.material)), 'xyz');
      out.push(ret(construct(sampleType, member(acc, 'd'), mul(member(acc, 'color'), tint), member(acc, 'id'), member(acc, 'finish'))));
    }
    return out;
  };

  /**
   * An ordered fold's one loop over its cell's list, in document order: each
   * entry is its group (over 2^24) and its record's slot; with several
   * groups the body branches on the group.
   */
  const orderedLoop = (p: NodePlan, mode: Mode, x: Expr, combine: (a: Expr, b: Expr) => Expr, type: Type, far: Expr): Stmt[] => {
    usesWord = true;
    const e = ident('entry');
    const fnOf = (gi: number) => `${p.groups[gi]!.member.fn}_${mode}`;
    const body: Stmt[] = [let_('entry', u32, word(add(ident('list'), ident('i'))))];
    if (p.groups.length === 1) body.push(assign(ident('acc'), combine(ident('acc'), call(fnOf(0), x, e))));
    else {
      const r = ident('member');
      body.push(let_('member', u32, binary('%', e, u(1 << 24))), let_('group', u32, div(e, u(1 << 24))), var_('next', type, far));
      let chain: Stmt[] = [assign(ident('next'), call(fnOf(p.groups.length - 1), x, r))];
      for (let gi = p.groups.length - 2; gi >= 0; gi--) {
        chain = [if_(binary('==', ident('group'), u(gi)), [assign(ident('next'), call(fnOf(gi), x, r))], chain)];
      }
      body.push(...chain, assign(ident('acc'), combine(ident('acc'), ident('next'))));
    }
    return [let_('list', u32, word(ident('cellTable'))), for_('i', u32, u(0), word(add(ident('cellTable'), u(1))), body)];
  };

  /** A pruned union's start: its grid cell at `x` (or the outside), and the accumulator there. */
  const gridStart = (p: NodePlan, mode: Mode, x: Expr): Stmt[] => {
    const g = p.grid!;
    const g0 = ident('grid0'), g1 = ident('grid1'), g2 = ident('grid2');
    const cf = ident('cellAt');
    const inside = binary('&&', intrinsic('all', binary('>=', cf, construct(t.vec3f, float(0)))),
      intrinsic('all', lt(cf, construct(t.vec3f, member(g1, 'xyz')))));
    const cu = ident('cellIndex');
    const flat = add(member(cu, 'x'), mul(member(g1, 'x'), add(member(cu, 'y'), mul(member(g1, 'y'), member(cu, 'z')))));
    const outsideCell = mul(mul(member(g1, 'x'), member(g1, 'y')), member(g1, 'z'));
    const boxGap = intrinsic('max', intrinsic('max', sub(member(g0, 'xyz'), x), sub(x, member(g2, 'xyz'))), construct(t.vec3f, float(0)));
    const bound = intrinsic('select', ident('inGrid'), float(FAR), add(intrinsic('length', boxGap), member(g2, 'w')));
    return [
      let_('grid0', t.vec4f, index(values, at(g))),
      let_('grid1', vec4u, bitcast(vec4u, index(values, at(g + 1)))),
      let_('grid2', t.vec4f, index(values, at(g + 2))),
      let_('cellAt', t.vec3f, intrinsic('floor', div(sub(x, member(g0, 'xyz')), member(g0, 'w')))),
      let_('inGrid', t.bool, inside),
      let_('cellIndex', vec3u, construct(vec3u, intrinsic('max', cf, construct(t.vec3f, float(0))))),
      // Outside the grid only unbounded children count; the bounded ones are at least this far.
      let_('cellTable', u32, add(member(g1, 'w'), mul(intrinsic('select', ident('inGrid'), flat, outsideCell), u(2 * (p.ordered ? 1 : p.groups.length))))),
      var_('acc', mode === 'd' ? t.f32 : sampleType, mode === 'd' ? bound : farSample(bound)),
    ];
  };

  /** The local point of a framed node: its composed frame undone (rotation, translation, scale). */
  const localPoint = (p: NodePlan, field: (key: string) => Expr): Expr => {
    const keys = new Set(p.fields.map((f) => f.key));
    let q: Expr = sub(ident('p'), field(FRAME_POSITION));
    if (keys.has(FRAME_ROTATION)) {
      if (p.dim === 3) {
        reqs.add(qrot);
        q = call('qrot', field(FRAME_ROTATION), q);
      } else {
        // cs = (cos a, sin a): the inverse turn.
        const cs = field(FRAME_ROTATION);
        q = construct(t.vec2f, add(mul(member(cs, 'x'), member(ident('d2'), 'x')), mul(member(cs, 'y'), member(ident('d2'), 'y'))),
          sub(mul(member(cs, 'x'), member(ident('d2'), 'y')), mul(member(cs, 'y'), member(ident('d2'), 'x'))));
      }
    }
    if (keys.has(FRAME_SCALE)) q = div(q, field(FRAME_SCALE));
    return q;
  };

  const emitPlan = (p: NodePlan): void => {
    functionOf.set(p.key, `${p.fn}_d`);
    const label = `${p.op.label}`;
    const own = p.fields.filter((f) => !frameKeys.has(f.key) && !isModifierKey(f.key));
    for (const mode of ['d', 's'] as const) {
      const ret_ = mode === 'd' ? t.f32 : sampleType;
      const params = (dim: 2 | 3) => [param('p', vecT(dim)), param('rec', u32)];
      const name = `${p.fn}_${mode}`;
      const doc = mode === 'd' ? `${label}: distance (record at slot rec)` : `${label}: sample (distance, colour, pick id, finish)`;
      if (!p.framed) {
        const loads = loadFields(own, (f) => paramLocal(p, f.key));
        fns.push(fnDecl(name, params(p.dim), ret_, [...loads.stmts, ...core(p, mode, ident('p'))], doc));
        continue;
      }
      const frameFields = p.fields.filter((f) => frameKeys.has(f.key));
      if (p.modifiers.length === 0) {
        const loads = loadFields([...frameFields, ...own], (f) => (frameKeys.has(f.key) ? null : paramLocal(p, f.key)));
        const frame = p.dim === 2 && p.fields.some((f) => f.key === FRAME_ROTATION) ? [let_('d2', t.vec2f, sub(ident('p'), loads.expr(FRAME_POSITION)))] : [];
        const scale = p.fields.some((f) => f.key === FRAME_SCALE) ? loads.expr(FRAME_SCALE) : null;
        const body = [...loads.stmts, ...frame, let_('q', vecT(p.dim), localPoint(p, loads.expr)), ...core(p, mode, ident('q'), scale)];
        fns.push(fnDecl(name, params(p.dim), ret_, body, doc));
        continue;
      }
      // The node's own field, then one wrapper per modifier, then the frame.
      const coreName = `${p.fn}_core_${mode}`;
      const coreLoads = loadFields(own, (f) => paramLocal(p, f.key));
      fns.push(fnDecl(coreName, params(p.coreDim), ret_, [...coreLoads.stmts, ...core(p, mode, ident('p'))], `${label}: its own field`));
      let inner = coreName;
      p.modifiers.forEach((m, j) => {
        const mod = getModifier(m.kind);
        const mine = p.fields.filter((f) => f.key.startsWith(`m${j}.`));
        const loads = loadFields(mine, (f) => f.key.slice(f.key.indexOf('.') + 1));
        const source = mod.emit({ dim: m.inDim, inner: INNER, option: (o) => m.options[o] as string | boolean | number, require: (r) => reqs.add(r) });
        const vec = m.outDim === 3 ? 'vec3f' : 'vec2f';
        const parsed = parseFunctions(`fn wrapper(p: ${vec}) -> Sample {\n${source}\n}`, ['Sample'])[0]!;
        if (parsed.kind !== 'fn') throw new Error(`modifier ${mod.kind} did not produce a function`);
        const body = mode === 's'
          ? renameCalls(parsed.body, INNER, inner, [rec])
          : distanceForm(parsed.body, inner, [rec], `${mod.label} on ${label}`);
        const wrapper = `${p.fn}_m${j}_${mode}`;
        fns.push(fnDecl(wrapper, params(m.outDim), ret_, [...loads.stmts, ...body], `${mod.label} on ${label}`));
        inner = wrapper;
      });
      const loads = loadFields(frameFields, () => null);
      const frame = p.dim === 2 && p.fields.some((f) => f.key === FRAME_ROTATION) ? [let_('d2', t.vec2f, sub(ident('p'), loads.expr(FRAME_POSITION)))] : [];
      const scale = loads.expr(FRAME_SCALE);
      const body: Stmt[] = [...loads.stmts, ...frame, let_('q', vecT(p.dim), localPoint(p, loads.expr))];
      if (mode === 'd') body.push(ret(mul(call(inner, ident('q'), rec), scale)));
      else {
        const r = ident('unscaled');
        body.push(let_('unscaled', sampleType, call(inner, ident('q'), rec)),
          ret(construct(sampleType, mul(member(r, 'd'), scale), member(r, 'color'), member(r, 'id'), member(r, 'finish'))));
      }
      fns.push(fnDecl(name, params(p.dim), ret_, body, doc));
    }
  };

  for (const p of plan.plans) emitPlan(p);

  const root = plan.root;
  const entry: Decl[] = [
    fnDecl('sceneSample', [param('p', t.vec3f)], sampleType, [ret(plan.included ? call(`${root.fn}_s`, ident('p'), u(0)) : farSample(float(FAR)))],
      'The whole scene at p: distance, colour, picking id and finish of the nearest primitive.'),
    fnDecl('sceneDistance', [param('p', t.vec3f)], t.f32, [ret(plan.included ? call(`${root.fn}_d`, ident('p'), u(0)) : float(FAR))],
      'Signed distance from p to the scene (no colour work).'),
  ];
  const nodeEntries = new Map<string, string>();
  if (entries && entries.size > 0) {
    let i = 0;
    for (const [id, place] of entries) {
      const name = `node_${i++}`;
      nodeEntries.set(id, name);
      const vec = place.plan.dim === 3 ? t.vec3f : t.vec2f;
      entry.push(fnDecl(name, [param('p', vec)], sampleType, [ret(call(`${place.plan.fn}_s`, ident('p'), u(place.slot)))], `Node "${id}" alone, in its parent's frame.`));
    }
  }
  const wordFn: Decl[] = usesWord ? [fnDecl('valueWord', [param('i', u32)], u32, [ret(wordAt(ident('i')))], 'One u32 of the values buffer, by word index.')] : [];
  const header: Decl[] = [declComment('Generated by Isoform from an isoform-scene document. Entry points: sceneDistance, sceneSample.\nValues (frames, parameters, materials, group sizes, pruning grids) are read from `values`.')];
  const binding = bindingDecl('values', 'storage', group, bindingSlot, arrayType(t.vec4f, capacity));
  const cost = privateDecl(COST, t.f32);
  // A text's words are in the values buffer: the table's reading function reads them there.
  const helpers = reqs.ordered().flatMap((r) => r.build())
    .map((d) => (d.kind === 'table' ? fnDecl(d.name, [param('i', u32)], t.vec4f, [ret(index(values, ident('i')))], 'One vec4 of the values buffer (a text\'s words, four at a time).') : d));
  return { ast: module([...header, binding, cost, ...helpers, ...wordFn, ...fns, ...entry]), functionOf, nodeEntries };
}

