/**
 * `npm run bench`: speed figures as ratios against baselines measured in the same run (these
 * machines are noisy: absolute times mean little, ratios travel). Each timing is the best of
 * several alternating repetitions.
 */
import { spawnSync } from 'node:child_process';
import { applyPreset, defaultParams } from '../src/core/params';
import type { MethodName } from '../src/core/model';
import { runModel } from '../src/engine/run';
import { Simulation } from '../src/engine/simulation';
import { pulleyChaos } from '../src/models/pulley-chaos/model';
import { ExplicitRungeKutta } from '../src/solvers/explicitRungeKutta';
import { methods } from '../src/solvers/methods';
import { handwrittenPulleyDopri5 } from './handwrittenDopri5';

const results: string[] = [];
function report(line: string): void {
  console.log(line);
  results.push(line);
}

function best(repetitions: number, run: () => void): number {
  let fastest = Number.POSITIVE_INFINITY;
  for (let i = 0; i < repetitions; i++) {
    const start = performance.now();
    run();
    fastest = Math.min(fastest, performance.now() - start);
  }
  return fastest;
}

const complex = applyPreset(pulleyChaos.params, pulleyChaos.presets.find((p) => p.name === 'complex')!);
const y0 = [1.6, -0.4, 0, 0];

// --- 1. Engine throughput against a hand-written loop -----------------------------------------------
{
  const tEnd = 300;
  const rtol = 1e-10;
  const atol = 1e-12;
  const solver = { method: 'dopri5' as MethodName, rtol, atol, dt: 0.001 };
  // Same first step for both, so both take the same steps.
  const probe = new ExplicitRungeKutta(methods.dopri5, pulleyChaos.create(complex).derivative, 4, { rtol, atol, fixedStep: 0 });
  probe.reset(0, Float64Array.from(y0));
  const h0 = (probe as unknown as { hNext: number }).hNext;
  let handSteps = 0;
  let engineSteps = 0;
  let simulationSteps = 0;
  const hand = () => (handSteps = handwrittenPulleyDopri5(1, y0, tEnd, rtol, atol, h0).steps);
  const stepper = () => {
    const s = new ExplicitRungeKutta(methods.dopri5, pulleyChaos.create(complex).derivative, 4, { rtol, atol, fixedStep: 0 });
    s.reset(0, Float64Array.from(y0));
    while (s.t < tEnd) s.step(tEnd);
    engineSteps = s.steps;
  };
  const simulation = () => {
    const s = new Simulation(pulleyChaos, complex, { solver, every: 0, tEnd });
    s.advanceTo(tEnd);
    simulationSteps = s.stats.steps;
  };
  for (let warm = 0; warm < 3; warm++) {
    hand();
    stepper();
    simulation();
  }
  const times = { hand: Number.POSITIVE_INFINITY, stepper: Number.POSITIVE_INFINITY, simulation: Number.POSITIVE_INFINITY };
  for (let round = 0; round < 9; round++) {
    times.hand = Math.min(times.hand, best(1, hand));
    times.stepper = Math.min(times.stepper, best(1, stepper));
    times.simulation = Math.min(times.simulation, best(1, simulation));
  }
  const rate = (steps: number, ms: number) => steps / ms;
  report(`engine throughput, pulley, dopri5, rtol 1e-10, t = 0…${tEnd}:`);
  report(`  hand-written loop   ${handSteps} steps in ${times.hand.toFixed(1)} ms (baseline 1.00×)`);
  report(`  shared stepper      ${engineSteps} steps, ${(rate(engineSteps, times.stepper) / rate(handSteps, times.hand)).toFixed(2)}× the baseline's steps per second`);
  report(`  simulation (events) ${simulationSteps} steps, ${(rate(simulationSteps, times.simulation) / rate(handSteps, times.hand)).toFixed(2)}× the baseline's steps per second (goal ≥ 0.5×)`);
}

// --- 2. Work–precision on the chaotic pulley ----------------------------------------------------------
{
  const tEnd = 20;
  const reference = runModel(pulleyChaos, complex, { tEnd, every: tEnd, solver: { method: 'dop853', rtol: 1e-14, atol: 1e-16, dt: 0 } });
  const truth = reference.rows[reference.rows.length - 1]!.slice(1, 5);
  report(`\nwork–precision, pulley 'complex' preset, t = 0…${tEnd} (error: max |Δy| at t = ${tEnd} against DOP853 at rtol 1e-14):`);
  const curves = new Map<string, [number, number][]>();
  for (const method of ['dopri5', 'dop853'] as MethodName[]) {
    const points: [number, number][] = [];
    for (const tol of [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]) {
      const run = runModel(pulleyChaos, complex, { tEnd, every: tEnd, solver: { method, rtol: tol, atol: tol, dt: 0 } });
      const end = run.rows[run.rows.length - 1]!.slice(1, 5);
      points.push([Math.max(...end.map((v, i) => Math.abs(v - truth[i]!))), run.stats.evaluations]);
    }
    curves.set(method, points);
  }
  for (const dt of [0.02, 0.01, 0.005, 0.0025, 0.00125]) {
    const run = runModel(pulleyChaos, complex, { tEnd, every: tEnd, solver: { method: 'rk4', rtol: 1, atol: 1, dt } });
    const end = run.rows[run.rows.length - 1]!.slice(1, 5);
    (curves.get('rk4') ?? curves.set('rk4', []).get('rk4')!).push([Math.max(...end.map((v, i) => Math.abs(v - truth[i]!))), run.stats.evaluations]);
  }
  for (const target of [1e-4, 1e-6, 1e-8]) {
    const needed = [...curves].map(([method, points]) => `${method} ${evaluationsAt(points, target)}`);
    report(`  evaluations for error ${target.toExponential(0)}: ${needed.join(', ')}`);
  }
  const scipy = scipyWorkPrecision(tEnd, truth);
  if (scipy) {
    for (const target of [1e-6, 1e-8]) {
      const ours = evaluationsAt(curves.get('dop853')!, target);
      const theirs = evaluationsAt(scipy, target);
      report(`  DOP853 against scipy's DOP853 at error ${target.toExponential(0)}: ${ours} / ${theirs} evaluations = ${(ours / theirs).toFixed(2)}× (goal ≤ 1)`);
    }
  } else {
    report("  (scipy is not installed here: no same-run comparison with scipy's DOP853)");
  }
}

// --- 3. Arenstorf orbit, the reference figures -------------------------------------------------
{
  const mu = 0.012277471;
  const period = 17.0652165601579625588917206249;
  const start = Float64Array.of(0.994, 0, 0, -2.00158510637908252240537862224);
  const derivative = (_t: number, y: Float64Array, d: Float64Array) => {
    const x = y[0]!;
    const yy = y[1]!;
    const d1 = ((x + mu) ** 2 + yy * yy) ** 1.5;
    const d2 = ((x - 1 + mu) ** 2 + yy * yy) ** 1.5;
    d[0] = y[2]!;
    d[1] = y[3]!;
    d[2] = x + 2 * y[3]! - ((1 - mu) * (x + mu)) / d1 - (mu * (x - 1 + mu)) / d2;
    d[3] = yy - 2 * y[2]! - ((1 - mu) * yy) / d1 - (mu * yy) / d2;
  };
  report('\nArenstorf orbit, one period (issue figures: scipy DOP853 ≈ 4,300 evaluations at error 1.5e-9, RK45 ≈ 19,000 at 3.6e-9):');
  for (const method of ['dop853', 'dopri5'] as MethodName[]) {
    const points: [number, number][] = [];
    for (let exponent = 6; exponent <= 13; exponent += 0.5) {
      const tol = 10 ** -exponent;
      const s = new ExplicitRungeKutta(methods[method], derivative, 4, { rtol: tol, atol: tol, fixedStep: 0 });
      s.reset(0, start);
      while (s.t < period) s.step(period);
      points.push([Math.hypot(s.y[0]! - start[0]!, s.y[1]! - start[1]!), s.evaluations]);
    }
    const target = method === 'dop853' ? 1.5e-9 : 3.6e-9;
    const quoted = method === 'dop853' ? 4300 : 19000;
    const ours = evaluationsAt(points, target);
    report(`  ${method}: ${ours} evaluations at position error ${target.toExponential(1)}, ${(ours / quoted).toFixed(2)}× the quoted scipy figure`);
  }
}

// --- 4. The pulley's default settings over t = 1000 ------------------------------------------------------
{
  const params = defaultParams(pulleyChaos.params);
  const start = performance.now();
  const run = runModel(pulleyChaos, params, { tEnd: 1000, every: 1, solver: pulleyChaos.defaults.solver });
  const ms = performance.now() - start;
  report(`\npulley defaults (${pulleyChaos.defaults.solver.method}, rtol ${pulleyChaos.defaults.solver.rtol}), t = 0…1000: max |ΔH/H| = ${run.invariants.H!.largest.toExponential(2)} (goal < 1e-8), ${run.stats.evaluations} evaluations, ${(1000 / (ms / 1000)).toFixed(0)}× real time`);
}

/** Evaluations needed for `target` error, interpolated log–log between measured points. */
function evaluationsAt(points: [number, number][], target: number): number {
  const sorted = [...points].sort((a, b) => b[0] - a[0]);
  for (let i = 1; i < sorted.length; i++) {
    const [e0, n0] = sorted[i - 1]!;
    const [e1, n1] = sorted[i]!;
    if (e0 >= target && e1 <= target) {
      const fraction = Math.log(target / e0) / Math.log(e1 / e0);
      return Math.round(Math.exp(Math.log(n0) + fraction * (Math.log(n1) - Math.log(n0))));
    }
  }
  return Number.NaN;
}

/** scipy's DOP853 on the same pulley problem, when python3 with scipy is on this machine. */
function scipyWorkPrecision(tEnd: number, truth: number[]): [number, number][] | null {
  const script = `
import json, sys
from scipy.integrate import solve_ivp
def f(t, y):
    x1, x2, v1, v2 = y
    s = x1*x1 + x2*x2 + 2
    return [v1, v2, -(4*x1*v1*v1 + (x1 - x2 + 2*x1*s))/(1 + 4*x1*x1), -(4*x2*v2*v2 + (x2 - x1 + 2*x2*s))/(1 + 4*x2*x2)]
truth = json.loads(sys.argv[1]); out = []
for tol in [1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]:
    r = solve_ivp(f, (0, ${tEnd}), [1.6, -0.4, 0, 0], method='DOP853', rtol=tol, atol=tol)
    out.append([max(abs(r.y[i, -1] - truth[i]) for i in range(4)), int(r.nfev)])
print(json.dumps(out))`;
  const result = spawnSync('python3', ['-c', script, JSON.stringify(truth)], { encoding: 'utf8' });
  if (result.status !== 0) return null;
  return JSON.parse(result.stdout) as [number, number][];
}
