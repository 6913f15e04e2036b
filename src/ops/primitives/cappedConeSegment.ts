import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';

const helper = wgslHelper('Capped cone from a (radius ra) to b (radius rb) (exact).', `
fn sdCappedConeSegment(p: vec3f, a: vec3f, b: vec3f, ra: f32, rb: f32) -> f32 {
  let rba: f32 = rb - ra;
  let baba: f32 = max(dot(b - a, b - a), 1e-12);
  let papa: f32 = dot(p - a, p - a);
  let paba: f32 = dot(p - a, b - a) / baba;
  let x: f32 = sqrt(max(papa - paba * paba * baba, 0.0));
  let cax: f32 = max(0.0, x - select(rb, ra, paba < 0.5));
  let cay: f32 = abs(paba - 0.5) - 0.5;
  let k: f32 = rba * rba + baba;
  let f: f32 = clamp((rba * (x - ra) + paba * baba) / k, 0.0, 1.0);
  let cbx: f32 = x - ra - f * rba;
  let cby: f32 = paba - f;
  let s: f32 = select(1.0, -1.0, cbx < 0.0 && cay < 0.0);
  return s * sqrt(min(cax * cax + cay * cay * baba, cbx * cbx + cby * cby * baba));
}`);

export const cappedConeSegment = primitive3d({
  kind: 'cappedConeSegment',
  label: 'Capped cone (two points)',
  description: 'A cone cut flat at two points, with a radius at each.',
  params: [
    pointParam('a', 'End A', [0, -0.4, 0], 'Centre of the first end.'),
    pointParam('b', 'End B', [0, 0.4, 0.2], 'Centre of the second end.'),
    lengthParam('radiusA', 'Radius at A', 0.4, 'Radius of the first end.'),
    lengthParam('radiusB', 'Radius at B', 0.1, 'Radius of the second end.'),
  ],
  exactness: 'exact',
  citation: iq('sdCappedCone (arbitrary)'),
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('radiusA'), ctx.param('radiusB')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b')], Math.max(num(p, 'radiusA'), num(p, 'radiusB'))),
});
