import { iq, num, primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, offsetParam } from '../params.ts';

const helper = wgslHelper('The part of a sphere of radius r above the plane y = h (exact).', `
fn sdCutSphere(p: vec3f, r: f32, h0: f32) -> f32 {
  let h: f32 = clamp(h0, -r, r);
  let w: f32 = sqrt(max(r * r - h * h, 0.0));
  let q: vec2f = vec2f(length(p.xz), p.y);
  let s: f32 = max((h - r) * q.x * q.x + w * w * (h + r - 2.0 * q.y), h * q.x - w * q.y);
  if (s < 0.0) {
    return length(q) - r;
  }
  if (q.x < w) {
    return h - q.y;
  }
  return length(q - vec2f(w, h));
}`);

export const cutSphere = primitive3d({
  kind: 'cutSphere',
  label: 'Cut sphere',
  description: 'The cap of a ball above a flat cut: everything below the cut height is removed.',
  params: [
    lengthParam('radius', 'Radius', 0.5, 'Radius of the ball.'),
    offsetParam('cutHeight', 'Cut height', -0.2, 'Height of the cut plane (between -radius and radius); the ball above it remains.', [-1, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdCutSphere'),
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('cutHeight')],
  bounds: (p) => { const r = num(p, 'radius'); return { min: [-r, Math.max(-r, Math.min(r, num(p, 'cutHeight'))), -r], max: [r, r, r] }; },
});
