import { describe, expect, it } from 'vitest';
import { det, lusolve, matrix } from 'mathjs';
import { LuFactorization } from '../../src/solvers/linalg';

const rowMajor = (rows: number[][]) => Float64Array.from(rows.flat());

function solve(rows: number[][], b: number[]): Float64Array | null {
  const lu = new LuFactorization(rows.length);
  if (!lu.factor(rowMajor(rows))) return null;
  const x = Float64Array.from(b);
  lu.solve(x);
  return x;
}

describe('dense LU with partial pivoting', () => {
  it('solves a system with a known integer solution', () => {
    // A x = b with x = (1, −2, 3), worked by hand: each row of b is the row of A dotted with x.
    const x = solve(
      [
        [2, 1, -1],
        [-3, -1, 2],
        [-2, 1, 2],
      ],
      [2 * 1 + 1 * -2 - 1 * 3, -3 * 1 - 1 * -2 + 2 * 3, -2 * 1 + 1 * -2 + 2 * 3],
    )!;
    expect(Array.from(x)).toEqual([expect.closeTo(1, 14), expect.closeTo(-2, 14), expect.closeTo(3, 14)]);
  });

  it('needs the row swap: a zero leading entry, and a tiny one that would lose every digit without it', () => {
    expect(
      Array.from(
        solve(
          [
            [0, 1],
            [1, 0],
          ],
          [3, 4],
        )!,
      ),
    ).toEqual([4, 3]);
    // [[ε, 1], [1, 1]] x = [1, 2]: x ≈ (1, 1). Without pivoting x1 comes out as 0.
    const x = solve(
      [
        [1e-20, 1],
        [1, 1],
      ],
      [1, 2],
    )!;
    expect(x[0]).toBeCloseTo(1, 14);
    expect(x[1]).toBeCloseTo(1, 14);
  });

  it('detects a singular matrix, exactly or to working precision', () => {
    const lu = new LuFactorization(3);
    expect(
      lu.factor(
        rowMajor([
          [1, 2, 3],
          [4, 5, 6],
          [7, 8, 9],
        ]),
      ),
    ).toBe(false);
    expect(
      new LuFactorization(2).factor(
        rowMajor([
          [1, 2],
          [2, 4],
        ]),
      ),
    ).toBe(false);
    expect(
      new LuFactorization(2).factor(
        rowMajor([
          [0, 0],
          [0, 0],
        ]),
      ),
    ).toBe(false);
    expect(() => lu.solve(new Float64Array(3))).toThrow(/no successful factorisation/);
  });

  it('factors once and solves many right-hand sides, agreeing with mathjs on a random 12×12 system', () => {
    const n = 12;
    let seed = 7;
    const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    const rows = Array.from({ length: n }, () => Array.from({ length: n }, random));
    expect(Math.abs(det(matrix(rows)))).toBeGreaterThan(1e-6);
    const a = rowMajor(rows);
    const lu = new LuFactorization(n);
    expect(lu.factor(a)).toBe(true);
    expect(Array.from(a)).toEqual(rows.flat());
    const x = new Float64Array(n);
    for (let k = 0; k < 3; k++) {
      const b = Array.from({ length: n }, random);
      lu.solve(Float64Array.from(b), x);
      const reference = (lusolve(rows, b) as number[][]).map((row) => row[0]!);
      for (let i = 0; i < n; i++) expect(x[i]).toBeCloseTo(reference[i]!, 10);
      // And the residual itself, independent of either solver.
      for (let i = 0; i < n; i++) expect(rows[i]!.reduce((sum, aij, j) => sum + aij * x[j]!, 0)).toBeCloseTo(b[i]!, 12);
    }
  });
});
