import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { ParamSpec } from '../../src/core/model';
import { parseParam } from '../../src/core/params';
import { solverSpecs, speedSpec } from '../../src/core/solverSettings';
import { entries } from '../../src/models/registry';
import { type SliderScale, sliderScale } from '../../src/ui/sliderScale';

interface Surveyed {
  readonly where: string;
  readonly spec: ParamSpec;
  /** The values a reader is sent to: the default and every preset's. */
  readonly interesting: readonly number[];
}

/** Every numeric parameter of every model, and the solver's and speed's settings, with the values that matter. */
const surveyed: readonly Surveyed[] = [
  ...entries.flatMap(({ model }) =>
    model.params
      .filter((spec) => spec.kind === 'number' || spec.kind === 'integer')
      .map((spec) => {
        const values = new Set<number>([spec.default as number]);
        for (const preset of model.presets) {
          const value = (preset.values as Record<string, unknown>)[spec.name];
          if (typeof value === 'number') values.add(value);
        }
        return { where: `${model.id}.${spec.name}`, spec, interesting: [...values] };
      }),
  ),
  ...[...solverSpecs, speedSpec]
    .filter((spec) => spec.kind === 'number')
    .map((spec) => ({ where: `solver.${spec.name}`, spec, interesting: [spec.default as number] })),
];
const withSlider = surveyed.filter(({ spec }) => spec.slider !== false);
const scaleOf = (spec: ParamSpec): SliderScale => sliderScale(spec)!;
/** The value one position above or below where `value` shows. */
const neighbour = (scale: SliderScale, value: number, direction: 1 | -1) =>
  scale.fromPosition(Math.min(scale.positions, Math.max(0, scale.toPosition(value) + direction)));

describe('the survey of every slider in the registry', () => {
  it('covers every model', () =>
    expect(new Set(surveyed.map(({ where }) => where.split('.')[0]))).toEqual(
      new Set([...entries.map(({ model }) => model.id), 'solver']),
    ));

  it.each(withSlider)('$where: a range over more than three decades with a positive min is log', ({ spec }) => {
    if (spec.min! > 0 && spec.max! / spec.min! > 1e3) expect(spec.scale).toBe('log');
  });

  it.each(withSlider)(
    '$where: a linear range is no more than a thousand times its smallest value that matters (else log, with a floor where it holds 0)',
    ({ spec, interesting }) => {
      const magnitudes = interesting.filter((value) => value !== 0).map(Math.abs);
      if (spec.scale === 'log' || magnitudes.length === 0) return;
      expect(spec.max! - spec.min!).toBeLessThanOrEqual(1e3 * Math.min(...magnitudes));
    },
  );

  it.each(withSlider)(
    '$where: the default and every preset value are on the slider (0 exactly, others within half the largest step allowed below, 1.25 %)',
    ({ spec, interesting }) => {
      const scale = scaleOf(spec);
      for (const value of interesting) {
        const reached = scale.fromPosition(scale.toPosition(value));
        if (value === 0) expect(reached).toBe(0);
        else expect(Math.abs(reached - value)).toBeLessThanOrEqual(0.0125 * Math.abs(value));
      }
    },
  );

  it.each(withSlider)(
    '$where: one step of the slider next to a value that matters moves it by at most 2.5 % of the value or 0.1 % of the range',
    ({ spec, interesting }) => {
      const scale = scaleOf(spec);
      const span = spec.max! - spec.min!;
      for (const value of interesting.filter((v) => v !== 0)) {
        const step = Math.max(
          Math.abs(neighbour(scale, value, 1) - scale.fromPosition(scale.toPosition(value))),
          Math.abs(neighbour(scale, value, -1) - scale.fromPosition(scale.toPosition(value))),
        );
        // An integer cannot step by less than 1; a linear slider steps by a thousandth of its range.
        const allowed = Math.max(
          0.025 * Math.abs(value),
          spec.kind === 'integer' ? 1 : 0,
          spec.scale === 'log' ? 0 : 1e-3 * span,
        );
        expect(step).toBeLessThanOrEqual(allowed * (1 + 1e-9));
      }
    },
  );

  it('a seed has a number field alone: a slider over 2³¹ seeds means nothing', () => {
    const seed = surveyed.find(({ where }) => where === 'kuramoto.seed')!;
    expect(seed.spec.slider).toBe(false);
    expect(sliderScale(seed.spec)).toBeNull();
  });
});

describe('the critical-clearing exercise on the power grid', () => {
  const grid = entries.find(({ model }) => model.id === 'power-grid')!.model;
  const spec = (name: string) => grid.params.find((p) => p.name === name)!;

  it.each(['t_fault', 't_clear'])(
    '%s reaches every hundredth of a second from 1 s to 10 s, and 1.3 s ± 0.01 s',
    (name) => {
      const scale = scaleOf(spec(name));
      for (let hundredths = 100; hundredths <= 1000; hundredths++) {
        const value = hundredths / 100;
        expect(scale.fromPosition(scale.toPosition(value))).toBe(value);
      }
      const near = scale.fromPosition(scale.toPosition(1.3));
      expect(Math.abs(near - 1.3)).toBeLessThanOrEqual(0.01);
    },
  );

  it('reaches the presets either side of the critical time exactly: cleared at 2.29 s and 2.34 s', () => {
    const scale = scaleOf(spec('t_clear'));
    for (const value of [2.29, 2.34, 1, 0, 10000]) expect(scale.fromPosition(scale.toPosition(value))).toBe(value);
  });
});

describe('slider positions and values, for every slider in the registry (fast-check)', () => {
  const anySlider = fc.constantFrom(...withSlider.map(({ spec }) => spec));

  it('every position gives a value inside the range that parseParam accepts, shown back at a position that gives it again', () => {
    fc.assert(
      fc.property(
        anySlider.chain((spec) => fc.tuple(fc.constant(spec), fc.integer({ min: 0, max: scaleOf(spec).positions }))),
        ([spec, position]) => {
          const scale = scaleOf(spec);
          const value = scale.fromPosition(position);
          expect(value).toBeGreaterThanOrEqual(spec.min!);
          expect(value).toBeLessThanOrEqual(spec.max!);
          expect(parseParam(spec, String(value))).toBe(value);
          const shown = scale.toPosition(value);
          expect(Number.isInteger(shown)).toBe(true);
          expect(scale.fromPosition(shown)).toBe(value);
          // A value that is not an integer's duplicate is shown at its own position.
          if (spec.kind === 'number') expect(shown).toBe(position);
        },
      ),
      { numRuns: 5000 },
    );
  });

  it('the ends of the track are the ends of the range, and positions rise with the value', () => {
    for (const { spec } of withSlider) {
      const scale = scaleOf(spec);
      expect(scale.fromPosition(0)).toBe(spec.min);
      expect(scale.fromPosition(scale.positions)).toBe(spec.max);
      for (let position = 1; position <= scale.positions; position++)
        expect(scale.fromPosition(position)).toBeGreaterThanOrEqual(scale.fromPosition(position - 1));
    }
  });

  it('any value in the range, typed into the field, is shown at a position on the track near it', () => {
    fc.assert(
      fc.property(
        anySlider.chain((spec) =>
          fc.tuple(
            fc.constant(spec),
            fc.double({ min: spec.min!, max: spec.max!, noNaN: true, noDefaultInfinity: true }),
          ),
        ),
        ([spec, typed]) => {
          const scale = scaleOf(spec);
          const position = scale.toPosition(typed);
          expect(Number.isInteger(position)).toBe(true);
          expect(position).toBeGreaterThanOrEqual(0);
          expect(position).toBeLessThanOrEqual(scale.positions);
          // The value shown lies between the values of the positions either side.
          const below = scale.fromPosition(Math.max(0, position - 1));
          const above = scale.fromPosition(Math.min(scale.positions, position + 1));
          expect(typed).toBeGreaterThanOrEqual(Math.min(below, spec.kind === 'integer' ? below - 1 : below));
          expect(typed).toBeLessThanOrEqual(spec.kind === 'integer' ? above + 1 : above);
        },
      ),
      { numRuns: 5000 },
    );
  });
});

describe('the log slider with zero', () => {
  const flux: ParamSpec = {
    name: 'q',
    label: 'q',
    unit: 'W/m²',
    kind: 'number',
    min: -1e6,
    max: 1e6,
    default: 0,
    scale: 'log',
    logFloor: 1,
  };

  it('has 0 in the middle, the magnitudes mirrored either side, three digits a decade', () => {
    const scale = scaleOf(flux);
    const zero = scale.toPosition(0);
    expect(scale.positions).toBe(2 * zero);
    expect(scale.fromPosition(zero)).toBe(0);
    expect(scale.fromPosition(zero + 1)).toBe(1);
    expect(scale.fromPosition(zero - 1)).toBe(-1);
    expect(scale.fromPosition(zero + 2)).toBe(1.01);
    expect(scale.fromPosition(scale.toPosition(-2500))).toBe(-2500);
    expect(scale.positions).toBe(2 * (6 * 900 + 1));
  });

  it('shows a value between 0 and the floor at the nearer of the two', () => {
    const scale = scaleOf(flux);
    expect(scale.fromPosition(scale.toPosition(0.4))).toBe(0);
    expect(scale.fromPosition(scale.toPosition(0.6))).toBe(1);
    expect(scale.fromPosition(scale.toPosition(-0.6))).toBe(-1);
  });

  it('refuses a range that holds 0 without a floor, naming the parameter', () => {
    expect(() => sliderScale({ ...flux, logFloor: undefined })).toThrow(
      'q: a log slider over a range that holds 0 needs a logFloor',
    );
  });
});
