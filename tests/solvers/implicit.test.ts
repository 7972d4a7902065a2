import { describe, expect, it } from 'vitest';
import { methodTable } from '../../src/solvers/methods';
import type { Derivative, JacobianFunction, Stepper } from '../../src/solvers/stepper';
import { ROBERTSON_40, kepler, maxError, oscillator, robertson, robertsonJacobian } from './problems';

/** What every implicit method of the engine must do, whatever its kind: the facts are the problems'. */
const implicitMethods = methodTable.filter((method) => method.formulation === 'implicit');

/**
 * How much more accurate than asked each method may be on a smooth problem. radau9's error
 * estimate is of order 5 for a method of order 9, so at tight tolerances its true error falls
 * far below the estimate (RADAU5 maps rtol to 0.1·rtol^(2/3) for the same reason).
 */
const overshoot: Partial<Record<string, number>> = { rodas5p: 1e-3, radau9: 1e-4 };

function integrate(stepper: Stepper, y0: Float64Array, tEnd: number): Stepper {
  stepper.reset(0, y0);
  while (stepper.t < tEnd) if (!stepper.step(tEnd)) throw new Error(stepper.failure ?? 'failed');
  return stepper;
}

describe.each(implicitMethods.map((method) => [method.name, method] as const))(
  'the implicit method %s',
  (name, method) => {
    const make = (derivative: Derivative, n: number, rtol: number, atol: number, jacobian?: JacobianFunction) =>
      method.create({ n, derivative, ...(jacobian ? { jacobian } : {}) }, { method: name, rtol, atol, dt: 0 });

    it('matches the step ends with its interpolant, and is continuous across steps', () => {
      const run = make(oscillator.derivative, 2, 1e-8, 1e-10);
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
        const run = integrate(make(kepler.derivative, 4, tol, tol), kepler.y0, 6);
        const error = maxError(run.y, kepler.exact(6));
        expect(error).toBeLessThan(200 * tol);
        expect(error).toBeGreaterThan(overshoot[name]! * tol);
      }
    });

    it('is not held back by stiffness: y′ = −10⁶ (y − cos t) − sin t keeps to y = cos t in steps sized by cos t alone', () => {
      // A Prothero–Robinson problem: an explicit method would need steps below 3e-6 s here.
      const derivative: Derivative = (t, y, dydt) => {
        dydt[0] = -1e6 * (y[0]! - Math.cos(t)) - Math.sin(t);
      };
      const run = integrate(make(derivative, 1, 1e-8, 1e-10), Float64Array.of(1), 10);
      expect(Math.abs(run.y[0]! - Math.cos(10))).toBeLessThan(1e-7);
      expect(run.steps).toBeLessThan(300);
    });

    for (const analytic of [true, false])
      it(`solves Robertson's kinetics to t = 40 within 1e-6 relative (${analytic ? 'analytic' : 'finite-difference'} Jacobian), and to t = 1e11`, () => {
        const y0 = Float64Array.of(1, 0, 0);
        const run = integrate(make(robertson, 3, 1e-8, 1e-14, analytic ? robertsonJacobian : undefined), y0, 40);
        ROBERTSON_40.forEach((value, i) => expect(Math.abs(run.y[i]! / value - 1)).toBeLessThan(1e-6));
        // Eleven decades: mass is conserved, and the slow species are near their end states.
        const long = integrate(make(robertson, 3, 1e-6, 1e-10), y0, 1e11);
        expect(Math.abs(long.y[0]! + long.y[1]! + long.y[2]! - 1)).toBeLessThan(1e-9);
        expect(long.y[2]!).toBeGreaterThan(0.9999999);
        expect(long.steps).toBeLessThan(400);
      });

    it('takes Van der Pol with μ = 1000 through its relaxation oscillations in a few hundred steps', () => {
      const mu = 1000;
      const derivative: Derivative = (_t, y, dydt) => {
        dydt[0] = y[1]!;
        dydt[1] = mu * (1 - y[0]! * y[0]!) * y[1]! - y[0]!;
      };
      const run = integrate(make(derivative, 2, 1e-6, 1e-6), Float64Array.of(2, 0), 3000);
      // The relaxation period of van der Pol for large μ is (3 − 2 ln 2) μ ≈ 1614 s (plus O(μ^{-1/3})):
      // at t = 3000, about 1.86 periods in, the solution is on a slow branch, |x| between 1 and 2.
      expect(Math.abs(run.y[0]!)).toBeGreaterThan(1);
      expect(Math.abs(run.y[0]!)).toBeLessThan(2.01);
      expect(run.steps).toBeLessThan(1500);
    });

    it('says why, instead of returning a number, when the solution blows up', () => {
      // y′ = y², y(0) = 1: y = 1/(1 − t) has a pole at t = 1.
      const run = make(
        (_t, y, dydt) => {
          dydt[0] = y[0]! * y[0]!;
        },
        1,
        1e-8,
        1e-10,
      );
      run.reset(0, Float64Array.of(1));
      while (run.t < 2 && run.step(2));
      // The step size collapses at the pole (shifted by the global error, of the order of the
      // tolerance), with y on its way up, never on the branch beyond it.
      expect(run.failure).toMatch(/blowing up/);
      expect(run.t).toBeLessThan(1 + 1e-6);
      expect(run.y[0]!).toBeGreaterThan(1e6);
      expect(Number.isFinite(run.y[0]!)).toBe(true);
    });
  },
);
