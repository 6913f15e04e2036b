/**
 * The smooth combiners: union, intersection and subtraction blended with
 * Quilez's normalised quadratic smooth minimum (k = blend thickness).
 */
import { call, ident, let_, member, neg, param, ret, types as t, vec2 } from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { blendParam } from '../params.ts';
import { sampleStruct, sampleType } from '../sample.ts';
import type { CombinerOp } from '../types.ts';
import { blendSamples, sminQuadratic, unionBounds } from './blend.ts';

const a = ident('a');
const b = ident('b');
const k = ident('k');
const r = ident('r');
const params = [param('a', sampleType), param('b', sampleType), param('k', t.f32)];
const deps = [sampleStruct, sminQuadratic, blendSamples];

const opSmoothUnion = helperFn('opSmoothUnion', deps, params, sampleType, [
  ret(call('blendSamples', a, b, call('sminQuadratic', member(a, 'd'), member(b, 'd'), k))),
], 'Smooth union with blend thickness k.');

const opSmoothIntersection = helperFn('opSmoothIntersection', deps, params, sampleType, [
  let_('r', t.vec2f, call('sminQuadratic', neg(member(a, 'd')), neg(member(b, 'd')), k)),
  ret(call('blendSamples', a, b, vec2(neg(member(r, 'x')), member(r, 'y')))),
], 'Smooth intersection with blend thickness k: -smin(-a, -b).');

const opSmoothSubtraction = helperFn('opSmoothSubtraction', deps, params, sampleType, [
  let_('r', t.vec2f, call('sminQuadratic', neg(member(a, 'd')), member(b, 'd'), k)),
  ret(call('blendSamples', a, b, vec2(neg(member(r, 'x')), member(r, 'y')))),
], 'Smooth subtraction of b from a with blend thickness k: -smin(-a, b).');

const citation = 'Inigo Quilez, "smooth minimum", quadratic polynomial, normalised — https://iquilezles.org/articles/smin/';

export const smoothUnion: CombinerOp = {
  kind: 'smoothUnion',
  category: 'combiner',
  label: 'Smooth union',
  description: 'All children, blended where they meet; colours blend with the shapes.',
  signature: { children: 'sdf3-list', minChildren: 1, output: 'sdf3' },
  params: [blendParam],
  exactness: 'bound',
  citation,
  combine: (ctx, acc, next) => {
    ctx.require(opSmoothUnion);
    return call('opSmoothUnion', acc, next, ctx.param('k'));
  },
  bounds: (_params, children) => unionBounds(children),
};

export const smoothIntersection: CombinerOp = {
  kind: 'smoothIntersection',
  category: 'combiner',
  label: 'Smooth intersection',
  description: 'Where all children overlap, with rounded seams.',
  signature: { children: 'sdf3-list', minChildren: 1, output: 'sdf3' },
  params: [blendParam],
  exactness: 'bound',
  citation,
  combine: (ctx, acc, next) => {
    ctx.require(opSmoothIntersection);
    return call('opSmoothIntersection', acc, next, ctx.param('k'));
  },
  bounds: (_params, children) => unionBounds(children),
};

export const smoothSubtraction: CombinerOp = {
  kind: 'smoothSubtraction',
  category: 'combiner',
  label: 'Smooth subtraction',
  description: 'The first child with later children carved out, with rounded edges.',
  signature: { children: 'sdf3-list', minChildren: 1, output: 'sdf3' },
  params: [blendParam],
  exactness: 'bound',
  citation,
  combine: (ctx, acc, next) => {
    ctx.require(opSmoothSubtraction);
    return call('opSmoothSubtraction', acc, next, ctx.param('k'));
  },
  bounds: (params, children) => unionBounds(children.slice(0, 1), params.k as number),
};
