/** Kuramoto figures for `npm run bench`: the engine's RK4 step against a hand-written one, mean field against pairwise. */
import { pairwiseCoupling } from '../src/models/kuramoto/coupling';
import { kuramoto, kuramotoParams, oscillatorsOf } from '../src/models/kuramoto/model';
import { ExplicitRungeKutta } from '../src/solvers/explicitRungeKutta';
import { methods } from '../src/solvers/methods';
import { availableParallelism } from 'node:os';
import { threadSweepPort } from '../src/cli/threadSweepPort';
import type { SweepJob } from '../src/engine/sweep';
import { SweepPool } from '../src/engine/sweepPool';
import { best } from './timing';

type Report = (line: string) => void;

/**
 * RK4 on θ̇i = ωi + K r sin(ψ − θi) written out by hand: the mean field from Σ cos θ and Σ sin θ,
 * then the update, with the stages in their own arrays. The form the engine's step is held to.
 */
function handwrittenStepper(omega: Float64Array, K: number) {
  const n = omega.length;
  const cos = new Float64Array(n);
  const sin = new Float64Array(n);
  const k = [0, 1, 2, 3].map(() => new Float64Array(n));
  const stage = new Float64Array(n);
  const rate = (theta: Float64Array, out: Float64Array) => {
    let sumCos = 0;
    let sumSin = 0;
    for (let i = 0; i < n; i++) {
      const c = Math.cos(theta[i]!);
      const s = Math.sin(theta[i]!);
      cos[i] = c;
      sin[i] = s;
      sumCos += c;
      sumSin += s;
    }
    const a = (K * sumSin) / n;
    const b = (K * sumCos) / n;
    for (let i = 0; i < n; i++) out[i] = omega[i]! + a * cos[i]! - b * sin[i]!;
  };
  return (theta: Float64Array, h: number) => {
    const [k1, k2, k3, k4] = k as [Float64Array, Float64Array, Float64Array, Float64Array];
    rate(theta, k1);
    for (let i = 0; i < n; i++) stage[i] = theta[i]! + 0.5 * h * k1[i]!;
    rate(stage, k2);
    for (let i = 0; i < n; i++) stage[i] = theta[i]! + 0.5 * h * k2[i]!;
    rate(stage, k3);
    for (let i = 0; i < n; i++) stage[i] = theta[i]! + h * k3[i]!;
    rate(stage, k4);
    for (let i = 0; i < n; i++) theta[i] = theta[i]! + (h / 6) * (k1[i]! + 2 * k2[i]! + 2 * k3[i]! + k4[i]!);
  };
}

/** The sweep of 20 K values on 1, 2, … worker threads: the pool the page uses, on the threads the command line uses. */
export async function kuramotoSweepBench(report: Report): Promise<void> {
  const threads = threadSweepPort(new URL('./sweepThread.mjs', import.meta.url));
  const params = { ...kuramotoParams.defaults, N: 2000 };
  const jobs: SweepJob[] = Array.from({ length: 20 }, (_, i) => ({
    modelId: kuramoto.id,
    params: { ...params, K: (3 * i) / 19 },
    solver: kuramoto.solverDefaults,
    tEnd: 100,
    from: 50,
    every: kuramoto.defaults.every,
    observable: 'r',
  }));
  const counts = [...new Set([1, 2, Math.min(4, availableParallelism())])].filter(
    (count) => count <= Math.max(2, availableParallelism()),
  );
  report(
    `Kuramoto sweep, 20 values of K (N = 2000, t = 100), ${availableParallelism()} cores (goal: the time scales down with the workers):`,
  );
  let single = 0;
  for (const count of counts) {
    const start = performance.now();
    await new SweepPool(count, threads).run(jobs);
    const seconds = (performance.now() - start) / 1000;
    if (count === 1) single = seconds;
    report(
      `  ${count} worker${count > 1 ? 's' : ' '}: ${seconds.toFixed(2)} s${count > 1 ? `, ${(single / seconds).toFixed(2)}× faster than one` : ''}`,
    );
  }
}

export function kuramotoBench(report: Report): void {
  {
    const params = { ...kuramotoParams.defaults, N: 100000, K: 2 };
    const system = kuramoto.create(params);
    const y0 = system.initialState();
    const dt = 0.05;
    const stepper = new ExplicitRungeKutta(methods.rk4, system.derivative, y0.length, {
      rtol: 1e-6,
      atol: 1e-8,
      fixedStep: dt,
    });
    stepper.reset(0, y0);
    const { omega } = oscillatorsOf(params);
    const hand = handwrittenStepper(omega, 2);
    const theta = y0.slice();
    const steps = 10;
    let engineMs = Number.POSITIVE_INFINITY;
    let handMs = Number.POSITIVE_INFINITY;
    for (let round = 0; round < 5; round++) {
      engineMs = Math.min(
        engineMs,
        best(1, () => {
          for (let s = 0; s < steps; s++) stepper.step(Number.POSITIVE_INFINITY);
        }) / steps,
      );
      handMs = Math.min(
        handMs,
        best(1, () => {
          for (let s = 0; s < steps; s++) hand(theta, dt);
        }) / steps,
      );
    }
    report('\nKuramoto mean field, N = 100,000, one RK4 step (goal: engine ≥ 0.5× the hand-written loop):');
    report(
      `  engine ${engineMs.toFixed(1)} ms, hand-written ${handMs.toFixed(1)} ms: ${(handMs / engineMs).toFixed(2)}×`,
    );
  }
  {
    const n = 1000;
    const params = { ...kuramotoParams.defaults, N: n, K: 2 };
    const system = kuramoto.create(params);
    const theta = system.initialState();
    const out = new Float64Array(n);
    const evaluations = 20;
    let fastMs = Number.POSITIVE_INFINITY;
    let pairMs = Number.POSITIVE_INFINITY;
    for (let round = 0; round < 3; round++) {
      fastMs = Math.min(
        fastMs,
        best(5, () => {
          for (let e = 0; e < evaluations * 10; e++) system.derivative(0, theta, out);
        }) /
          (evaluations * 10),
      );
      pairMs = Math.min(
        pairMs,
        best(1, () => {
          for (let e = 0; e < evaluations; e++) pairwiseCoupling(theta, n, 'all', 2, 1, out);
        }) / evaluations,
      );
    }
    report('Kuramoto N = 1000, one evaluation of the coupling (goal: mean field ≥ 100× faster than pairwise):');
    report(
      `  mean field ${(fastMs * 1000).toFixed(1)} µs, pairwise O(N²) ${(pairMs * 1000).toFixed(0)} µs: ${(pairMs / fastMs).toFixed(0)}×`,
    );
  }
}
