import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultParams } from '../../src/core/params';
import { WindowAccumulator, runSweepJob, sweepValues } from '../../src/engine/sweep';
import { findModel } from '../../src/models/registry';

/** The statistics of the values, as the accumulator gives them. */
function statisticsOf(values: readonly number[]) {
  const window = new WindowAccumulator();
  for (const value of values) window.add(value);
  return window.result();
}

/** Finite doubles up to 1e150 (their squares stay finite), with constants and near-constants among them. */
const sample = fc.oneof(
  fc.double({ min: -1e150, max: 1e150, noNaN: true, noDefaultInfinity: true }),
  fc.constantFrom(0.1, -0.1, 1 / 3, 1e-300, 5e-324, 0, -0),
);
const samples = fc.oneof(
  fc.array(sample, { minLength: 1, maxLength: 200 }),
  // One value many times: the sums round, and the mean must still not leave [min, max].
  fc.tuple(sample, fc.integer({ min: 1, max: 1000 })).map(([value, count]) => Array<number>(count).fill(value)),
);

describe('sweep statistics over a window', () => {
  it('hold min ≤ mean ≤ max and mean² ≤ rms² for any samples, with max and min the extremes', () => {
    fc.assert(
      fc.property(samples, (values) => {
        const { mean, rms, max, min, spread, samples: count } = statisticsOf(values);
        expect(count).toBe(values.length);
        // Equal as numbers (0 and −0 are the same extreme).
        expect(max === Math.max(...values), `max ${max}`).toBe(true);
        expect(min === Math.min(...values), `min ${min}`).toBe(true);
        expect(min).toBeLessThanOrEqual(mean);
        expect(mean).toBeLessThanOrEqual(max);
        expect(mean * mean).toBeLessThanOrEqual(rms * rms);
        expect(spread).toBeGreaterThanOrEqual(0);
      }),
      { numRuns: 2000 },
    );
  });

  it('is exact where the sums are: 1, 2, 3, 4', () => {
    expect(statisticsOf([1, 2, 3, 4])).toEqual({
      mean: 2.5,
      spread: Math.sqrt(1.25),
      rms: Math.sqrt(7.5),
      max: 4,
      min: 1,
      samples: 4,
    });
  });

  it('is NaN for an empty window, never a number made up', () => {
    const empty = statisticsOf([]);
    expect(empty.samples).toBe(0);
    for (const value of [empty.mean, empty.spread, empty.rms, empty.max, empty.min]) expect(value).toBeNaN();
  });

  it('hold the same order for the runs of a sweep: a driven, damped pendulum at random settings', () => {
    const pendulum = findModel('pendulum')!;
    fc.assert(
      fc.property(
        fc.record({
          A: fc.double({ min: 0, max: 20, noNaN: true }),
          Omega: fc.double({ min: 0.1, max: 10, noNaN: true }),
          alpha: fc.double({ min: 0, max: 2, noNaN: true }),
          theta0: fc.double({ min: -3, max: 3, noNaN: true }),
        }),
        (drive) => {
          const outcome = runSweepJob(pendulum, {
            modelId: 'pendulum',
            params: { ...defaultParams(pendulum.params), ...drive },
            solver: null,
            tEnd: 10,
            from: 5,
            every: 0.01,
            observable: 'E',
          });
          expect(outcome.status).toBe('completed');
          expect(outcome.samples).toBe(501);
          expect(outcome.min).toBeLessThanOrEqual(outcome.mean);
          expect(outcome.mean).toBeLessThanOrEqual(outcome.max);
          expect(outcome.mean ** 2).toBeLessThanOrEqual(outcome.rms ** 2);
        },
      ),
      { numRuns: 20 },
    );
  });
});

describe('sweepValues', () => {
  it('steps evenly from end to end, each value the decimal meant (0.3, not 0.1 + 2·0.1)', () => {
    expect(sweepValues('number', 0.1, 0.8, 8)).toEqual([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8]);
    expect(sweepValues('number', 5, 60, 111)[1]).toBe(5.5);
    // Ends are kept to the bit, whatever their digits.
    expect(sweepValues('number', Math.PI, Math.E, 3)).toEqual(
      [Math.PI, (Math.PI + Math.E) / 2, Math.E].map((v, i) => (i === 1 ? Number(v.toPrecision(15)) : v)),
    );
  });

  it('gives whole numbers for an integer parameter', () => {
    expect(sweepValues('integer', 1, 10, 4)).toEqual([1, 4, 7, 10]);
  });
});
