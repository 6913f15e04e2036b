import { intParam, lengthParam, sizeParam } from '../params.ts';
import type { EnumParam } from '../types.ts';
import { grow, modifier, only3d } from './define.ts';
import { simplexNoise, valueNoise } from './noise.ts';

const noiseParam: EnumParam = {
  name: 'noise', label: 'Noise', type: 'enum', structural: true, default: 'simplex',
  help: 'Simplex noise is smoother and less blocky; value noise is cheaper.',
  options: [{ value: 'simplex', label: 'Simplex' }, { value: 'value', label: 'Value' }],
};

/** Largest slope of one octave of each noise at frequency 1, with a margin (the CPU reference measures 5.2 and 2.95). */
export const NOISE_SLOPE = { simplex: 6, value: 3 } as const;
/** Largest magnitude of one octave of each noise (measured: 1.157 and 0.993). */
export const NOISE_PEAK = { simplex: 1.2, value: 1 } as const;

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
  // The noise changes by at most NOISE_SLOPE per unit at frequency 1 (measured on the CPU reference,
  // tests/ops/claims.test.ts), so the displaced field is (1 + amplitude x octaves x frequency x slope)-
  // Lipschitz: divided by that, it is a bound. And since the push is at most amplitude x the octaves'
  // sum of NOISE_PEAK, the undisplaced distance less that is a bound as well, the better one away from the
  // surface: the shell where the steps shorten is only as thick as the bumps.
  exactness: 'bound',
  exactnessNote: 'divided by the noise\'s largest slope, so it is a bound; steps shorten within the bumps\' height of the surface',
  citation: 'Fractal Brownian motion of value or simplex noise added to the distance (Quilez, "distance functions", opDisplace)',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => {
    const fn = ctx.option('noise') === 'value' ? valueNoise : simplexNoise;
    ctx.require(fn);
    const octaves = ctx.option('octaves') as number;
    const terms = Array.from({ length: octaves }, (_, i) =>
      `n = n + ${(0.5 ** i).toFixed(6)} * ${fn.name}(p * frequency * ${(2 ** i).toFixed(1)} + ${(i * 17.3).toFixed(1)});`);
    const value = ctx.option('noise') === 'value';
    const slope = (value ? NOISE_SLOPE.value : NOISE_SLOPE.simplex).toFixed(1);
    const peak = ((value ? NOISE_PEAK.value : NOISE_PEAK.simplex) * 2 * (1 - 0.5 ** octaves)).toFixed(4);
    return `var s: Sample = ${ctx.inner}(p);
var n: f32 = 0.0;
${terms.join('\n')}
let base: f32 = s.d;
let push: f32 = amplitude * ${peak};
let bounded: f32 = (base + amplitude * n) / (1.0 + amplitude * ${octaves.toFixed(1)} * frequency * ${slope});
s.d = select(min(bounded, base + push), max(bounded, base - push), base + amplitude * n > 0.0);
return s;`;
  },
  bounds: (p, b) => grow(b, 2.4 * (p.amplitude as number)),
});
