import { describe, expect, it } from 'vitest';
import { rodas5p } from '../../src/solvers/rodas5p';
import { Rosenbrock, type RosenbrockOptions } from '../../src/solvers/rosenbrock';
import type { Derivative, JacobianFunction } from '../../src/solvers/stepper';
import { type Problem, expSin, kepler, maxError, oscillator } from './problems';

function stepper(problem: Pick<Problem, 'n' | 'derivative'>, options: RosenbrockOptions, jacobian?: JacobianFunction) {
  return new Rosenbrock(
    rodas5p,
    { n: problem.n, derivative: problem.derivative, ...(jacobian ? { jacobian } : {}) },
    options,
  );
}

function integrate(run: Rosenbrock, t0: number, y0: Float64Array, tEnd: number): Rosenbrock {
  run.reset(t0, y0);
  while (run.t < tEnd) if (!run.step(tEnd)) throw new Error(run.failure ?? 'failed');
  return run;
}

/** Robertson's chemical kinetics (Hairer & Wanner, Solving ODEs II, IV.1), the classic stiff test. */
const robertson: Derivative = (_t, y, dydt) => {
  const [a, b, c] = [y[0]!, y[1]!, y[2]!];
  dydt[0] = -0.04 * a + 1e4 * b * c;
  dydt[1] = 0.04 * a - 1e4 * b * c - 3e7 * b * b;
  dydt[2] = 3e7 * b * b;
};
const robertsonJacobian: JacobianFunction = (_t, y, J) => {
  const [b, c] = [y[1]!, y[2]!];
  J.set([-0.04, 1e4 * c, 1e4 * b, 0.04, -1e4 * c - 6e7 * b, -1e4 * b, 0, 6e7 * b, 0]);
};
/** y(40), from Hairer & Wanner's stiff test set (computed there at tolerance 1e-14). */
const ROBERTSON_40 = [0.7158270687193996, 9.185534764557e-6, 0.2841637457458];

describe('Rodas5P', () => {
  it('has a consistent transformed tableau: c_i = Σ_j α_ij and d_i = Σ_j γ_ij, with γ_ii = γ', () => {
    // a = α Γ⁻¹ and C = diag(1/γ) − Γ⁻¹ (Hairer & Wanner IV.7.25), so Γ⁻¹ = diag(1/γ) − C.
    const s = rodas5p.stages;
    const gammaInverse = Array.from({ length: s }, (_, i) =>
      Array.from({ length: s }, (_, j) => (i === j ? 1 / rodas5p.gamma : j < i ? -rodas5p.C[i]![j]! : 0)),
    );
    // Γ by forward substitution on the lower-triangular Γ⁻¹.
    const Gamma = Array.from({ length: s }, () => new Array<number>(s).fill(0));
    for (let j = 0; j < s; j++)
      for (let i = j; i < s; i++) {
        let sum = i === j ? 1 : 0;
        for (let k = j; k < i; k++) sum -= gammaInverse[i]![k]! * Gamma[k]![j]!;
        Gamma[i]![j] = sum / gammaInverse[i]![i]!;
      }
    for (let i = 0; i < s; i++) {
      expect(Gamma[i]![i]).toBeCloseTo(rodas5p.gamma, 14);
      const alpha = Array.from({ length: s }, (_, j) => {
        let sum = 0;
        for (let k = 0; k < i; k++) sum += (rodas5p.a[i]![k] ?? 0) * Gamma[k]![j]!;
        return sum;
      });
      expect(alpha.reduce((x, y) => x + y, 0)).toBeCloseTo(rodas5p.c[i]!, 12);
      expect(Gamma[i]!.reduce((x, y) => x + y, 0)).toBeCloseTo(rodas5p.d[i]!, 11);
    }
  });

  // Fixed steps in the asymptotic range. exp(sin t) is non-autonomous: without its ∂f/∂t term the
  // method would drop to order 1 there.
  for (const { problem, steps } of [
    { problem: expSin, steps: [0.4, 0.2, 0.1] },
    { problem: kepler, steps: [0.1, 0.05, 0.025] },
  ])
    it(`is of order 5 on ${problem.name}, with an interpolant of order 4 inside the steps`, () => {
      const tEnd = 3;
      const endErrors: number[] = [];
      const denseErrors: number[] = [];
      const out = new Float64Array(problem.n);
      for (const h of steps) {
        const run = stepper(problem, { rtol: 1, atol: 1, fixedStep: h });
        run.reset(problem.t0, problem.y0);
        let dense = 0;
        while (run.t < tEnd - 1e-12) {
          run.step(tEnd);
          for (const theta of [0.3, 0.7]) {
            const time = run.tOld + theta * run.hLast;
            run.denseAt(time, out);
            dense = Math.max(dense, maxError(out, problem.exact(time)));
          }
        }
        endErrors.push(maxError(run.y, problem.exact(tEnd)));
        denseErrors.push(dense);
      }
      const order = (errors: number[]) => Math.log2(errors[errors.length - 2]! / errors[errors.length - 1]!);
      expect(endErrors[endErrors.length - 1]!).toBeGreaterThan(1e-14);
      expect(order(endErrors)).toBeGreaterThan(4.5);
      expect(order(endErrors)).toBeLessThan(7);
      expect(order(denseErrors)).toBeGreaterThan(3.5);
    });

  it('matches the step ends with its interpolant, and is continuous across steps', () => {
    const run = stepper(oscillator, { rtol: 1e-8, atol: 1e-10 });
    run.reset(0, oscillator.y0);
    const out = new Float64Array(2);
    let previousEnd = oscillator.y0.slice();
    while (run.t < 5) {
      run.step(5);
      run.denseAtOffset(0, out);
      expect(maxError(out, previousEnd)).toBeLessThan(1e-15);
      run.denseAtOffset(run.hLast, out);
      expect(maxError(out, run.y)).toBeLessThan(1e-15);
      previousEnd = run.y.slice();
    }
  });

  it('follows the tolerance on a non-stiff problem', () => {
    for (const tol of [1e-6, 1e-9]) {
      const run = integrate(stepper(kepler, { rtol: tol, atol: tol }), 0, kepler.y0, 6);
      const error = maxError(run.y, kepler.exact(6));
      expect(error).toBeLessThan(200 * tol);
      expect(error).toBeGreaterThan(1e-3 * tol);
    }
  });

  it('is not held back by stiffness: y′ = −10⁶ (y − cos t) − sin t keeps to y = cos t in steps sized by cos t alone', () => {
    // A Prothero–Robinson problem: an explicit method would need steps below 3e-6 s here.
    const problem = {
      n: 1,
      derivative: ((t, y, dydt) => {
        dydt[0] = -1e6 * (y[0]! - Math.cos(t)) - Math.sin(t);
      }) satisfies Derivative,
    };
    const run = integrate(stepper(problem, { rtol: 1e-8, atol: 1e-10 }), 0, Float64Array.of(1), 10);
    expect(Math.abs(run.y[0]! - Math.cos(10))).toBeLessThan(1e-7);
    expect(run.steps).toBeLessThan(300);
  });

  for (const analytic of [true, false])
    it(`solves Robertson's kinetics to t = 40 within 1e-6 relative (${analytic ? 'analytic' : 'finite-difference'} Jacobian), and to t = 1e11`, () => {
      const y0 = Float64Array.of(1, 0, 0);
      const run = integrate(
        stepper({ n: 3, derivative: robertson }, { rtol: 1e-8, atol: 1e-14 }, analytic ? robertsonJacobian : undefined),
        0,
        y0,
        40,
      );
      ROBERTSON_40.forEach((value, i) => expect(Math.abs(run.y[i]! / value - 1)).toBeLessThan(1e-6));
      expect(run.jacobians).toBe(run.steps);
      expect(run.factorizations).toBeGreaterThanOrEqual(run.steps);
      // Eleven decades: mass is conserved, and the slow species are near their end states.
      const long = integrate(stepper({ n: 3, derivative: robertson }, { rtol: 1e-6, atol: 1e-10 }), 0, y0, 1e11);
      expect(Math.abs(long.y[0]! + long.y[1]! + long.y[2]! - 1)).toBeLessThan(1e-9);
      expect(long.y[2]!).toBeGreaterThan(0.9999999);
      expect(long.steps).toBeLessThan(400);
    });

  it('takes Van der Pol with μ = 1000 through its relaxation oscillations in a few hundred steps', () => {
    const mu = 1000;
    const problem = {
      n: 2,
      derivative: ((_t, y, dydt) => {
        dydt[0] = y[1]!;
        dydt[1] = mu * (1 - y[0]! * y[0]!) * y[1]! - y[0]!;
      }) satisfies Derivative,
    };
    const run = integrate(stepper(problem, { rtol: 1e-6, atol: 1e-6 }), 0, Float64Array.of(2, 0), 3000);
    // The relaxation period of van der Pol for large μ is (3 − 2 ln 2) μ ≈ 1614 s (plus O(μ^{-1/3})):
    // at t = 3000, about 1.86 periods in, the solution is on a slow branch, |x| between 1 and 2.
    expect(Math.abs(run.y[0]!)).toBeGreaterThan(1);
    expect(Math.abs(run.y[0]!)).toBeLessThan(2.01);
    expect(run.steps).toBeLessThan(1500);
  });

  it('refuses, naming the size and the way out, a system too large for a dense Jacobian', () => {
    expect(() => stepper({ n: 5000, derivative: () => undefined }, { rtol: 1e-6, atol: 1e-9 })).toThrow(
      "method=rodas5p is not allowed: method must be an explicit method for 5000 states: rodas5p's dense Jacobian allows at most 500",
    );
  });
});
