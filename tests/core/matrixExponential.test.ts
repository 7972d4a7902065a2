import fc from 'fast-check';
import { expm, matrix, multiply } from 'mathjs';
import { describe, expect, it } from 'vitest';
import { MatrixExponential } from '../../src/core/matrixExponential';

describe('MatrixExponential: e^{At} v by scaling and squaring', () => {
  it('agrees with mathjs expm on random matrices of moderate norm', () => {
    fc.assert(
      fc.property(
        fc
          .integer({ min: 1, max: 6 })
          .chain((n) =>
            fc.tuple(
              fc.constant(n),
              fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: n * n, maxLength: n * n }),
              fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { minLength: n, maxLength: n }),
              fc.double({ min: 0, max: 4, noNaN: true }),
            ),
          ),
        ([n, entries, v, t]) => {
          const A = Float64Array.from(entries);
          const out = new Float64Array(n);
          new MatrixExponential(A, n).apply(t, Float64Array.from(v), out);
          const rows = Array.from({ length: n }, (_, i) => entries.slice(i * n, (i + 1) * n).map((a) => a * t));
          const reference = multiply(expm(matrix(rows)), matrix(v)).toArray() as number[];
          const scale = Math.max(1, ...reference.map(Math.abs));
          reference.forEach((value, i) => expect(Math.abs(out[i]! - value)).toBeLessThan(1e-11 * scale));
        },
      ),
      { seed: 20261217, numRuns: 200 },
    );
  });

  it('takes any norm: a first-order step at k t = 1e9, where mathjs gives up, is complete', () => {
    // A → B at k = 1e9 for 1 s: A = e^{−1e9} = 0 and B = 1.
    const out = new Float64Array(2);
    new MatrixExponential(Float64Array.of(-1e9, 0, 1e9, 0), 2).apply(1, Float64Array.of(1, 0), out);
    expect(out[0]).toBe(0);
    expect(out[1]).toBeCloseTo(1, 12);
  });

  it('is the rotation of a skew matrix, to round-off after many squarings', () => {
    const out = new Float64Array(2);
    // e^{[0 −ω; ω 0] t} (1, 0) = (cos ωt, sin ωt), with ωt = 1000.3.
    new MatrixExponential(Float64Array.of(0, -1, 1, 0), 2).apply(1000.3, Float64Array.of(1, 0), out);
    expect(out[0]).toBeCloseTo(Math.cos(1000.3), 9);
    expect(out[1]).toBeCloseTo(Math.sin(1000.3), 9);
  });
});
