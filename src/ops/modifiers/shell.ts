import { lengthParam } from '../params.ts';
import type { EnumParam } from '../types.ts';
import { anyField, grow, modifier } from './define.ts';

const sideParam: EnumParam = {
  name: 'side', label: 'Side', type: 'enum', structural: true, default: 'inward',
  help: 'Where the wall goes: inside the surface (the outside stays where it was), outside it, or centred on it.',
  options: [{ value: 'inward', label: 'Inward' }, { value: 'outward', label: 'Outward' }, { value: 'centred', label: 'Centred' }],
};

/** The wall's distance, from the wrapped distance d and the thickness t. */
const wall: Record<string, string> = {
  inward: 'max(s.d, -s.d - thickness)',
  outward: 'max(-s.d, s.d - thickness)',
  centred: 'abs(s.d) - 0.5 * thickness',
};

export const shell = modifier({
  kind: 'shell',
  category: 'modifier',
  label: 'Shell',
  description: 'Hollows the shape to a wall of the given thickness, inside its surface, outside it or centred on it.',
  params: [
    lengthParam('thickness', 'Thickness', 0.05, 'Thickness of the wall.', [0, 0.5]),
    sideParam,
  ],
  exactness: 'bound',
  exactnessNote: 'exact for an exact child when centred (it is an onion of half the thickness)',
  citation: 'The shell of a distance field: max(d, -d - t) inward, max(-d, d - t) outward, |d| - t/2 centred',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => `var s: Sample = ${ctx.inner}(p);\ns.d = ${wall[ctx.option('side') as string]!};\nreturn s;`,
  bounds: (p, b) => {
    const t = p.thickness as number;
    return grow(b, p.side === 'outward' ? t : p.side === 'centred' ? t / 2 : 0);
  },
});
