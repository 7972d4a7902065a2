import { describe, expect, it } from 'vitest';
import { ExplicitRungeKutta } from '../../src/solvers/explicitRungeKutta';
import { methods } from '../../src/solvers/methods';
import { STIFF_STEPS, realStabilityLimit } from '../../src/solvers/stiffness';
import type { Derivative } from '../../src/solvers/stepper';
import { kepler } from './problems';
import { createRun } from '../../src/engine/createRun';
import { CRAWL_STEPS, STIFF_EVENT } from '../../src/engine/simulation';
import { oscillatorModel } from '../engine/fixtures';

const robertson: Derivative = (_t, y, dydt) => {
  dydt[0] = -0.04 * y[0]! + 1e4 * y[1]! * y[2]!;
  dydt[1] = 0.04 * y[0]! - 1e4 * y[1]! * y[2]! - 3e7 * y[1]! * y[1]!;
  dydt[2] = 3e7 * y[1]! * y[1]!;
};

describe('stiffness', () => {
  it('finds each explicit method’s stability limit on the negative real axis', () => {
    // RK4: where 1 − x + x²/2 − x³/6 + x⁴/24 comes back to 1 (2.7853); DOPRI5: 3.3066 (Hairer &
    // Wanner, Solving ODEs II, IV.2, whose DOPRI5 tests h·|λ| against 3.25). DOP853's 12-stage
    // polynomial reaches further.
    expect(realStabilityLimit(methods.rk4)).toBeCloseTo(2.785, 2);
    expect(realStabilityLimit(methods.dopri5)).toBeCloseTo(3.307, 2);
    expect(realStabilityLimit(methods.dop853)).toBeGreaterThan(realStabilityLimit(methods.dopri5));
  });

  for (const tableau of [methods.dopri5, methods.dop853, methods.vern7, methods.vern9])
    it(`${tableau.name} finds Robertson's kinetics stiff within a few hundred steps, and goes on`, () => {
      const stepper = new ExplicitRungeKutta(tableau, robertson, 3, { rtol: 1e-6, atol: 1e-10, fixedStep: 0 });
      stepper.reset(0, Float64Array.of(1, 0, 0));
      while (stepper.stiffAt === null && stepper.steps < 1e5) expect(stepper.step(1e11)).toBe(true);
      expect(stepper.steps).toBeLessThan(20 * STIFF_STEPS);
      expect(stepper.stiffAt!).toBeLessThan(1);
      expect(stepper.stabilityUse.hLambda).toBeGreaterThan(0.9 * stepper.stabilityUse.limit);
      expect(stepper.failure).toBeNull();
      expect(stepper.step(1e11)).toBe(true);
    });

  it('leaves a non-stiff problem alone over many steps', () => {
    const stepper = new ExplicitRungeKutta(methods.dopri5, kepler.derivative, kepler.n, {
      rtol: 1e-6,
      atol: 1e-6,
      fixedStep: 0,
    });
    stepper.reset(0, kepler.y0);
    while (stepper.t < 2000) expect(stepper.step(2000)).toBe(true);
    expect(stepper.steps).toBeGreaterThan(20 * STIFF_STEPS);
    expect(stepper.stiffAt).toBeNull();
  });
});

/** Robertson's kinetics as a model, for the engine's side of stiffness. */
const robertsonModel = (method: 'dopri5' | 'rodas5p' | 'auto') =>
  oscillatorModel(() => [], {
    stateNames: ['a', 'b', 'c'],
    observableNames: [],
    observableInfo: {},
    invariants: [],
    defaults: { tEnd: 1e5, every: 100 },
    solverDefaults: { method, rtol: 1e-6, atol: 1e-10, dt: 0.01 },
    create: () => ({
      initialState: () => Float64Array.of(1, 0, 0),
      derivative: robertson,
      observe: () => undefined,
      events: [],
    }),
  });

describe('a stiff run on the engine', () => {
  it('stops an explicit method that crawls, within a few thousand steps, naming stiffness and the implicit method', () => {
    const model = robertsonModel('dopri5');
    const run = createRun(model, {}, { solver: null, every: model.defaults.every });
    run.advanceTo(model.defaults.tEnd);
    expect(run.status).toBe('failed');
    expect(run.message).toMatch(
      /^the problem is stiff for dopri5: from t = .* s its step has been held at the method's stability limit, and one sample interval \(100 s\) took more than 5000 steps; use an implicit method \(rodas5p or radau9\), or auto: /,
    );
    // Stopped within two sample intervals' steps: milliseconds of work (the bench times runs, tests do not).
    expect(run.stats.steps).toBeLessThan(2 * CRAWL_STEPS);
  });

  it('runs the same problem to its end with rodas5p', () => {
    const model = robertsonModel('rodas5p');
    const run = createRun(model, {}, { solver: null, every: model.defaults.every });
    run.advanceTo(model.defaults.tEnd);
    expect(run.status).toBe('running');
    expect(run.t).toBe(model.defaults.tEnd);
    expect(run.stats.steps).toBeLessThan(500);
  });

  it('switches once under auto, reporting the event stiff, and ends where rodas5p does', () => {
    const run = (method: 'rodas5p' | 'auto') => {
      const model = robertsonModel(method);
      const simulation = createRun(model, {}, { solver: null, every: model.defaults.every });
      simulation.advanceTo(model.defaults.tEnd);
      return simulation;
    };
    const implicit = run('rodas5p');
    const auto = run('auto');
    expect(auto.t).toBe(implicit.t);
    const events = auto.drainEvents();
    expect(events.map((event) => event.name)).toEqual([STIFF_EVENT]);
    expect(events[0]!.t).toBeLessThan(1);
    expect(events[0]!.values.h_lambda).toBeGreaterThan(0.9 * events[0]!.values.limit!);
    implicit.state.forEach((value, i) =>
      expect(Math.abs(auto.state[i]! - value)).toBeLessThan(1e-6 * Math.max(value, 1e-4)),
    );
    expect(auto.stats.jacobians).toBeGreaterThan(0);
    expect(auto.stats.steps!).toBeLessThan(implicit.stats.steps! + 20 * STIFF_STEPS);
  });

  it('never leaves DOPRI5 under auto on a problem that is not stiff: the same steps and the same numbers', () => {
    const run = (method: 'dopri5' | 'auto') => {
      const model = oscillatorModel(() => [], { solverDefaults: { method, rtol: 1e-9, atol: 1e-12, dt: 0.01 } });
      const simulation = createRun(model, { x0: 1 }, { solver: null, every: 0.1, tEnd: 500 });
      simulation.advanceTo(500);
      return simulation;
    };
    const explicit = run('dopri5');
    const auto = run('auto');
    expect(auto.drainEvents()).toEqual([]);
    expect(Array.from(auto.state)).toEqual(Array.from(explicit.state));
    expect(auto.stats).toEqual({ ...explicit.stats, jacobians: 0, factorizations: 0 });
  });
});
