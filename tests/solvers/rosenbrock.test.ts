import { describe, expect, it } from 'vitest';
import { rodas5p } from '../../src/solvers/rodas5p';
import type { ImplicitOptions } from '../../src/solvers/implicitStepper';
import { Rosenbrock } from '../../src/solvers/rosenbrock';
import type { JacobianFunction } from '../../src/solvers/stepper';
import { type Problem, ROBERTSON_40, expSin, kepler, maxError, robertson, robertsonJacobian } from './problems';

function stepper(problem: Pick<Problem, 'n' | 'derivative'>, options: ImplicitOptions, jacobian?: JacobianFunction) {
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

  it('forms a Jacobian every step, as a Rosenbrock method must to keep its order', () => {
    const run = integrate(
      stepper({ n: 3, derivative: robertson }, { rtol: 1e-8, atol: 1e-14 }, robertsonJacobian),
      0,
      Float64Array.of(1, 0, 0),
      40,
    );
    ROBERTSON_40.forEach((value, i) => expect(Math.abs(run.y[i]! / value - 1)).toBeLessThan(1e-6));
    expect(run.jacobians).toBe(run.steps);
    expect(run.factorizations).toBeGreaterThanOrEqual(run.steps);
  });

  it('runs on where t has lost its small digits: Robertson to t = 1e20, past the 1.8e13 s at which RODAS’s ∂f/∂t increment rounds away', () => {
    const run = integrate(
      stepper({ n: 3, derivative: robertson }, { rtol: 1e-6, atol: 1e-10 }),
      0,
      Float64Array.of(1, 0, 0),
      1e20,
    );
    expect(run.failure).toBeNull();
    expect(Math.abs(run.y[0]! + run.y[1]! + run.y[2]! - 1)).toBeLessThan(1e-9);
    expect(run.y[2]!).toBeGreaterThan(1 - 1e-9);
    expect(run.steps).toBeLessThan(400);
  });

  it('refuses, naming the size and the way out, a system too large for a dense Jacobian', () => {
    expect(() => stepper({ n: 5000, derivative: () => undefined }, { rtol: 1e-6, atol: 1e-9 })).toThrow(
      "method=rodas5p is not allowed: method must be an explicit method for 5000 states: rodas5p's dense Jacobian allows at most 500",
    );
  });
});
