import { describe, expect, it } from 'vitest';
import { methods } from '../../src/solvers/methods';
import type { Tableau } from '../../src/solvers/tableau';

/** Σ_i b_i Π(...) for the classical order conditions up to order 4 (Butcher). */
function conditions(t: Tableau) {
  const { a, b, c } = t;
  const s = t.stages;
  const A = (i: number, j: number) => a[i]?.[j] ?? 0;
  const Ac = (i: number) => Array.from({ length: s }, (_, j) => A(i, j) * c[j]!).reduce((x, y) => x + y, 0);
  const Ac2 = (i: number) => Array.from({ length: s }, (_, j) => A(i, j) * c[j]! ** 2).reduce((x, y) => x + y, 0);
  const AAc = (i: number) => Array.from({ length: s }, (_, j) => A(i, j) * Ac(j)).reduce((x, y) => x + y, 0);
  const sum = (f: (i: number) => number) =>
    Array.from({ length: s }, (_, i) => b[i]! * f(i)).reduce((x, y) => x + y, 0);
  return [
    [sum(() => 1), 1],
    [sum((i) => c[i]!), 1 / 2],
    [sum((i) => c[i]! ** 2), 1 / 3],
    [sum((i) => Ac(i)), 1 / 6],
    [sum((i) => c[i]! ** 3), 1 / 4],
    [sum((i) => c[i]! * Ac(i)), 1 / 8],
    [sum((i) => Ac2(i)), 1 / 12],
    [sum((i) => AAc(i)), 1 / 24],
  ] as const;
}

describe.each(Object.values(methods))('tableau $name', (tableau) => {
  it('has rows that sum to c (each stage is consistent)', () => {
    tableau.a.forEach((row, i) => {
      const sum = row.reduce((x, y) => x + y, 0);
      expect(Math.abs(sum - tableau.c[i]!)).toBeLessThan(1e-14);
    });
  });

  it('satisfies the order conditions up to order 4', () => {
    for (const [value, expected] of conditions(tableau)) expect(Math.abs(value - expected)).toBeLessThan(1e-14);
  });

  it('has error weights that annihilate constants (both embedded solutions are consistent)', () => {
    const error = tableau.error;
    if (!error) return;
    const weights = error.kind === 'embedded' ? [error.e] : [error.e5, error.e3];
    for (const e of weights) expect(Math.abs(e.reduce((x, y) => x + y, 0))).toBeLessThan(1e-14);
  });

  it('has a dense output that ends on the step solution', () => {
    const dense = tableau.dense;
    if (dense.kind !== 'polynomial') return;
    dense.p.forEach((row, i) => {
      const atOne = row.reduce((x, y) => x + y, 0);
      // The rounding bound of the sum, for rows of large coefficients (Vern9's reach 1e4).
      const roundOff = 16 * Number.EPSILON * row.reduce((x, y) => x + Math.abs(y), 0);
      expect(Math.abs(atOne - (tableau.b[i] ?? 0))).toBeLessThan(Math.max(1e-13, roundOff));
    });
  });
});

describe('DOP853 tableau', () => {
  it('reaches order 8 in the 8th-order bushy-tree condition Σ b c^7 = 1/8', () => {
    const { b, c } = methods.dop853;
    const sum = b.reduce((acc, bi, i) => acc + bi * c[i]! ** 7, 0);
    expect(Math.abs(sum - 1 / 8)).toBeLessThan(1e-14);
  });
});
