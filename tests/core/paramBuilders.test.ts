import { describe, expect, it } from 'vitest';
import type { OdeModel, ParamSpec } from '../../src/core/model';
import { type ParamsOf, choice, defineParams, int, num, text } from '../../src/core/paramBuilders';
import { applyPreset, defaultParams, parseParam } from '../../src/core/params';
import { stateBlocks, stateLayout } from '../../src/core/stateLayout';
import { kuramoto, kuramotoParams } from '../../src/models/kuramoto/model';
import { type PulleyParams, pulleyChaos } from '../../src/models/pulley-chaos/model';

/** The Kuramoto model's parameters as they were written out by hand before the builders. */
const KURAMOTO_SPECS = [
  {
    name: 'N',
    label: 'oscillators N',
    unit: '',
    kind: 'integer',
    min: 2,
    max: 100000,
    default: 200,
    scale: 'log',
    group: 'physical',
  },
  { name: 'K', label: 'coupling K', unit: 'rad/s', kind: 'number', min: 0, max: 10, default: 1, group: 'physical' },
  {
    name: 'dist',
    label: 'frequency distribution',
    unit: '',
    kind: 'choice',
    choices: ['uniform', 'normal', 'lorentzian'],
    default: 'lorentzian',
    group: 'physical',
  },
  { name: 'gamma', label: 'spread γ', unit: 'rad/s', kind: 'number', min: 0, max: 5, default: 0.5, group: 'physical' },
  {
    name: 'coupling',
    label: 'coupling',
    unit: '',
    kind: 'choice',
    choices: ['all', 'ring'],
    default: 'all',
    group: 'physical',
  },
  {
    name: 'k_neighbors',
    label: 'neighbours each side k',
    unit: '',
    kind: 'integer',
    min: 1,
    max: 1000,
    default: 10,
    scale: 'log',
    group: 'physical',
  },
  { name: 'M', label: 'inertia M', unit: 's', kind: 'number', min: 0, max: 10, default: 0, group: 'physical' },
  {
    name: 'sampling',
    label: 'frequency sampling',
    unit: '',
    kind: 'choice',
    choices: ['random', 'quantile'],
    default: 'random',
    group: 'initial',
  },
  {
    name: 'seed',
    label: 'random seed',
    unit: '',
    kind: 'integer',
    min: 1,
    max: 2147483647,
    default: 1,
    slider: false,
    group: 'initial',
  },
];

const withoutRelevance = (specs: readonly ParamSpec[]) => specs.map(({ relevantWhen: _, ...data }) => data);

describe('parameter builders', () => {
  it('derive the Kuramoto specs exactly as they were written by hand, in order', () => {
    expect(withoutRelevance(kuramoto.params)).toStrictEqual(KURAMOTO_SPECS);
    expect(kuramoto.params.filter((spec) => spec.relevantWhen).map((spec) => spec.name)).toEqual(['k_neighbors']);
  });

  it('attach each relevance to its parameter, reading the typed values', () => {
    const kNeighbors = kuramoto.params.find((spec) => spec.name === 'k_neighbors')!;
    expect(kNeighbors.relevantWhen!({ ...kuramotoParams.defaults, coupling: 'ring' })).toBe(true);
    expect(kNeighbors.relevantWhen!({ ...kuramotoParams.defaults, coupling: 'all' })).toBe(false);
  });

  it('give a typed record of the defaults equal to the one validation builds from the specs', () => {
    expect(kuramotoParams.defaults).toStrictEqual(defaultParams(kuramoto.params));
    expect(kuramotoParams.defaults.dist).toBe('lorentzian');
  });

  it('build every kind, with the unit empty unless given', () => {
    const { specs } = defineParams({
      rate: num({ label: 'rate', unit: '1/s', min: 0, max: 2, default: 1 }),
      count: int({ label: 'count', min: 1, max: 9, default: 3 }),
      method: choice(['a', 'b'] as const, { label: 'method', default: 'b' }),
      note: text({ label: 'note', default: 'x' }),
    });
    expect(specs.map((spec) => [spec.name, spec.kind, spec.unit])).toEqual([
      ['rate', 'number', '1/s'],
      ['count', 'integer', ''],
      ['method', 'choice', ''],
      ['note', 'text', ''],
    ]);
    // The derived specs are the ones validation reads.
    expect(() => parseParam(specs[1]!, '2.5')).toThrow(/count=2\.5 .*whole number from 1 to 9/);
    expect(() => parseParam(specs[2]!, 'c')).toThrow(/one of a, b/);
  });

  it('apply a preset to the typed record', () => {
    const complex = applyPreset(
      pulleyChaos.params,
      pulleyChaos.presets.find((preset) => preset.name === 'complex')!,
    );
    expect(complex).toStrictEqual({ omega: 1, x1: 1.6, x2: -0.4, v1: 0, v2: 0 });
  });

  it('make a misspelt name a compile error (checked by tsc, these functions never run)', () => {
    const reads = (p: PulleyParams) => {
      // @ts-expect-error no parameter omgea
      void p.omgea;
    };
    const presets: OdeModel<PulleyParams>['presets'] = [
      // @ts-expect-error a preset sets only declared parameters
      { name: 'bad', label: 'bad', values: { x3: 1 } },
      // @ts-expect-error and with values of their type
      { name: 'bad', label: 'bad', values: { x1: 'far' } },
    ];
    const badDefault = () =>
      // @ts-expect-error a choice's default is one of its choices
      defineParams({ method: choice(['a', 'b'] as const, { label: 'method', default: 'c' }) });
    const badRelevance = () =>
      defineParams(
        {
          method: choice(['a', 'b'] as const, { label: 'method', default: 'a' }),
          step: num({ label: 'step', min: 0, max: 1, default: 0.1 }),
        },
        // @ts-expect-error relevance names declared parameters and compares with their choices
        { step: (p) => p.methd === 'a' },
      );
    type Method = ParamsOf<ReturnType<typeof badRelevance>>['method'];
    const method: Method = 'b';
    expect([typeof reads, presets.length, typeof badDefault, method]).toEqual(['function', 2, 'function', 'b']);
  });
});

describe('state layouts', () => {
  it('name each offset of a fixed state', () => {
    const at = stateLayout(['x', 'y', 'vx', 'vy']);
    expect([at.x, at.y, at.vx, at.vy]).toEqual([0, 1, 2, 3]);
    // @ts-expect-error no state named z
    expect(at.z).toBeUndefined();
  });

  it('lay out equal blocks, name their elements and view into them', () => {
    const layout = stateBlocks(['delta', 'domega'], 3);
    expect(layout.offset).toEqual({ delta: 0, domega: 3 });
    expect(layout.names).toEqual(['delta_1', 'delta_2', 'delta_3', 'domega_1', 'domega_2', 'domega_3']);
    const state = Float64Array.of(1, 2, 3, 4, 5, 6);
    const rates = layout.block(state, 'domega');
    expect(Array.from(rates)).toEqual([4, 5, 6]);
    rates[0] = 9;
    expect(state[3]).toBe(9);
  });
});
