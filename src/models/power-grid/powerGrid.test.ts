import { describe, expect, it } from 'vitest';
import { type RunResult, runModel } from '../../engine/run';
import { equalArea } from './equalArea';
import { gridParams, powerGrid } from './model';

const base = gridParams.defaults;
const undamped = { ...base, D1: 0, D2: 0 };
const column = (result: RunResult, name: string) => result.rows.map((row) => row[result.columns.indexOf(name)]!);
const noFault = { t_fault: 10000, t_clear: 10000 };

describe('power-grid: locking and slipping', () => {
  it.each([0.2, 0.5, 0.9])(
    'P = %s ≤ a12: the machines lock at δ12 = asin(P/a12) and return there after a cleared fault',
    (P) => {
      const params = { ...base, P1: P, P2: -P, a12: 1, D1: 0.5, D2: 0.5, t_fault: 2, t_clear: 2.1 };
      const result = runModel(powerGrid, params, { tEnd: 80, every: 0.1, solver: null });
      const delta12 = column(result, 'delta12');
      expect(delta12[0]).toBeCloseTo(Math.asin(P), 12);
      // The fault knocks it away; damping brings it back to the same equilibrium.
      expect(Math.max(...delta12)).toBeGreaterThan(Math.asin(P) + 0.01);
      expect(Math.abs(delta12.at(-1)! - Math.asin(P))).toBeLessThan(1e-4);
      expect(Math.abs(column(result, 'domega_1').at(-1)!)).toBeLessThan(1e-4);
    },
  );

  it('P > a12: no equilibrium exists and the machines slip (δ12 grows without bound)', () => {
    const params = { ...base, P1: 1.2, P2: -1.2, a12: 1, ...noFault };
    expect(powerGrid.warnings!(params)[0]).toMatch(/no synchronous state/);
    const delta12 = column(runModel(powerGrid, params, { tEnd: 60, every: 0.1, solver: null }), 'delta12');
    expect(delta12.at(-1)!).toBeGreaterThan(20 * Math.PI);
  });

  it('unequal machines lock where the one-machine equivalent says: sin δ12 = Peq/a12 with no net power', () => {
    const params = { ...base, M1: 4, M2: 1, P1: 0.6, P2: -0.6, D1: 0.4, D2: 0.1, a12: 1.5, ...noFault };
    const result = runModel(powerGrid, params, { tEnd: 5, every: 0.5, solver: null });
    for (const value of column(result, 'delta12')) expect(value).toBeCloseTo(Math.asin(0.6 / 1.5), 10);
  });
});

describe('power-grid: the equal-area criterion (D = 0, full outage)', () => {
  const P = 0.5;
  const delta0 = Math.asin(P);
  // The catalogue's closed form, independent of the model's code.
  const criticalAngle = Math.acos((Math.PI - 2 * delta0) * Math.sin(delta0) - Math.cos(delta0));
  // During the outage Meq δ̈ = P from rest: δ = δ0 + P t²/(2 Meq), Meq = ½ for two unit machines.
  const criticalTime = Math.sqrt((2 * 0.5 * (criticalAngle - delta0)) / P);

  it('gives the closed-form critical clearing angle and time', () => {
    const analysis = powerGrid.analysis!({ ...undamped, P1: P, P2: -P }).equalArea;
    expect(analysis!.criticalAngle).toBeCloseTo(criticalAngle, 12);
    expect(analysis!.criticalTime).toBeCloseTo(criticalTime, 12);
  });

  it('clearing 1 % before the critical time keeps synchronism; 1 % after, it is lost', () => {
    const run = (fraction: number) => {
      const params = { ...undamped, P1: P, P2: -P, t_fault: 1, t_clear: 1 + fraction * criticalTime };
      const result = runModel(powerGrid, params, { tEnd: 30, every: 0.01, solver: null });
      return { result, max: Math.max(...column(result, 'delta12')) };
    };
    const early = run(0.99);
    const late = run(1.01);
    expect(early.max).toBeLessThan(Math.PI - delta0);
    expect(late.max).toBeGreaterThan(4 * Math.PI);
    // The clearing angle the run recorded agrees with the outage's closed form.
    const clear = early.result.events.find((event) => event.name === 'clear')!;
    expect(clear.values.delta12).toBeCloseTo(delta0 + (P * (0.99 * criticalTime) ** 2) / (2 * 0.5), 8);
  });

  it('with a partial fault, the integrated critical time sits between the located runs', () => {
    const f = 0.3;
    const c = equalArea(1, 1, P, -P, 1, f)!;
    expect(c.criticalTime).not.toBeNull();
    const max = (fraction: number) =>
      Math.max(
        ...column(
          runModel(
            powerGrid,
            { ...undamped, P1: P, P2: -P, fault_factor: f, t_fault: 1, t_clear: 1 + fraction * c.criticalTime! },
            { tEnd: 40, every: 0.01, solver: null },
          ),
          'delta12',
        ),
      );
    expect(max(0.99)).toBeLessThan(Math.PI - delta0);
    expect(max(1.01)).toBeGreaterThan(4 * Math.PI);
  });

  it('a fault the remaining lines can ride out has no critical time', () => {
    expect(equalArea(1, 1, 0.5, -0.5, 1, 0.8)!.criticalTime).toBeNull();
  });
});

describe('power-grid: energy', () => {
  it('is conserved with D = 0 and no fault (slipping machines, t = 0…40), to 1e-9 of its terms', () => {
    const result = runModel(
      powerGrid,
      { ...undamped, P1: 1.3, P2: -1.3, ...noFault },
      { tEnd: 40, every: 0.1, solver: null },
    );
    expect(result.invariants.E!.conserved).toBe(true);
    // E starts at 0 and is the difference of kinetic and potential terms that grow with the slip (the pair
    // accelerates apart, δ12 ≈ P t²), and the solver's error in δ is relative to δ,
    // so its drift is measured against the size of those terms, Σ|Pi δi|.
    const delta12 = column(result, 'delta12');
    const scale = 1.3 * Math.max(...delta12);
    expect(scale).toBeGreaterThan(100);
    expect(result.invariants.E!.largest / scale).toBeLessThan(1e-9);
  });

  it('stays constant while two undamped machines swing after a cleared fault', () => {
    const result = runModel(
      powerGrid,
      { ...undamped, t_fault: 1, t_clear: 2 },
      { tEnd: 100, every: 0.05, solver: null },
    );
    const t = column(result, 't');
    const energy = column(result, 'E').filter((_, i) => t[i]! >= 2);
    const delta12 = column(result, 'delta12').filter((_, i) => t[i]! >= 2);
    expect(Math.max(...delta12) - Math.min(...delta12)).toBeGreaterThan(1);
    expect(Math.max(...energy) - Math.min(...energy)).toBeLessThan(1e-9);
  });

  it('is conserved on a 6-machine complete grid swinging after a fault, once the fault is cleared', () => {
    const params = {
      ...undamped,
      n: 6,
      topology: 'complete',
      a: 1,
      P1: 0.4,
      P2: -0.4,
      fault_factor: 0.5,
      t_fault: 0.5,
      t_clear: 1,
    };
    const result = runModel(powerGrid, params, { tEnd: 50, every: 0.1, solver: null });
    expect(result.columns.slice(1, 13)).toEqual([
      ...[1, 2, 3, 4, 5, 6].map((i) => `delta_${i}`),
      ...[1, 2, 3, 4, 5, 6].map((i) => `domega_${i}`),
    ]);
    const t = column(result, 't');
    const energy = column(result, 'E').filter((_, i) => t[i]! >= 1);
    const spread = Math.max(...energy) - Math.min(...energy);
    expect(spread).toBeLessThan(1e-8 * Math.max(1, Math.abs(energy[0]!)));
    expect(Math.max(...column(result, 'domega_1').map(Math.abs))).toBeGreaterThan(0.05);
  });

  it('is conserved within each phase of a partial fault, measured with the lines of that phase, and jumps at the switches', () => {
    // Undamped, the energy with the lines as they are is constant between switches; at t_fault the
    // potential term drops to fault_factor of itself, at t_clear it comes back. Samples fall on both
    // switching times, which belong to the phase they start (the fault is on at t_fault, off at t_clear).
    const result = runModel(
      powerGrid,
      { ...undamped, fault_factor: 0.5, t_fault: 1, t_clear: 2 },
      { tEnd: 4, every: 0.25, solver: null },
    );
    const t = column(result, 't');
    const energy = column(result, 'E');
    const phase = (lo: number, hi: number) => energy.filter((_, i) => t[i]! >= lo && t[i]! < hi);
    const before = phase(0, 1);
    const during = phase(1, 2);
    const after = phase(2, 5);
    expect(during[0]).toBe(energy[t.indexOf(1)]);
    for (const values of [before, during, after]) expect(Math.max(...values) - Math.min(...values)).toBeLessThan(1e-10);
    // δ is continuous at t_fault, so the jump is the potential term's lost half: 0.5 a12 (1 − cos δ12).
    const delta12 = column(result, 'delta12')[t.indexOf(1)]!;
    expect(before[0]! - during[0]!).toBeCloseTo(0.5 * (1 - Math.cos(delta12)), 10);
    expect(result.events.map((event) => [event.name, event.t])).toEqual([
      ['fault', 1],
      ['clear', 2],
    ]);
  });

  it('rejects a pair topology for more than two machines and a fault cleared before it starts', () => {
    expect(powerGrid.checkParams!({ ...base, n: 5, topology: 'pair' })).toMatch(/topology = pair.*n = 5/);
    expect(powerGrid.checkParams!({ ...base, t_fault: 5, t_clear: 4 })).toMatch(/t_clear = 4.*t_fault = 5/);
  });
});
