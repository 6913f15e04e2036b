/**
 * Shared combiner helpers. Each works on `Sample`s so colour, finish and id
 * follow the distance: the hard ones pick a whole sample, the smooth ones blend
 * colours and finishes with the same weight as the distance.
 */
import {
  construct, div, float, gt, ident, if_, intrinsic, let_, lt, member, mul, neg, param, ret, sub, types as t, vec2,
} from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { sampleStruct, sampleType } from '../sample.ts';
import type { Aabb } from '../types.ts';

const a = ident('a');
const b = ident('b');
const sampleParams = [param('a', sampleType), param('b', sampleType)];
const d = (s: ReturnType<typeof ident>) => member(s, 'd');

export const opUnion = helperFn('opUnion', [sampleStruct], sampleParams, sampleType, [
  if_(lt(d(b), d(a)), [ret(b)]),
  ret(a),
], 'Union: the nearer of two samples (exact outside, bound inside).');

export const opIntersection = helperFn('opIntersection', [sampleStruct], sampleParams, sampleType, [
  if_(gt(d(b), d(a)), [ret(b)]),
  ret(a),
], 'Intersection: the farther of two samples (bound).');

export const opSubtraction = helperFn('opSubtraction', [sampleStruct], sampleParams, sampleType, [
  let_('cut', sampleType, construct(sampleType, neg(d(b)), member(b, 'color'), member(b, 'id'), member(b, 'finish'))),
  if_(gt(d(ident('cut')), d(a)), [ret(ident('cut'))]),
  ret(a),
], 'Subtraction: a with b carved out; the cut takes b\'s colour (bound).');

/** Builds a sample from a blended distance and the weight of b. */
export const blendSamples = helperFn('blendSamples', [sampleStruct], [...sampleParams, param('dw', t.vec2f)], sampleType, [
  ret(construct(sampleType,
    member(ident('dw'), 'x'),
    intrinsic('mix', member(a, 'color'), member(b, 'color'), member(ident('dw'), 'y')),
    intrinsic('select', gt(member(ident('dw'), 'y'), float(0.5)), member(b, 'id'), member(a, 'id')),
    intrinsic('mix', member(a, 'finish'), member(b, 'finish'), member(ident('dw'), 'y')),
  )),
], 'Blended sample: colour and finish mixed with the blend weight; the id of the heavier side.');

/** Smallest box containing all boxes; unbounded if any is. */
export function unionBounds(boxes: readonly (Aabb | null)[], grow = 0): Aabb | null {
  if (boxes.length === 0 || boxes.some((x) => x === null)) return null;
  const bs = boxes as readonly Aabb[];
  const min = [0, 1, 2].map((i) => Math.min(...bs.map((x) => x.min[i]!)) - grow) as [number, number, number];
  const max = [0, 1, 2].map((i) => Math.max(...bs.map((x) => x.max[i]!)) + grow) as [number, number, number];
  return { min, max };
}

/** Overlap of the bounded boxes (unbounded children do not shrink it). */
export function intersectionBounds(boxes: readonly (Aabb | null)[]): Aabb | null {
  const bs = boxes.filter((x): x is Aabb => x !== null);
  if (bs.length === 0) return null;
  const min = [0, 1, 2].map((i) => Math.max(...bs.map((x) => x.min[i]!))) as [number, number, number];
  const max = [0, 1, 2].map((i) => Math.min(...bs.map((x) => x.max[i]!))) as [number, number, number];
  return { min, max };
}
