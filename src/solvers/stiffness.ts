import type { Tableau } from './tableau';

/**
 * Where an explicit method's stability region ends on the negative real axis: the largest x with
 * |R(−x')| ≤ 1 for every x' in (0, x], R(z) = 1 + Σ_k z^k bᵀA^(k−1)𝟙 its stability polynomial.
 * About 2.79 for RK4, 3.31 for DOPRI5 and 6.0 for DOP853: a step with h·|λ| beyond it grows.
 */
export function realStabilityLimit(tableau: Tableau): number {
  const { a, b, stages } = tableau;
  // r[k] = bᵀ A^(k−1) 𝟙: the coefficients of the stability polynomial, of degree `stages` at most.
  const coefficients = [1];
  let power = new Array<number>(stages).fill(1);
  for (let k = 1; k <= stages; k++) {
    coefficients.push(power.reduce((sum, value, i) => sum + (b[i] ?? 0) * value, 0));
    power = power.map((_, i) => (a[i] ?? []).reduce((sum, aij, j) => sum + aij * power[j]!, 0));
  }
  const stability = (x: number) => Math.abs(coefficients.reduceRight((sum, r) => sum * -x + r, 0));
  const STEP = 1e-3;
  let x = STEP;
  while (x < 100 && stability(x) <= 1 + 1e-12) x += STEP;
  return x - STEP;
}

/** The step's h·|λ| counts as at the stability limit above this share of it. */
const AT_LIMIT = 0.9;
/**
 * Steps in a row at the limit that make a problem stiff. Hairer's DOPRI5 warns after 15; the run
 * stops here, so the test waits longer, for stiffness that lasts: an impact's stiff contact or a
 * fast transient passes in fewer, and a stiff problem takes thousands of such steps a second.
 */
export const STIFF_STEPS = 100;
/** Steps in a row below the limit that end a streak (Hairer's 6). */
const CALM_STEPS = 6;

/**
 * Hairer's stiffness test (Solving ODEs II, IV.2) for any explicit tableau: an estimate of h·|λ|
 * each accepted step, from two evaluations of f at the same time, and a count of the steps it sat
 * at the method's stability limit. When it sits there step after step, the step size is held by
 * stability, not accuracy: the problem is stiff for this method.
 */
export class StiffnessWatch {
  private atLimit = 0;
  private calm = 0;
  /** The latest estimate of h·|λ|. */
  hLambda = 0;

  constructor(readonly limit: number) {}

  reset(): void {
    this.atLimit = 0;
    this.calm = 0;
    this.hLambda = 0;
  }

  /** Takes one accepted step's h·|λ|; true once the problem has proved stiff. */
  observe(hLambda: number): boolean {
    this.hLambda = hLambda;
    if (hLambda > AT_LIMIT * this.limit) {
      this.calm = 0;
      return ++this.atLimit >= STIFF_STEPS;
    }
    if (++this.calm >= CALM_STEPS) this.atLimit = 0;
    return false;
  }
}
