import { lusolve, matrix } from 'mathjs';
import { describe, expect, it } from 'vitest';
import { STEP_ABORTED } from '../../core/model';
import { runModel } from '../../engine/run';
import { heatPlate, plateParams } from './model';
import { type Boundaries, GridOperator } from '../../pde/gridOperator';
import { SolverWorkspace, conjugateGradient, jacobi, successiveOverRelaxation } from '../../pde/linearSolvers';
import { Multigrid } from '../../pde/multigrid';

const defaults = plateParams.defaults;
const allEdges = (values: Record<string, number | string>) =>
  Object.fromEntries(
    ['left', 'right', 'bottom', 'top'].flatMap((edge) =>
      Object.entries(values).map(([key, value]) => [`${key}_${edge}`, value]),
    ),
  );

function run(overrides: Record<string, number | string>, tEnd: number, every: number, extras?: Set<string>) {
  return runModel(
    heatPlate,
    { ...defaults, ...overrides },
    { tEnd, every, solver: null, ...(extras ? { extras } : {}) },
  );
}

const last = (result: ReturnType<typeof run>) => result.rows[result.rows.length - 1]!;
const column = (result: ReturnType<typeof run>, name: string) => result.columns.indexOf(name);

/** Discrete eigenvalue of −α L_h for the sine mode with Dirichlet edges. */
function discreteRate(n: number, L: number, alpha: number): number {
  const h = L / (n - 1);
  return alpha * 2 * (4 / (h * h)) * Math.sin((Math.PI * h) / (2 * L)) ** 2;
}

describe('heat-plate facts', () => {
  for (const n of [9, 17, 33, 65]) {
    it(`steady centre temperature is T1/4 with one edge at T1 (${n}×${n})`, () => {
      // Backward Euler with an enormous step reaches the steady state in a few steps.
      const result = run({ nx: n, ny: n, scheme: 'implicit', dt: 1e9, tol: 1e-12 }, 3e9, 1e9);
      expect(Math.abs(last(result)[column(result, 'T_center')]! - 25)).toBeLessThan(1e-8);
    });
  }

  for (const scheme of ['explicit', 'implicit', 'crank-nicolson'] as const) {
    it(`${scheme}: the sine mode decays exactly as the scheme's discrete factor`, () => {
      const n = 17;
      const alpha = 1e-4;
      const h = 1 / (n - 1);
      const dt = ((scheme === 'explicit' ? 0.2 : 2) * (h * h)) / alpha;
      const steps = 40;
      const result = run({ nx: n, ny: n, scheme, dt, ic: 'sine', T0: 1, T_bottom: 0, tol: 1e-13 }, steps * dt, dt);
      const lambda = discreteRate(n, 1, alpha);
      const factor =
        scheme === 'explicit'
          ? 1 - lambda * dt
          : scheme === 'implicit'
            ? 1 / (1 + lambda * dt)
            : (1 - (lambda * dt) / 2) / (1 + (lambda * dt) / 2);
      const centre = last(result)[column(result, 'T_center')]!;
      expect(Math.abs(centre - factor ** steps) / factor ** steps).toBeLessThan(1e-9);
    });
  }

  it('is second order in space: the sine mode approaches exp(−απ²(1/Lx² + 1/Ly²) t)', () => {
    const errors = [9, 17, 33].map((n) => {
      const alpha = 1e-4;
      const tEnd = 1000;
      const result = run(
        { nx: n, ny: n, Lx: 1, Ly: 0.5, scheme: 'crank-nicolson', dt: 1, ic: 'sine', T0: 1, T_bottom: 0, tol: 1e-13 },
        tEnd,
        tEnd,
      );
      const exact = Math.exp(-alpha * Math.PI ** 2 * (1 + 4) * tEnd);
      return Math.abs(last(result)[column(result, 'T_center')]! - exact);
    });
    for (let i = 1; i < errors.length; i++)
      expect(Math.abs(Math.log2(errors[i - 1]! / errors[i]!) - 2)).toBeLessThan(0.1);
  });

  for (const [scheme, order] of [
    ['implicit', 1],
    ['crank-nicolson', 2],
  ] as const) {
    it(`${scheme} is of order ${order} in time`, () => {
      const n = 17;
      const alpha = 1e-4;
      const tEnd = 2000;
      const lambda = discreteRate(n, 1, alpha);
      const exact = Math.exp(-lambda * tEnd);
      const errors = [200, 100, 50].map((dt) => {
        const result = run({ nx: n, ny: n, scheme, dt, ic: 'sine', T0: 1, T_bottom: 0, tol: 1e-13 }, tEnd, tEnd);
        return Math.abs(last(result)[column(result, 'T_center')]! - exact);
      });
      for (let i = 1; i < errors.length; i++)
        expect(Math.abs(Math.log2(errors[i - 1]! / errors[i]!) - order)).toBeLessThan(0.125);
    });
  }

  for (const scheme of ['implicit', 'crank-nicolson'] as const) {
    it(`${scheme} stays stable at Fourier number 10`, () => {
      const dt = (10 * (1 / 64) ** 2) / 1e-4;
      const result = run({ scheme, dt, ic: 'hot-spot', T0: 500 }, 100 * dt, 10 * dt);
      expect(result.status).toBe('completed');
      expect(result.analysis.fourier).toBeCloseTo(10, 10);
      for (const row of result.rows) expect(row[column(result, 'T_max')]!).toBeLessThanOrEqual(500 + 1e-9);
    });
  }

  it('stops an explicit run above its limit before anything is non-finite, naming the Fourier number', () => {
    const limit = (1 / 64) ** 2 / (4 * 1e-4);
    const result = run({ scheme: 'explicit', dt: 1.2 * limit }, 1e6, limit);
    expect(result.status).toBe('failed');
    expect(result.message).toMatch(/unstable at Fourier number Fo = 0\.3 > 0\.25/);
    for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
    expect(heatPlate.warnings!({ ...defaults, scheme: 'explicit', dt: 1.2 * limit })[0]).toMatch(/Fo = 0\.3 > 0\.25/);
    expect(heatPlate.warnings!({ ...defaults, scheme: 'explicit' })).toEqual([]);
  });

  it('stops an explicit run that a Robin edge makes unstable at Fo = 1/4, while its numbers are finite', () => {
    // Run to 3600 s at the Fourier limit, the run grew to 1e307 and then to NaN; it must end as failed, not completed.
    const fourierLimit = (1 / 64) ** 2 / (4 * 1e-4);
    const result = run({ scheme: 'explicit', bc_left: 'robin', h_left: 50, dt: fourierLimit }, 3600, 10);
    expect(result.status).toBe('failed');
    expect(result.message).toMatch(/unstable at Δt = 0\.6104 s: .*Robin.*t = \d+(\.\d+)? s/);
    for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
  });

  it('takes the step the Robin edges lower at dt = 0, so the cooling preset run explicit is stable', () => {
    // Gershgorin on the 65² unit plate with h = 50 (β = 50) on every edge: 2/(α(8/Δ² + 4β/Δ)), Δ = 1/64.
    const cooling = { ...defaults, T0: 100, ...allEdges({ bc: 'robin', h: 50 }), scheme: 'explicit' as const };
    const bound = 2 / (1e-4 * (8 * 64 * 64 + 4 * 50 * 64));
    const analysis = heatPlate.analysis!(cooling);
    expect(analysis.explicitLimitWithEdges).toBeCloseTo(bound, 14);
    expect(analysis.dt).toBeCloseTo(bound, 14);
    expect(heatPlate.warnings!(cooling)).toEqual([]);
    const result = run(cooling, 3600, 600);
    expect(result.status).toBe('completed');
    // Cooling towards the 0 °C ambient: T_max never rises above T0 and T_mean falls every row.
    const mean = result.rows.map((row) => row[column(result, 'T_mean')]!);
    for (const row of result.rows) expect(row[column(result, 'T_max')]!).toBeLessThanOrEqual(100);
    for (let k = 1; k < mean.length; k++) expect(mean[k]!).toBeLessThan(mean[k - 1]!);
  });

  it('warns of the limit the Robin edges lower, and the cooling preset at the Fourier limit fails at its last row', () => {
    const fourierLimit = (1 / 64) ** 2 / (4 * 1e-4);
    const cooling = {
      ...defaults,
      T0: 100,
      ...allEdges({ bc: 'robin', h: 50 }),
      scheme: 'explicit' as const,
      dt: fourierLimit,
    };
    const bound = 2 / (1e-4 * (8 * 64 * 64 + 4 * 50 * 64));
    expect(heatPlate.analysis!(cooling).explicitLimit).toBeCloseTo(fourierLimit, 14);
    expect(heatPlate.warnings!(cooling)).toEqual([
      expect.stringMatching(/within Fo ≤ 0\.25, but the Robin edges' film coefficients lower .*Δt ≤ 0\.4389 s/),
    ]);
    expect(heatPlate.warnings!({ ...cooling, dt: 0.99 * bound })).toEqual([]);
    expect(heatPlate.warnings!({ ...cooling, scheme: 'crank-nicolson' })).toEqual([]);

    const result = run(cooling, 3600, 600);
    expect(result.status).toBe('failed');
    for (const row of result.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
    // The message's time is the last row's, to the digits the row prints.
    const stoppedAt = Number(/at t = ([\d.e+-]+) s, so the run stopped/.exec(result.message!)![1]);
    expect(stoppedAt).toBe(Number(last(result)[0]!.toPrecision(12)));
  });

  it('runs the explicit scheme stably with a Robin edge below the bound 2/(α(4/Δx² + 4/Δy² + 2β/Δx))', () => {
    const h = 1 / 64;
    const dt = 2 / (1e-4 * (8 / (h * h) + (2 * 50) / h));
    const result = run({ scheme: 'explicit', bc_left: 'robin', h_left: 50, dt }, 3600, 100);
    expect(result.status).toBe('completed');
    for (const row of result.rows) expect(row[column(result, 'T_max')]!).toBeLessThanOrEqual(100);
  });

  it('runs the explicit scheme at its limit (dt = 0) stably', () => {
    const result = run({ scheme: 'explicit' }, 2000, 100);
    expect(result.status).toBe('completed');
    expect(result.analysis.fourier).toBeCloseTo(0.25, 14);
    for (const row of result.rows) expect(row[column(result, 'T_max')]!).toBeLessThanOrEqual(100);
  });

  for (const scheme of ['explicit', 'crank-nicolson'] as const) {
    it(`${scheme}: an insulated plate keeps its heat`, () => {
      const insulated = {
        ...allEdges({ bc: 'neumann', q: 0 }),
        ic: 'hot-spot',
        T0: 100,
        scheme,
        tol: 1e-12,
        ...(scheme === 'explicit' ? {} : { dt: 20 }),
      };
      const result = run(insulated, 5000, 500);
      expect(result.invariants.T_mean!.conserved).toBe(true);
      expect(result.invariants.T_mean!.largest).toBeLessThan(scheme === 'explicit' ? 1e-13 : 1e-10);
      // ... while the hot spot spreads out.
      expect(last(result)[column(result, 'T_max')]!).toBeLessThan(50);
    });
  }

  it('a Robin edge cools the plate at the rate its h gives (slowest mode, μ tan μ = Bi)', () => {
    const [k, h, Ly, alpha] = [1, 0.5, 1, 1e-4];
    const Bi = (h * Ly) / k;
    let mu = Math.sqrt(Bi);
    for (let i = 0; i < 50; i++) mu -= (mu * Math.tan(mu) - Bi) / (Math.tan(mu) + mu / Math.cos(mu) ** 2);
    const rate = (alpha * mu * mu) / (Ly * Ly);
    const params = {
      ...allEdges({ bc: 'neumann', q: 0 }),
      bc_bottom: 'robin',
      h_bottom: h,
      Tinf_bottom: 0,
      T0: 100,
      nx: 9,
      ny: 129,
      dt: 20,
      tol: 1e-12,
      solver: 'cg',
    };
    const result = run(params, 8000, 2000);
    const mean = result.rows.map((row) => row[column(result, 'T_mean')]!);
    // After the fast modes have died out, ln T_mean falls at the slowest rate.
    const measured = Math.log(mean[2]! / mean[4]!) / 4000;
    expect(Math.abs(measured - rate) / rate).toBeLessThan(2e-3);
  });

  it('holds the exact linear steady states of Neumann and Robin edges', () => {
    const insulatedTopBottom = {
      bc_top: 'neumann',
      q_top: 0,
      bc_bottom: 'neumann',
      q_bottom: 0,
      bc_right: 'dirichlet',
      T_right: 0,
    };
    const steady = { scheme: 'implicit', dt: 1e9, tol: 1e-13, nx: 17, ny: 9, k: 2 };
    const neumann = run(
      { ...insulatedTopBottom, ...steady, bc_left: 'neumann', q_left: 50 },
      4e9,
      4e9,
      new Set(['field']),
    );
    const robin = run(
      { ...insulatedTopBottom, ...steady, bc_left: 'robin', h_left: 3, Tinf_left: 100 },
      4e9,
      4e9,
      new Set(['field']),
    );
    const slopeRobin = (3 * 100) / (3 * 1 + 2);
    for (const [result, temperature] of [
      [neumann, (x: number) => (50 * (1 - x)) / 2],
      [robin, (x: number) => slopeRobin * (1 - x)],
    ] as const) {
      const field = result.field as { nx: number; ny: number; values: number[] };
      field.values.forEach((value, p) =>
        expect(Math.abs(value - temperature((p % field.nx) / (field.nx - 1)))).toBeLessThan(1e-7),
      );
    }
  });

  it('gives Dirichlet corners the mean of their two edges', () => {
    const result = run({ nx: 5, ny: 5, T_left: 40 }, 0, 1, new Set(['field']));
    const { values } = result.field as { values: number[] };
    expect(values[0]).toBe(70);
    expect(values[4]).toBe(50);
    expect(values[20]).toBe(20);
  });
});

describe('linear solvers', () => {
  const boundaries: Boundaries = {
    left: { kind: 'neumann', temperature: 0, flux: 5, beta: 0, ambient: 0 },
    right: { kind: 'robin', temperature: 0, flux: 0, beta: 2, ambient: 30 },
    bottom: { kind: 'dirichlet', temperature: 100, flux: 0, beta: 0, ambient: 0 },
    top: { kind: 'neumann', temperature: 0, flux: 0, beta: 0, ambient: 0 },
  };
  const op = new GridOperator(9, 7, 1 / 8, 1 / 6, 0.05, boundaries);
  const b = new Float64Array(op.size).map((_, p) => (op.fixed[p] ? 100 : 10 + Math.sin(p)));

  // The direct solution: M as a dense matrix (its columns are M applied to unit vectors).
  const columns = Array.from({ length: op.size }, (_, q) => {
    const unit = new Float64Array(op.size);
    unit[q] = 1;
    const out = new Float64Array(op.size);
    op.apply(unit, out);
    return out;
  });
  const dense = Array.from({ length: op.size }, (_, p) => columns.map((column) => column[p]!));
  const direct = (lusolve(matrix(dense), Array.from(b)) as unknown as { toArray(): number[][] })
    .toArray()
    .map((row) => row[0]!);

  const solvers = {
    jacobi: (x: Float64Array, abortAt?: number) =>
      jacobi(op, x, b, 1e-13, 100000, new SolverWorkspace(op.size), abortAt),
    'gauss-seidel': (x: Float64Array, abortAt?: number) =>
      successiveOverRelaxation(op, x, b, 1, 1e-13, 100000, new SolverWorkspace(op.size), abortAt),
    sor: (x: Float64Array, abortAt?: number) =>
      successiveOverRelaxation(op, x, b, 1.5, 1e-13, 100000, new SolverWorkspace(op.size), abortAt),
    cg: (x: Float64Array, abortAt?: number) =>
      conjugateGradient(op, x, b, 1e-13, 10000, new SolverWorkspace(op.size), abortAt),
    multigrid: (x: Float64Array, abortAt?: number) => new Multigrid(op).solve(x, b, 1e-13, 100, abortAt),
  };
  for (const [name, solve] of Object.entries(solvers)) {
    it(`${name} converges to the direct solution (mixed boundaries, 9 × 7)`, () => {
      const x = new Float64Array(op.size).map((_, p) => (op.fixed[p] ? 100 : 0));
      const result = solve(x);
      expect(result.converged).toBe(true);
      expect(result.aborted).toBe(false);
      x.forEach((value, p) => expect(Math.abs(value - direct[p]!)).toBeLessThan(1e-9));
    });

    it(`${name} gives up at an abortAt already past, saying so instead of converging`, () => {
      const x = new Float64Array(op.size).map((_, p) => (op.fixed[p] ? 100 : 0));
      const result = solve(x, performance.now() - 1);
      expect(result.aborted).toBe(true);
      expect(result.converged).toBe(false);
    });
  }

  it('a plate step still solving at its abortAt gives up with the field untouched, and the next step is whole', () => {
    const params = { ...defaults, scheme: 'implicit' as const, solver: 'jacobi' as const, dt: 10, tol: 1e-8 };
    const plate = heatPlate.create(params);
    const before = plate.state.slice();
    expect(plate.step(0, plate.dt, performance.now() - 1)).toBe(STEP_ABORTED);
    expect(plate.state).toEqual(before);
    // Retried without a limit, the step is the one a plate never cut takes.
    const uncut = heatPlate.create(params);
    expect(plate.step(0, plate.dt)).toBeNull();
    expect(uncut.step(0, uncut.dt)).toBeNull();
    expect(plate.state).toEqual(uncut.state);
  });

  it('multigrid at a small Fourier number (over-relaxed smoothing alone) matches the direct solution too', () => {
    const small = new GridOperator(9, 7, 1 / 8, 1 / 6, 0.002, boundaries);
    const unit = (q: number) => {
      const v = new Float64Array(small.size);
      v[q] = 1;
      const out = new Float64Array(small.size);
      small.apply(v, out);
      return out;
    };
    const smallColumns = Array.from({ length: small.size }, (_, q) => unit(q));
    const smallDense = Array.from({ length: small.size }, (_, p) => smallColumns.map((column) => column[p]!));
    const exact = (lusolve(matrix(smallDense), Array.from(b)) as unknown as { toArray(): number[][] })
      .toArray()
      .map((row) => row[0]!);
    const x = new Float64Array(small.size).map((_, p) => (small.fixed[p] ? 100 : 0));
    const result = new Multigrid(small).solve(x, b, 1e-13, 100);
    expect(result.converged).toBe(true);
    x.forEach((value, p) => expect(Math.abs(value - exact[p]!)).toBeLessThan(1e-9));
  });

  it('W·M is symmetric, so CG applies and the insulated plate conserves heat', () => {
    for (let p = 0; p < op.size; p++)
      for (let q = 0; q < op.size; q++) {
        if (op.fixed[p] || op.fixed[q]) continue;
        expect(op.weight[p]! * dense[p]![q]!).toBeCloseTo(op.weight[q]! * dense[q]![p]!, 13);
      }
  });

  it('multigrid needs at most 10 V-cycles for 1e-8 at Fo = 100 on 129², 257² and 513²', () => {
    for (const n of [129, 257, 513]) {
      const h = 1 / (n - 1);
      const fine = new GridOperator(n, n, h, h, 100 * h * h, {
        ...boundaries,
        left: { ...boundaries.left, kind: 'dirichlet' },
      });
      const x = new Float64Array(fine.size);
      const rhs = new Float64Array(fine.size).map((_, p) => (fine.fixed[p] ? 0 : 1));
      const result = new Multigrid(fine).solve(x, rhs, 1e-8, 50);
      expect(result.converged).toBe(true);
      expect(result.iterations).toBeLessThanOrEqual(10);
    }
  });
});
