import type { Derivative, JacobianFunction, StepperProblem } from './stepper';

const SQRT_EPSILON = Math.sqrt(Number.EPSILON);

/** A source of Jacobians for a stepper, counting the evaluations of f it spends. */
export interface JacobianSource {
  /** Writes ∂f_i/∂y_j at (t, y) into out[i·n + j]; `f0` = f(t, y) saves an evaluation when known. */
  evaluate(t: number, y: Float64Array, out: Float64Array, f0?: Float64Array): void;
  readonly evaluations: number;
}

/**
 * Forward differences, one column per component: column j is (f(y + h_j e_j) − f(y)) / h_j with
 * h_j = √ε · max(smallest, |y_j|): about half the digits of f, on the scale of y_j and never zero
 * near y_j = 0. The default `smallest`, √1e-5, is the increment of Hairer & Wanner's RADAU5; a
 * stepper whose order needs the Jacobian itself (a Rosenbrock method) passes its absolute
 * tolerance, the scale below which a component does not matter: a component of 1e-11 (Robertson's
 * intermediate) perturbed by RADAU5's 5e-11 would halve the slope of a quadratic rate in it.
 * The increment is made exact in floating point, (y_j + h) − y_j, so the division uses the step truly taken.
 */
export class FiniteDifferenceJacobian implements JacobianSource {
  evaluations = 0;
  private readonly shifted: Float64Array;
  private readonly fShifted: Float64Array;
  private readonly fBase: Float64Array;

  constructor(
    private readonly derivative: Derivative,
    readonly n: number,
    private readonly smallest = Math.sqrt(1e-5),
  ) {
    this.shifted = new Float64Array(n);
    this.fShifted = new Float64Array(n);
    this.fBase = new Float64Array(n);
  }

  evaluate(t: number, y: Float64Array, out: Float64Array, f0?: Float64Array): void {
    const { n, shifted, fShifted } = this;
    let base = f0;
    if (!base) {
      base = this.fBase;
      this.derivative(t, y, base);
      this.evaluations++;
    }
    for (let j = 0; j < n; j++) shifted[j] = y[j]!;
    for (let j = 0; j < n; j++) {
      const yj = y[j]!;
      const h = SQRT_EPSILON * Math.max(this.smallest, Math.abs(yj));
      shifted[j] = yj + h;
      const step = shifted[j]! - yj;
      this.derivative(t, shifted, fShifted);
      for (let i = 0; i < n; i++) out[i * n + j] = (fShifted[i]! - base[i]!) / step;
      shifted[j] = yj;
    }
    this.evaluations += n;
  }
}

/** The system's own Jacobian, when it offers one. */
class AnalyticJacobian implements JacobianSource {
  readonly evaluations = 0;
  constructor(private readonly jacobian: JacobianFunction) {}
  evaluate(t: number, y: Float64Array, out: Float64Array): void {
    this.jacobian(t, y, out);
  }
}

/**
 * What an implicit stepper uses: the problem's analytic Jacobian, or finite differences without
 * one, with increments no smaller than √ε · `smallest` (see FiniteDifferenceJacobian).
 */
export function jacobianOf(problem: StepperProblem, smallest?: number): JacobianSource {
  return problem.jacobian
    ? new AnalyticJacobian(problem.jacobian)
    : new FiniteDifferenceJacobian(problem.derivative, problem.n, smallest);
}
