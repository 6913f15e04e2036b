import { describe, expect, it } from 'vitest';
import { evaluateExpression } from '../../src/scene/index.ts';
import { parseNumber } from '../../src/ui/panels/fields.ts';

const value = (t: string) => {
  const r = evaluateExpression(t);
  if (!r.ok) throw new Error(`${t}: ${r.error}`);
  return r.value;
};
const error = (t: string) => {
  const r = evaluateExpression(t);
  if (r.ok) throw new Error(`${t} evaluated to ${r.value}`);
  return r.error;
};

describe('number-field expressions', () => {
  it('evaluates arithmetic with the usual precedence', () => {
    expect(value('2*0.5')).toBe(1);
    expect(value('0.25')).toBe(0.25);
    expect(value('-1.5e-3')).toBe(-0.0015);
    expect(value('1 + 2 * 3')).toBe(7);
    expect(value('(1 + 2) * 3')).toBe(9);
    expect(value('2^3^2')).toBe(512);
    expect(value('-2^2')).toBe(-4);
    expect(value('10 % 4 / 2')).toBe(1);
    expect(value('--3')).toBe(3);
  });

  it('knows pi, tau, e and a few functions', () => {
    expect(value('pi/4')).toBeCloseTo(Math.PI / 4, 12);
    expect(value('TAU')).toBeCloseTo(2 * Math.PI, 12);
    expect(value('sqrt(2)/2')).toBeCloseTo(Math.SQRT1_2, 12);
    expect(value('max(0.1, 0.3, 0.2)')).toBe(0.3);
    expect(value('min(1, abs(-0.5))')).toBe(0.5);
    expect(value('round(2.6) + floor(1.9) + ceil(0.1)')).toBe(5);
  });

  it('says what is wrong and where', () => {
    expect(error('2*')).toBe('the expression is incomplete');
    expect(error('2 3')).toBe('unexpected number 3 at character 3');
    expect(error('(1+2')).toBe('expected ")" at the end');
    expect(error('window')).toBe('unknown name "window" at character 1');
    expect(error('1/0')).toBe('the result is not a finite number');
    expect(error('sqrt(1, 2)')).toBe('sqrt takes 1 argument');
    expect(error('2 $ 3')).toBe('unexpected "$" at character 3');
    expect(error('  ')).toBe('empty');
  });

  it('is what number fields read: NaN for anything that is not a number', () => {
    expect(parseNumber('3*0.2')).toBeCloseTo(0.6, 12);
    expect(Number.isNaN(parseNumber('abc'))).toBe(true);
    expect(Number.isNaN(parseNumber(''))).toBe(true);
  });
});
