/** Heat-plate figures for `npm run bench`: kernels against a memory-bound triad, solvers against multigrid. */
import { FieldSimulation } from '../src/engine/fieldSimulation';
import { type PlateParams, heatPlate, plateParams } from '../src/models/heat-plate/model';
import { type Boundaries, GridOperator } from '../src/pde/gridOperator';
import { SolverWorkspace, conjugateGradient, jacobi, successiveOverRelaxation } from '../src/pde/linearSolvers';
import { Multigrid } from '../src/pde/multigrid';
import { best } from './timing';

type Report = (line: string) => void;

const dirichlet = (temperature: number) => ({ kind: 'dirichlet' as const, temperature, flux: 0, beta: 0, ambient: 0 });
const hotBase: Boundaries = { left: dirichlet(0), right: dirichlet(0), bottom: dirichlet(100), top: dirichlet(0) };

function system(n: number, fourier: number) {
  const h = 1 / (n - 1);
  const op = new GridOperator(n, n, h, h, fourier * h * h, hotBase);
  const b = new Float64Array(op.size);
  const x = new Float64Array(op.size);
  for (let j = 0; j < n; j++)
    for (let i = 0; i < n; i++) {
      const p = j * n + i;
      if (op.fixed[p]) x[p] = b[p] = op.dirichletValue(i, j);
      else b[p] = 20;
    }
  return { op, b, x };
}

export function heatPlateBench(report: Report): void {
  // --- explicit kernel against a triad --------------------------------------------------------------------
  {
    const n = 513;
    const size = n * n;
    const h = 1 / (n - 1);
    const op = new GridOperator(n, n, h, h, -0.25 * h * h, hotBase);
    const a = new Float64Array(size);
    const b = new Float64Array(size).fill(1);
    const c = new Float64Array(size).fill(2);
    const field = new Float64Array(size).fill(3);
    const out = new Float64Array(size);
    const triad = () => {
      for (let i = 0; i < size; i++) a[i] = b[i]! + 0.5 * c[i]!;
    };
    const kernel = () => op.apply(field, out);
    let triadTime = Number.POSITIVE_INFINITY;
    let kernelTime = Number.POSITIVE_INFINITY;
    for (let round = 0; round < 5; round++) {
      triadTime = Math.min(triadTime, best(10, triad));
      kernelTime = Math.min(kernelTime, best(10, kernel));
    }
    report(`\nheat plate, explicit step on 513² (5-point stencil, all boundary rows):`);
    report(`  triad a = b + s·c over the same length: ${triadTime.toFixed(2)} ms (baseline 1.00×)`);
    report(
      `  explicit kernel: ${kernelTime.toFixed(2)} ms, ${(triadTime / kernelTime).toFixed(2)}× the triad's speed (goal ≥ 0.3×)`,
    );
  }

  // --- multigrid V-cycles per step at Fo = 100 -------------------------------------------------------------
  report('\nmultigrid V-cycles to tol 1e-8 at Fo = 100 (cold start from zero; warm: the second Crank–Nicolson step):');
  for (const n of [129, 257, 513]) {
    const { op, b, x } = system(n, 100);
    const cold = new Multigrid(op).solve(x, b, 1e-8, 50);
    const params = {
      ...plateParams.defaults,
      nx: n,
      ny: n,
      dt: (100 * (1 / (n - 1)) ** 2) / 1e-4,
      scheme: 'crank-nicolson' as const,
    };
    const plate = new FieldSimulation(heatPlate, params, heatPlate.create(params), { every: 0 });
    plate.advanceTo(2 * plate.dt);
    report(
      `  ${n}²: cold ${cold.iterations} cycles (residual ${cold.residual.toExponential(1)}), warm ${plate.observables[3]} cycles (goal ≤ 8–10)`,
    );
  }

  // --- cold solves to 1e-8 on 511² unknowns at Fo = 100 ----------------------------------------------------
  {
    const n = 513;
    const work = new SolverWorkspace(n * n);
    const timed = (
      solve: (
        x: Float64Array,
        b: Float64Array,
        op: GridOperator,
      ) => { iterations: number; residual: number; converged: boolean },
    ) => {
      const { op, b, x } = system(n, 100);
      const start = performance.now();
      const result = solve(x, b, op);
      return { ...result, ms: performance.now() - start };
    };
    const multigrid = timed((x, b, op) => new Multigrid(op).solve(x, b, 1e-8, 50));
    const cg = timed((x, b, op) => conjugateGradient(op, x, b, 1e-8, 100000, work));
    const h = 1 / (n - 1);
    const c = 100 * h * h;
    const cx = c / (h * h);
    const jacobiRadius = (4 * cx * Math.cos(Math.PI * h)) / (1 + 4 * cx);
    const omega = 2 / (1 + Math.sqrt(1 - jacobiRadius * jacobiRadius));
    const sor = timed((x, b, op) => successiveOverRelaxation(op, x, b, omega, 1e-8, 100000, work));
    // Jacobi converges geometrically: run a while, then extrapolate to 1e-8 from its rate.
    const jacobiRun = timed((x, b, op) => jacobi(op, x, b, 1e-8, 1500, work));
    const rate = jacobiRun.residual ** (1 / jacobiRun.iterations);
    const jacobiIterations = Math.log(1e-8) / Math.log(rate);
    const jacobiMs = (jacobiRun.ms / jacobiRun.iterations) * jacobiIterations;
    report(
      `\ncold solve to 1e-8 on 511² unknowns at Fo = 100 (issue's scale: Jacobi seconds, optimal SOR ≈ 200 ms, CG ≈ 0.6 s, multigrid ≈ 50 ms):`,
    );
    report(`  multigrid  ${multigrid.ms.toFixed(0)} ms, ${multigrid.iterations} V-cycles (baseline 1.00×)`);
    report(
      `  CG         ${cg.ms.toFixed(0)} ms, ${cg.iterations} iterations, ${(cg.ms / multigrid.ms).toFixed(1)}× multigrid's time`,
    );
    report(
      `  SOR ω=${omega.toFixed(4)} ${sor.ms.toFixed(0)} ms, ${sor.iterations} sweeps, ${(sor.ms / multigrid.ms).toFixed(1)}× multigrid's time`,
    );
    report(
      `  Jacobi     ≈ ${(jacobiMs / 1000).toFixed(1)} s (≈ ${Math.round(jacobiIterations)} sweeps, extrapolated from ${jacobiRun.iterations}), ${(jacobiMs / multigrid.ms).toFixed(0)}× multigrid's time`,
    );
  }

  // --- a warm Crank–Nicolson step with multigrid against explicit steps -----------------------------------
  // Interleaved rounds, best of each: the machine's noise hits both sides alike.
  for (const n of [257, 513]) {
    const limit = (1 / (n - 1)) ** 2 / (4 * 1e-4);
    const make = (scheme: PlateParams['scheme'], dt: number) => {
      const params = { ...plateParams.defaults, nx: n, ny: n, scheme, dt };
      return new FieldSimulation(heatPlate, params, heatPlate.create(params), { every: 0 });
    };
    for (const fourier of [0.25, 10]) {
      const explicit = make('explicit', limit);
      explicit.advanceTo(5 * limit);
      const dt = fourier * 4 * limit;
      const cn = make('crank-nicolson', dt);
      cn.advanceTo(3 * dt);
      let explicitStep = Number.POSITIVE_INFINITY;
      let cnStep = Number.POSITIVE_INFINITY;
      for (let round = 0; round < 12; round++) {
        explicitStep = Math.min(explicitStep, best(1, () => explicit.advanceTo(explicit.t + 10 * limit)) / 10);
        cnStep = Math.min(
          cnStep,
          best(1, () => cn.advanceTo(cn.t + dt)),
        );
      }
      const work = fourier <= 0.25 ? 'SOR sweeps' : 'V-cycles';
      report(
        `${n === 257 && fourier === 0.25 ? '\n' : ''}warm Crank–Nicolson + multigrid step on ${n}² at Fo = ${fourier}: ${(cnStep / explicitStep).toFixed(1)} explicit steps' time, ${cn.observables[3]} ${work} (goal ≤ about 10)`,
      );
    }
  }
}
