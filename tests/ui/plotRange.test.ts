import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { axisRange } from '../../src/ui/plots';

const sane = ([lo, hi]: [number, number]) => Number.isFinite(lo) && Number.isFinite(hi) && lo < hi;

describe('axisRange', () => {
  it('for any doubles, is finite with lo < hi and holds every finite value', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double()),
        fc.record({ pad: fc.double({ min: 0, max: 1, noNaN: true }), grow: fc.constantFrom('around', 'up') }),
        (values, options) => {
          const range = axisRange([values], options);
          expect(sane(range)).toBe(true);
          for (const value of values.filter(Number.isFinite)) {
            expect(value).toBeGreaterThanOrEqual(range[0]);
            expect(value).toBeLessThanOrEqual(range[1]);
          }
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('on a log axis, for any doubles, is finite with lo < hi and holds the decade of every positive value', () => {
    fc.assert(
      fc.property(fc.array(fc.double()), (values) => {
        const range = axisRange([values], { log: true });
        expect(sane(range)).toBe(true);
        for (const value of values.filter((v) => v > 0 && Number.isFinite(v))) {
          expect(Math.log10(value)).toBeGreaterThanOrEqual(range[0]);
          expect(Math.log10(value)).toBeLessThanOrEqual(range[1]);
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('gives subnormal values (a plate probe far from its heat) the absolute floor, not a span of 1e-320', () => {
    const probe = [0, 1e-320, 3e-318, 5e-324, 2e-310];
    const [lo, hi] = axisRange([probe]);
    expect(hi - lo).toBeCloseTo(1e-9, 20);
    // Plotly's scale factor is the data area's pixels over the span: it must be finite.
    expect(Number.isFinite(300 / (hi - lo))).toBe(true);
  });

  it('draws round-off at 1e-13 around a value of order one as a flat line', () => {
    const angle = Array.from({ length: 100 }, (_, i) => 0.5236 + (i % 7) * 1e-13);
    const [lo, hi] = axisRange([angle]);
    // The round-off fills under a millionth of the axis.
    expect((7e-13 / (hi - lo)) * 1e6).toBeLessThan(2);
    expect(lo).toBeLessThan(0.5236);
    expect(hi).toBeGreaterThan(0.5236 + 6e-13);
  });

  it('draws round-off at 1e-13 around zero (a frequency deviation before a fault) as a flat line', () => {
    const [lo, hi] = axisRange([[0, 1e-13, -2e-13, 0]]);
    expect(hi - lo).toBeGreaterThanOrEqual(1e-9);
  });

  it('gives values that are all exactly zero (no solver iterations yet) a unit span, not ±5e-10', () => {
    expect(axisRange([[0, 0, -0, 0]])).toEqual([-0.5, 0.5]);
  });

  it('keeps a real spread as it is, padded by the given fraction', () => {
    expect(axisRange([[1, 3]])).toEqual([1, 3]);
    const [lo, hi] = axisRange([[1, 3]], { pad: 0.1 });
    expect(lo).toBeCloseTo(0.8, 12);
    expect(hi).toBeCloseTo(3.2, 12);
  });

  it('leaves out NaN and ±∞, and reads every series', () => {
    expect(
      axisRange([
        [Number.NaN, 2, Number.POSITIVE_INFINITY],
        [Number.NEGATIVE_INFINITY, 4],
      ]),
    ).toEqual([2, 4]);
  });

  it('gives an empty or all-unplottable axis a unit range', () => {
    expect(axisRange([])).toEqual([0, 1]);
    expect(axisRange([[Number.NaN, Number.POSITIVE_INFINITY]])).toEqual([0, 1]);
    expect(axisRange([[0, -3]], { log: true })).toEqual([0, 1]);
  });

  it('widens a single time upwards from it, so a run at t = 0 is shown over its first seconds', () => {
    expect(axisRange([[0]], { grow: 'up', minSpan: 1 })).toEqual([0, 1]);
  });

  it('spans at least a decade on a log axis and at least a millionth of the values on a linear one', () => {
    expect(axisRange([[1e-12, 1e-12]], { log: true })).toEqual([-12.5, -11.5]);
    const [lo, hi] = axisRange([[1e6]]);
    expect(hi - lo).toBeCloseTo(1, 6);
  });

  it('spans at least the share of the values asked for: a periodic orbit’s Poincaré points stay one dot', () => {
    // Points that agree to 1e-9 (the integration's accuracy), around 1.3: shown over 2 % of the largest.
    const [lo, hi] = axisRange([[1.3, 1.3 + 1e-9, 1.3 - 1e-9]], { relativeSpan: 0.02 });
    expect(hi - lo).toBeCloseTo(0.02 * (1.3 + 1e-9), 14);
    expect(lo).toBeLessThan(1.3 - 1e-9);
    // A spread wider than that is shown as it is.
    expect(axisRange([[1, 2]], { relativeSpan: 0.02 })).toEqual([1, 2]);
  });

  it('stays finite at the ends of the doubles', () => {
    for (const values of [[Number.MAX_VALUE], [-Number.MAX_VALUE, Number.MAX_VALUE], [Number.MIN_VALUE]])
      for (const grow of ['around', 'up'] as const) expect(sane(axisRange([values], { grow, pad: 0.5 }))).toBe(true);
  });
});
