import { describe, expect, it } from 'vitest';
import type { ParamSpec } from '../../src/core/model';
import {
  ParamError,
  assignParams,
  conformParams,
  decimalCommaAsPoint,
  modelDefaults,
  parseNumber,
  parseParam,
  shortValue,
} from '../../src/core/params';
import { runCommand } from '../../src/cli/commands';
import { findModel } from '../../src/models/registry';
import { parseQuery } from '../../src/store/urlState';

describe('parseNumber: the one reading of a typed number', () => {
  it.each([
    ['2', 2],
    ['-2.5', -2.5],
    ['+0.5', 0.5],
    ['.5', 0.5],
    ['5.', 5],
    ['1e-3', 1e-3],
    ['2.5E+4', 2.5e4],
    [' 7 ', 7],
    ['1e308', 1e308],
  ])('reads %j as %d', (text, value) => expect(parseNumber(text)).toBe(value));

  it.each([
    '0x2',
    '0b11',
    '0o7',
    'Infinity',
    '-Infinity',
    'NaN',
    '',
    ' ',
    '1e',
    'e3',
    '1_000',
    '1,5',
    '2x',
    '1e999',
    '--1',
    '١',
  ])('refuses %j', (text) => expect(parseNumber(text)).toBeNaN());
});

describe('parseParam', () => {
  const spec: ParamSpec = { name: 'omega', label: 'ω', unit: 'rad/s', kind: 'number', min: 0, max: 5, default: 1 };

  it('names the parameter, the value and what is allowed, with a word on notation where it matters', () => {
    expect(() => parseParam(spec, '0x2')).toThrow(
      new ParamError('omega', '0x2', 'a number from 0 to 5 rad/s, written in decimal or scientific notation'),
    );
    expect(() => parseParam(spec, 'fast')).toThrow(
      'omega=fast is not allowed: omega must be a number from 0 to 5 rad/s',
    );
    expect(parseParam(spec, '2e0')).toBe(2);
  });

  it('cuts a long value short, keeping its start and giving its length', () => {
    expect(shortValue('x'.repeat(40))).toBe('x'.repeat(40));
    expect(shortValue('x'.repeat(41))).toBe(`${'x'.repeat(40)}… (41 characters)`);
    expect(() => parseParam(spec, '1'.repeat(100_000))).toThrow(
      `omega=${'1'.repeat(40)}… (100000 characters) is not allowed`,
    );
  });
});

describe('a decimal comma', () => {
  const spec: ParamSpec = { name: 'L', label: 'L', unit: 'm', kind: 'number', min: 0.1, max: 5, default: 1 };

  it.each([
    ['2,5', '2.5'],
    [' -0,01 ', '-0.01'],
    ['1,5e3', '1.5e3'],
    [',5', '.5'],
  ])('is refused with the number as it reads with a point: %j', (raw, withPoint) => {
    expect(decimalCommaAsPoint(raw)).toBe(withPoint);
    expect(() => parseParam(spec, raw)).toThrow(
      new ParamError('L', raw, `a number from 0.1 to 5 m, written with a decimal point (use ${withPoint})`),
    );
  });

  it.each(['1,000,5', 'a,b', '2.5', '2,5,'])('gives no comma hint where a point would not help: %j', (raw) =>
    expect(decimalCommaAsPoint(raw)).toBeNull(),
  );

  it('is refused even when the number it means is out of range, with the point-form hint', () =>
    expect(() => parseParam(spec, '7,5')).toThrow(
      'L must be a number from 0.1 to 5 m, written with a decimal point (use 7.5)',
    ));
});

describe('a decimal comma at the boundaries that stay strict', () => {
  it('is refused in the URL with the hint, and the default stands', () => {
    const { state, errors } = parseQuery('?model=pendulum&L=2%2C5', findModel);
    expect(state!.params.L).toBe(1);
    expect(errors).toEqual([
      'L=2,5 is not allowed: L must be a number from 0.1 to 5 m, written with a decimal point (use 2.5)',
    ]);
  });

  it('is refused on the command line, in --set and in a number flag, with the hint', () => {
    const set = runCommand(['run', 'pendulum', '--set', 'L=2,5']);
    expect(set.code).toBe(2);
    expect(set.stderr).toContain('written with a decimal point (use 2.5)');
    const flag = runCommand(['run', 'pendulum', '--t-end', '2,5']);
    expect(flag.code).toBe(2);
    expect(flag.stderr).toContain(
      '--t-end=2,5 is not allowed: --t-end must be a finite number ≥ 0, written with a decimal point (use 2.5)',
    );
  });
});

describe('parameters that exist for some values of others (paramsFor)', () => {
  // A toy network: `species` lists names, and each brings a concentration c0_<name>.
  const speciesSpec = (name: string, first: boolean): ParamSpec => ({
    name: `c0_${name}`,
    label: `c0 of ${name}`,
    unit: 'mol/m³',
    kind: 'number',
    min: 0,
    max: 10,
    default: first ? 1 : 0,
  });
  const listSpec: ParamSpec = {
    name: 'species',
    label: 'species',
    unit: '',
    kind: 'text',
    default: 'A B',
    check: (text) => (/^[A-Z]( [A-Z])*$/.test(text) ? null : 'column 1: expected capital letters, one space apart'),
  };
  const model = {
    params: [listSpec],
    paramsFor: (values: Record<string, unknown>) => [
      listSpec,
      ...String(values.species)
        .split(' ')
        .map((name, i) => speciesSpec(name, i === 0)),
    ],
  };

  it('gives the defaults of every parameter the values call for', () =>
    expect(modelDefaults(model)).toEqual({ species: 'A B', c0_A: 1, c0_B: 0 }));

  it('reads the dependent values after the ones they depend on, whatever their order, and reports in the given order', () => {
    const { params, problems } = assignParams(model, modelDefaults(model), [
      ['c0_C', '2'],
      ['c0_Q', '1'],
      ['species', 'A C'],
      ['c0_A', '11'],
    ]);
    expect(params).toEqual({ species: 'A C', c0_A: 1, c0_C: 2 });
    expect(problems.map((problem) => [problem.at, problem.kind])).toEqual([
      [1, 'unknown'],
      [3, 'refused'],
    ]);
    expect(problems[0]).toMatchObject({ name: 'c0_Q', known: ['species', 'c0_A', 'c0_C'] });
  });

  it('keeps what persists, gives new names their default and drops what is gone', () =>
    expect(conformParams(model, { species: 'B C', c0_A: 3, c0_B: 4 })).toEqual({ species: 'B C', c0_B: 4, c0_C: 0 }));

  it('refuses text its check refuses, with the reason instead of a range', () =>
    expect(() => parseParam(listSpec, 'a b')).toThrow(
      new ParamError('species', 'a b', 'text', 'column 1: expected capital letters, one space apart'),
    ));
});
