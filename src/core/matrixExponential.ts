/**
 * e^{At} v for a dense n×n matrix A (row-major) by scaling and squaring: B = At/2^s with
 * ‖B‖₁ ≤ 1/2, e^B from its Taylor series to TERMS terms (the remainder is below 2^-70 of ‖e^B‖
 * there), then s squarings. Any ‖At‖ is taken, with as many squarings as it needs (mathjs's expm
 * gives up near ‖At‖ = 5e8). Buffers are made once per size: evaluating allocates nothing.
 */

/** Taylor terms of e^B for ‖B‖₁ ≤ 1/2: 0.5^19/19! ≈ 1.6e-23. */
const TERMS = 18;

export class MatrixExponential {
  private readonly scaled: Float64Array;
  private readonly power: Float64Array;
  private readonly next: Float64Array;
  private readonly sum: Float64Array;

  constructor(
    private readonly A: Float64Array,
    private readonly n: number,
  ) {
    if (A.length !== n * n) throw new Error(`a ${n}×${n} matrix has ${n * n} entries, not ${A.length}`);
    this.scaled = new Float64Array(n * n);
    this.power = new Float64Array(n * n);
    this.next = new Float64Array(n * n);
    this.sum = new Float64Array(n * n);
  }

  /** Writes e^{At} v into out (length n). */
  apply(t: number, v: Float64Array, out: Float64Array): void {
    const { n, scaled, sum } = this;
    let norm = 0;
    for (let j = 0; j < n; j++) {
      let column = 0;
      for (let i = 0; i < n; i++) column += Math.abs(this.A[i * n + j]! * t);
      norm = Math.max(norm, column);
    }
    let squarings = 0;
    let factor = t;
    // Halving is exact in binary: B = At/2^s carries no rounding of its own.
    while (norm > 0.5 && squarings < 2000) {
      norm /= 2;
      factor /= 2;
      squarings++;
    }
    for (let k = 0; k < n * n; k++) scaled[k] = this.A[k]! * factor;
    this.taylor();
    for (let s = 0; s < squarings; s++) this.square();
    for (let i = 0; i < n; i++) {
      let value = 0;
      for (let j = 0; j < n; j++) value += sum[i * n + j]! * v[j]!;
      out[i] = value;
    }
  }

  /** sum = Σ_{k ≤ TERMS} B^k / k!, with B = scaled. */
  private taylor(): void {
    const { n, scaled, sum } = this;
    let power = this.power;
    let next = this.next;
    power.fill(0);
    for (let i = 0; i < n; i++) power[i * n + i] = 1;
    sum.set(power);
    for (let k = 1; k <= TERMS; k++) {
      multiply(power, scaled, next, n, 1 / k);
      for (let e = 0; e < n * n; e++) sum[e] = sum[e]! + next[e]!;
      [power, next] = [next, power];
    }
  }

  /** sum = sum². */
  private square(): void {
    const { n, sum, next } = this;
    multiply(sum, sum, next, n, 1);
    sum.set(next);
  }
}

/** out = scale · X Y for n×n row-major X, Y (out distinct from both). */
function multiply(X: Float64Array, Y: Float64Array, out: Float64Array, n: number, scale: number): void {
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++) {
      let value = 0;
      for (let k = 0; k < n; k++) value += X[i * n + k]! * Y[k * n + j]!;
      out[i * n + j] = value * scale;
    }
}
