/**
 * Dense LU factorisation with partial pivoting, P A = L U, for the small systems of Newton
 * iterations (power flow, implicit steps): factor once, solve for many right-hand sides. Matrices
 * are row-major n×n Float64Arrays; all storage is allocated in the constructor.
 */
export class LuFactorization {
  /** L below the diagonal (unit diagonal implied) and U on and above it. */
  private readonly lu: Float64Array;
  /** Row i of U came from row pivots[i] of A. */
  private readonly pivots: Int32Array;
  private factored = false;

  /**
   * @param negligible A pivot at or below this fraction of A's largest entry makes A singular.
   *   The default, n·ε, suits a system solved for its own answer (power flow, modal analysis). An
   *   implicit ODE step passes 0, as Hairer's DEC does (only an exact zero pivot is singular): its
   *   matrix I/(hγ) − J is near-singular by nature once h is long and J has a conserved direction
   *   (a reaction network at equilibrium), the right-hand side has no component there, and the
   *   step's own error estimate and Newton test judge the result.
   */
  constructor(
    readonly n: number,
    private readonly negligible = n * Number.EPSILON,
  ) {
    this.lu = new Float64Array(n * n);
    this.pivots = new Int32Array(n);
  }

  /**
   * Factors `a` (left unchanged). Returns false when a pivot is zero to working precision relative
   * to the largest entry of A: the matrix is singular (or so close that a solve would be noise).
   */
  factor(a: Float64Array): boolean {
    const { n, lu, pivots } = this;
    for (let i = 0; i < n * n; i++) lu[i] = a[i]!;
    let largest = 0;
    for (let i = 0; i < n * n; i++) largest = Math.max(largest, Math.abs(lu[i]!));
    const negligible = this.negligible * largest;
    this.factored = false;
    for (let col = 0; col < n; col++) {
      let pivot = col;
      let size = Math.abs(lu[col * n + col]!);
      for (let row = col + 1; row < n; row++) {
        const candidate = Math.abs(lu[row * n + col]!);
        if (candidate > size) {
          pivot = row;
          size = candidate;
        }
      }
      if (!(size > negligible)) return false;
      pivots[col] = pivot;
      if (pivot !== col) {
        for (let k = 0; k < n; k++) {
          const swap = lu[col * n + k]!;
          lu[col * n + k] = lu[pivot * n + k]!;
          lu[pivot * n + k] = swap;
        }
      }
      const diagonal = lu[col * n + col]!;
      for (let row = col + 1; row < n; row++) {
        const multiplier = lu[row * n + col]! / diagonal;
        lu[row * n + col] = multiplier;
        if (multiplier === 0) continue;
        for (let k = col + 1; k < n; k++) lu[row * n + k]! -= multiplier * lu[col * n + k]!;
      }
    }
    this.factored = true;
    return true;
  }

  /** Solves A x = b with the last successful factorisation; x may be b itself. Does not allocate. */
  solve(b: Float64Array, x: Float64Array = b): void {
    if (!this.factored) throw new Error('LuFactorization.solve: no successful factorisation to solve with');
    const { n, lu, pivots } = this;
    if (x !== b) for (let i = 0; i < n; i++) x[i] = b[i]!;
    for (let i = 0; i < n; i++) {
      const p = pivots[i]!;
      if (p !== i) {
        const swap = x[i]!;
        x[i] = x[p]!;
        x[p] = swap;
      }
    }
    for (let i = 1; i < n; i++) {
      let value = x[i]!;
      for (let k = 0; k < i; k++) value -= lu[i * n + k]! * x[k]!;
      x[i] = value;
    }
    for (let i = n - 1; i >= 0; i--) {
      let value = x[i]!;
      for (let k = i + 1; k < n; k++) value -= lu[i * n + k]! * x[k]!;
      x[i] = value / lu[i * n + i]!;
    }
  }
}
