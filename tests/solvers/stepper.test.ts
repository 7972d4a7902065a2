import { describe, expect, it } from 'vitest';
import { ExplicitRungeKutta } from '../../src/solvers/explicitRungeKutta';
import { solverSettingApplies, solverSpecs } from '../../src/core/solverSettings';
import { methodNames, methodTable, methods } from '../../src/solvers/methods';
import { type Stepper, stepperStats } from '../../src/solvers/stepper';
import type { Tableau } from '../../src/solvers/tableau';
import { ARENSTORF_PERIOD, type Problem, arenstorf, expSin, kepler, maxError, oscillator } from './problems';

function integrateFixed(tableau: Tableau, problem: Problem, h: number, tEnd: number): Float64Array {
  const stepper = new ExplicitRungeKutta(tableau, problem.derivative, problem.n, {
    rtol: 1,
    atol: 1,
    fixedStep: h,
    adaptive: false,
  });
  stepper.reset(problem.t0, problem.y0);
  while (stepper.t < tEnd - 1e-12) stepper.step(tEnd);
  return stepper.y.slice();
}

function integrateAdaptive(tableau: Tableau, problem: Problem, tol: number, tEnd: number): ExplicitRungeKutta {
  const stepper = new ExplicitRungeKutta(tableau, problem.derivative, problem.n, {
    rtol: tol,
    atol: tol,
    fixedStep: 0,
  });
  stepper.reset(problem.t0, problem.y0);
  while (stepper.t < tEnd) if (!stepper.step(tEnd)) throw new Error(stepper.failure ?? 'failed');
  return stepper;
}

describe('observed order of convergence with fixed steps', () => {
  // Steps chosen in the asymptotic range, with errors well above round-off. End at t = 3, not at a
  // period, where errors of periodic problems can cancel. exp(sin t) is linear in y, for which
  // high-order methods may converge faster than their order: the upper bound leaves room for that.
  const cases = [
    { tableau: methods.rk4, problem: expSin, steps: [0.2, 0.1, 0.05] },
    { tableau: methods.rk4, problem: kepler, steps: [0.05, 0.025, 0.0125] },
    { tableau: methods.dopri5, problem: expSin, steps: [0.2, 0.1, 0.05] },
    { tableau: methods.dopri5, problem: kepler, steps: [0.05, 0.025, 0.0125] },
    { tableau: methods.dop853, problem: expSin, steps: [0.8, 0.4, 0.2] },
    { tableau: methods.dop853, problem: kepler, steps: [0.1, 0.05, 0.025] },
  ];
  for (const { tableau, problem, steps } of cases) {
    it(`${tableau.name} is of order ${tableau.order} on ${problem.name}`, () => {
      const tEnd = 3;
      const errors = steps.map((h) => maxError(integrateFixed(tableau, problem, h, tEnd), problem.exact(tEnd)));
      const observed = Math.log2(errors[errors.length - 2]! / errors[errors.length - 1]!);
      expect(errors[errors.length - 1]!).toBeGreaterThan(1e-14);
      expect(observed).toBeGreaterThan(tableau.order - 0.5);
      expect(observed).toBeLessThan(tableau.order + 2);
    });
  }
});

describe('error estimate', () => {
  for (const tableau of [methods.dopri5, methods.dop853]) {
    it(`${tableau.name}: the local error estimate bounds the true local error`, () => {
      // One step from points on the exact solution; atol = 1, rtol = 0 makes the norm the raw RMS error.
      // Steps where the true error is far above round-off, which no estimate can bound.
      const steps = tableau.name === 'dop853' ? [0.4, 0.2, 0.1] : [0.1, 0.05, 0.025];
      let checked = 0;
      for (const problem of [expSin, oscillator, kepler]) {
        for (const t0 of [0.7, 2.1, 4]) {
          for (const h of steps) {
            const y0 = problem.exact(t0);
            const stepper = new ExplicitRungeKutta(tableau, problem.derivative, problem.n, {
              rtol: 0,
              atol: 1,
              fixedStep: h,
              adaptive: false,
            });
            stepper.reset(t0, y0);
            stepper.step(t0 + h);
            const exact = problem.exact(t0 + h);
            let sum = 0;
            for (let i = 0; i < problem.n; i++) sum += (stepper.y[i]! - exact[i]!) ** 2;
            const trueError = Math.sqrt(sum / problem.n);
            if (trueError < 1e-12) continue;
            expect(trueError).toBeLessThanOrEqual(stepper.lastError);
            checked++;
          }
        }
      }
      expect(checked).toBeGreaterThanOrEqual(8);
    });

    it(`${tableau.name}: the global error follows the tolerance`, () => {
      const errors = [1e-6, 1e-8, 1e-10].map((tol) => {
        const stepper = integrateAdaptive(tableau, kepler, tol, 2 * Math.PI);
        return maxError(stepper.y, kepler.exact(2 * Math.PI));
      });
      // Tighter tolerance, smaller error, and within a modest factor of the tolerance per unit time.
      expect(errors[1]!).toBeLessThan(errors[0]!);
      expect(errors[2]!).toBeLessThan(errors[1]!);
      expect(errors[2]!).toBeLessThan(1e-10 * 2 * Math.PI * 100);
    });
  }

  it('DOP853 needs as many evaluations as the published Fortran/scipy code on the Arenstorf orbit', () => {
    // scipy 1.17 solve_ivp(method='DOP853', rtol=atol=1e-9) on one period: 2234 evaluations.
    const period = ARENSTORF_PERIOD;
    const stepper = integrateAdaptive(methods.dop853, arenstorf, 1e-9, period);
    expect(stepper.evaluations).toBeLessThanOrEqual(2234);
    expect(maxError(stepper.y, arenstorf.y0)).toBeLessThan(1e-5);
  });
});

describe('dense output', () => {
  for (const tableau of Object.values(methods)) {
    it(`${tableau.name}: is continuous across steps and matches the step ends`, () => {
      // Round-off of a monomial interpolant grows with its coefficients (Vern9's reach 1e4).
      const largest = tableau.dense.kind === 'polynomial' ? Math.max(...tableau.dense.p.flat().map(Math.abs)) : 0;
      const roundOff = Math.max(1, largest / 100);
      const stepper = new ExplicitRungeKutta(tableau, kepler.derivative, kepler.n, {
        rtol: 1e-8,
        atol: 1e-10,
        fixedStep: 0.05,
      });
      stepper.reset(0, kepler.y0);
      const out = new Float64Array(4);
      let previousEnd: Float64Array | null = null;
      for (let i = 0; i < 40; i++) {
        stepper.step(10);
        stepper.denseAt(stepper.tOld, out);
        if (previousEnd) expect(maxError(out, previousEnd)).toBeLessThan(1e-14);
        stepper.denseAt(stepper.t, out);
        expect(maxError(out, stepper.y)).toBeLessThan(1e-13 * roundOff);
        previousEnd = stepper.y.slice();
      }
    });

    it(`${tableau.name}: interpolates inside a step to the order of its interpolant`, () => {
      const order = tableau.dense.kind === 'hermite' ? 3 : tableau.dense.order;
      // Steps where the finer one's error is still far above round-off.
      const errors = (order >= 9 ? [1.6, 0.8] : [0.4, 0.2]).map((h) => {
        const stepper = new ExplicitRungeKutta(tableau, expSin.derivative, 1, {
          rtol: 1,
          atol: 1,
          fixedStep: h,
          adaptive: false,
        });
        stepper.reset(1, expSin.exact(1));
        stepper.step(1 + h);
        const out = new Float64Array(1);
        let worst = 0;
        for (const x of [0.2, 0.4, 0.5, 0.7, 0.9]) {
          stepper.denseAt(1 + x * h, out);
          worst = Math.max(worst, Math.abs(out[0]! - expSin.exact(1 + x * h)[0]!));
        }
        return worst;
      });
      // Local interpolation error is O(h^(order+1)).
      expect(Math.log2(errors[0]! / errors[1]!)).toBeGreaterThan(order + 1 - 0.5);
    });
  }
});

describe('the method table', () => {
  it('registers each tableau under its own name, adaptive exactly when it has an error estimate', () => {
    for (const method of methodTable) {
      const { tableau } = method as { tableau?: Tableau };
      if (method.formulation !== 'explicit') expect(method.stepControl).toBe('adaptive');
      else {
        expect(tableau!.name).toBe(method.name);
        expect(method.stepControl).toBe(tableau!.error ? 'adaptive' : 'fixed');
      }
      expect(method.settings).toEqual(method.stepControl === 'adaptive' ? ['rtol', 'atol'] : ['dt']);
    }
    expect(methodNames).toEqual(methodTable.map((method) => method.name));
    expect(solverSpecs.find((spec) => spec.name === 'method')!.choices).toEqual(methodNames);
  });

  it('tells the solver panel which settings apply to which method', () => {
    expect(solverSettingApplies('rk4', 'dt')).toBe(true);
    expect(solverSettingApplies('rk4', 'rtol')).toBe(false);
    expect(solverSettingApplies('dop853', 'atol')).toBe(true);
    expect(solverSettingApplies('dopri5', 'dt')).toBe(false);
    for (const name of methodNames) expect(solverSettingApplies(name, 'method')).toBe(true);
  });

  it('makes through each factory a Stepper that honours its settings: fixed steps of dt, or the tolerance', () => {
    for (const method of methodTable) {
      const problem = { n: oscillator.n, derivative: oscillator.derivative, maxStep: 0.5 };
      const stepper: Stepper = method.create(problem, { method: method.name, rtol: 1e-9, atol: 1e-12, dt: 0.01 });
      stepper.reset(0, oscillator.y0);
      while (stepper.t < 2) {
        expect(stepper.step(2)).toBe(true);
        expect(stepper.hLast).toBeLessThanOrEqual(method.stepControl === 'fixed' ? 0.01 + 1e-15 : 0.5);
      }
      expect(stepper.t).toBeCloseTo(2, 14);
      expect(maxError(stepper.y, oscillator.exact(2))).toBeLessThan(method.stepControl === 'fixed' ? 1e-9 : 1e-8);
      // An implicit method also counts its Jacobians and LU factorisations.
      expect(stepperStats(stepper)).toEqual({
        steps: stepper.steps,
        rejected: stepper.rejected,
        evaluations: stepper.evaluations,
        ...(method.formulation !== 'explicit'
          ? { jacobians: stepper.jacobians, factorizations: stepper.factorizations }
          : {}),
      });
    }
  });
});

describe('the first step', () => {
  it('starts a state far below the tolerance whose slope is far above it (Hairer’s guess would be 1e-15 s)', () => {
    // A pendulum near rest pushed by a small constant torque, linearised: θ' = ω, ω' = A − (g/L)θ,
    // from θ0 where |θ0|/(atol + rtol|θ0|) sits on the 1e-5 edge of the guess (found by fast-check
    // in the sweep statistics' property test).
    const A = 0.0039806572953284694;
    const stiffness = 9.81;
    const theta0 = -1.4142135623730955e-17;
    for (const method of ['dopri5', 'dop853'] as const) {
      const stepper = new ExplicitRungeKutta(
        methods[method],
        (_t, y, dy) => {
          dy[0] = y[1]!;
          dy[1] = A - stiffness * y[0]!;
        },
        2,
        { rtol: 1e-11, atol: 1e-12, fixedStep: 0 },
      );
      stepper.reset(0, Float64Array.of(theta0, 0));
      while (stepper.t < 2) expect(stepper.step(2), stepper.failure ?? method).toBe(true);
      const omega = Math.sqrt(stiffness);
      const exact = (A / stiffness) * (1 - Math.cos(2 * omega)) + theta0 * Math.cos(2 * omega);
      expect(Math.abs(stepper.y[0]! - exact)).toBeLessThan(1e-12);
    }
  });
});
