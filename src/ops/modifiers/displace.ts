import { intParam, lengthParam, sizeParam } from '../params.ts';
import type { EnumParam } from '../types.ts';
import { grow, modifier, only3d } from './define.ts';
import { simplexNoise, valueNoise } from './noise.ts';

const noiseParam: EnumParam = {
  name: 'noise', label: 'Noise', type: 'enum', structural: true, default: 'simplex',
  help: 'Simplex noise is smoother and less blocky; value noise is cheaper.',
  options: [{ value: 'simplex', label: 'Simplex' }, { value: 'value', label: 'Value' }],
};

export const displace = modifier({
  kind: 'displace',
  category: 'modifier',
  label: 'Displace',
  description: 'Roughens the surface with fractal noise.',
  params: [
    lengthParam('amplitude', 'Amplitude', 0.05, 'Largest push of the first octave, in scene units.', [0, 0.3]),
    { ...sizeParam('frequency', 'Frequency', 4, 'Bumps per unit length in the first octave.', [0.1, 20]), unit: 'none' },
    intParam('octaves', 'Octaves', 3, 1, 8, 'Layers of noise, each twice the frequency and half the amplitude.'),
    noiseParam,
  ],
  exactness: 'approximate',
  exactnessNote: 'the field is stretched by about amplitude x frequency; keep that product small',
  citation: 'Fractal Brownian motion of value or simplex noise added to the distance (Quilez, "distance functions", opDisplace)',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => {
    const fn = ctx.option('noise') === 'value' ? valueNoise : simplexNoise;
    ctx.require(fn);
    const octaves = ctx.option('octaves') as number;
    const terms = Array.from({ length: octaves }, (_, i) =>
      `n = n + ${(0.5 ** i).toFixed(6)} * ${fn.name}(p * frequency * ${(2 ** i).toFixed(1)} + ${(i * 17.3).toFixed(1)});`);
    return `var s: Sample = ${ctx.inner}(p);\nvar n: f32 = 0.0;\n${terms.join('\n')}\ns.d = s.d + amplitude * n;\nreturn s;`;
  },
  bounds: (p, b) => grow(b, 2.4 * (p.amplitude as number)),
});
