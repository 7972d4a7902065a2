import { describe, expect, it } from 'vitest';
import { defaultParams } from '../../core/params';
import { createRun } from '../../engine/createRun';
import { type ViscoelasticParams, viscoelastic, viscoelasticAnalysis } from './model';

const defaults = defaultParams(viscoelastic.params) as unknown as ViscoelasticParams;

/** Samples of one column by name, with their times. */
function run(params: ViscoelasticParams, tEnd: number, every: number) {
  const simulation = createRun(viscoelastic, params, { solver: null, every, tEnd });
  const columns = simulation.columns;
  const rows: number[][] = [];
  simulation.advanceTo(tEnd, (t, state, observables) => rows.push([t, ...state, ...observables]));
  const column = (name: string) => rows.map((row) => row[columns.indexOf(name)]!);
  return { simulation, t: column('t'), column, events: simulation.drainEvents() };
}

/** Largest |a − b| relative to the largest |b|. */
function relativeError(a: readonly number[], b: readonly number[]): number {
  const scale = Math.max(...b.map(Math.abs));
  return Math.max(...a.map((value, i) => Math.abs(value - b[i]!))) / scale;
}

// Closed forms written from the constitutive laws (the catalogue's facts), not from the model's code.
describe('viscoelastic: the closed forms of the catalogue', () => {
  const cases = [
    { E1: 1e6, E2: 1e6, eta: 1e6 },
    { E1: 3e8, E2: 5e7, eta: 2e9 },
  ];
  for (const { E1, E2, eta } of cases) {
    it(`Maxwell relaxes as σ0 e^{−t/τ}, σ(τ)/σ0 = e⁻¹ (E1 = ${E1}, η = ${eta})`, () => {
      const params = { ...defaults, E1, eta, solid: 'maxwell' as const, test: 'relaxation' as const };
      const tau = eta / E1;
      const { t, column } = run(params, 5 * tau, tau / 20);
      const exact = t.map((time) => E1 * params.eps0 * Math.exp(-time / tau));
      expect(relativeError(column('sigma'), exact)).toBeLessThan(1e-8);
      expect(column('sigma')[20]! / column('sigma')[0]!).toBeCloseTo(Math.exp(-1), 8);
      expect(column('eps').every((value) => value === params.eps0)).toBe(true);
    });

    it(`Kelvin–Voigt creeps as (σ0/E1)(1 − e^{−t/τ}) and recovers as e^{−(t − t_u)/τ} (E1 = ${E1}, η = ${eta})`, () => {
      const tau = eta / E1;
      const params = {
        ...defaults,
        E1,
        eta,
        solid: 'kelvin-voigt' as const,
        test: 'creep' as const,
        t_unload: 2 * tau,
      };
      const { t, column, events } = run(params, 5 * tau, tau / 20);
      const atUnload = (params.sigma0 / E1) * (1 - Math.exp(-2));
      const exact = t.map((time) =>
        time < 2 * tau
          ? (params.sigma0 / E1) * (1 - Math.exp(-time / tau))
          : atUnload * Math.exp(-(time - 2 * tau) / tau),
      );
      expect(relativeError(column('eps'), exact)).toBeLessThan(1e-8);
      expect(events.map((event) => event.name)).toEqual(['unload']);
      expect(events[0]!.t).toBe(2 * tau);
    });

    it(`the SLS relaxes as E_rel = E1 + E2 e^{−t E2/η} and creeps from 1/(E1 + E2) to 1/E1 (E1 = ${E1}, E2 = ${E2})`, () => {
      const tau = eta / E2;
      const relaxation = run({ ...defaults, E1, E2, eta, solid: 'sls', test: 'relaxation' }, 5 * tau, tau / 20);
      const exact = relaxation.t.map((time) => E1 + E2 * Math.exp(-time / tau));
      expect(relativeError(relaxation.column('Erel'), exact)).toBeLessThan(1e-8);
      const retardation = (eta * (E1 + E2)) / (E1 * E2);
      const creep = run({ ...defaults, E1, E2, eta, solid: 'sls', test: 'creep' }, 30 * retardation, retardation / 10);
      const J = creep.column('J');
      expect(J[0]!).toBeCloseTo(1 / (E1 + E2), 20);
      expect(Math.abs(J[J.length - 1]! * E1 - 1)).toBeLessThan(1e-9);
      const exactJ = creep.t.map((time) => 1 / E1 - (E2 / (E1 * (E1 + E2))) * Math.exp(-time / retardation));
      expect(relativeError(J, exactJ)).toBeLessThan(1e-8);
    });

    it(`Maxwell creeps without end as ε = σ0/E1 + σ0 t/η and keeps σ0 t_u/η after unloading (E1 = ${E1})`, () => {
      const tau = eta / E1;
      const params = { ...defaults, E1, eta, test: 'creep' as const, t_unload: 3 * tau };
      const { t, column } = run(params, 6 * tau, tau / 10);
      const exact = t.map((time) =>
        time < 3 * tau ? params.sigma0 / E1 + (params.sigma0 * time) / eta : (params.sigma0 * 3 * tau) / eta,
      );
      expect(relativeError(column('eps'), exact)).toBeLessThan(1e-9);
    });
  }
});

describe('viscoelastic: the dynamic test', () => {
  for (const model of ['maxwell', 'kelvin-voigt', 'sls'] as const)
    it(`${model}: the steady cycle's stress leads the strain by δ with tan δ = E″/E′, its amplitude ε0 √(E′² + E″²)`, () => {
      const params = { ...defaults, solid: model, test: 'dynamic' as const, omega: 2, E1: 1e6, E2: 4e6, eta: 1e6 };
      const { E_storage, E_loss, tan_delta } = viscoelasticAnalysis(params);
      // The SLS's moduli from its catalogue formula, with τ = η/E2.
      if (model === 'sls') {
        const wt = (params.omega * params.eta) / params.E2;
        expect(E_storage).toBeCloseTo(params.E1 + (params.E2 * wt * wt) / (1 + wt * wt), 6);
        expect(E_loss).toBeCloseTo((params.E2 * wt) / (1 + wt * wt), 6);
      }
      expect(tan_delta).toBeCloseTo(E_loss / E_storage, 14);
      // After the transient (many τ), σ = ε0 (E′ sin ωt + E″ cos ωt).
      const { t, column } = run(params, 40, 0.01);
      const late = t.map((time, i) => [time, i] as const).filter(([time]) => time > 30);
      const steady = late.map(([time]) => params.eps0 * (E_storage * Math.sin(2 * time) + E_loss * Math.cos(2 * time)));
      const sigma = late.map(([, i]) => column('sigma')[i]!);
      expect(relativeError(sigma, steady)).toBeLessThan(1e-7);
    });
});

describe('viscoelastic: a stiff solid', () => {
  it('takes a relaxation time of a microsecond over a run of seconds by switching to the implicit method', () => {
    const params = { ...defaults, E1: 1e10, eta: 1e4 };
    const { simulation, events, column } = run(params, 10, 0.01);
    expect(simulation.status).toBe('running');
    expect(events.map((event) => event.name)).toEqual(['stiff']);
    expect(simulation.stats.steps!).toBeLessThan(5000);
    expect(Math.abs(column('sigma')[1]!)).toBeLessThan(1e-9 * params.E1 * params.eps0);
  });
});
