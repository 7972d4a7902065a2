/**
 * `npm run bench`: speed figures as ratios against baselines measured in the same run (these
 * machines are noisy: absolute times mean little, ratios travel). Each timing is the best of
 * several alternating repetitions.
 */
import { spawnSync } from 'node:child_process';
import { applyPreset, defaultParams } from '../src/core/params';
import type { MethodName, SolverSettings } from '../src/core/model';
import { runModel } from '../src/engine/run';
import { pulleyChaos } from '../src/models/pulley-chaos/model';
import { ExplicitRungeKutta } from '../src/solvers/explicitRungeKutta';
import { methods } from '../src/solvers/methods';
import { ARENSTORF_PERIOD, arenstorf } from '../tests/solvers/problems';
import { heatPlateBench } from './heatPlate';
import { kuramotoBench, kuramotoSweepBench } from './kuramoto';
import { lennardJonesBench } from './lennardJones';
import { modelsBench } from './models';
import { stiffBench } from './stiff';
import { throughputBench } from './throughput';
import { costAt } from './workPrecision';

const results: string[] = [];
function report(line: string): void {
  console.log(line);
  results.push(line);
}

/** The same problems in Python, for scipy's solvers in the same run. */
const PYTHON_PROBLEMS = {
  pulley: `
def f(t, y):
    x1, x2, v1, v2 = y
    s = x1*x1 + x2*x2 + 2
    return [v1, v2, -(4*x1*v1*v1 + (x1 - x2 + 2*x1*s))/(1 + 4*x1*x1), -(4*x2*v2*v2 + (x2 - x1 + 2*x2*s))/(1 + 4*x2*x2)]
y0 = [1.6, -0.4, 0, 0]`,
  arenstorf: `
mu = 0.012277471
def f(t, y):
    x, yy, vx, vy = y
    d1 = ((x + mu)**2 + yy**2)**1.5
    d2 = ((x - 1 + mu)**2 + yy**2)**1.5
    return [vx, vy, x + 2*vy - (1 - mu)*(x + mu)/d1 - mu*(x - 1 + mu)/d2, yy - 2*vx - (1 - mu)*yy/d1 - mu*yy/d2]
y0 = [0.994, 0, 0, -2.00158510637908252240537862224]`,
};

/** y(20) of the pulley's 'complex' run from mpmath.odefun (Taylor series) at 24 significant digits. */
const PULLEY_TRUTH_T20 = [
  -1.233087818201913902, -0.69124199891070071228, -0.39780635996650786228, -1.7462433033813853534,
];
const complex = applyPreset(
  pulleyChaos.params,
  pulleyChaos.presets.find((p) => p.name === 'complex')!,
);

// --- 1. Engine throughput against a hand-written loop, through the command line ---------------------
throughputBench(report);

// --- 2. Work–precision on the chaotic pulley ----------------------------------------------------------
{
  const tEnd = 20;
  // y(20) from mpmath's Taylor-series integrator (mpmath.odefun at 24 significant digits; at 30
  // digits it gives the same 20 digits): independent of the code under test and exact far below the
  // errors measured here. No double-precision run gets closer than about 1e-12 at t = 20, where
  // the chaos has amplified round-off by ~1e4: the lines below print that floor.
  const truth = PULLEY_TRUTH_T20;
  report(
    `\nwork–precision, pulley 'complex' preset, t = 0…${tEnd} (error: max |Δy| at t = ${tEnd} against a 24-digit Taylor-series reference):`,
  );
  const tolerances = Array.from({ length: 19 }, (_, i) => 10 ** -(5 + i / 2));
  const curves = new Map<string, [number, number][]>();
  const endError = (solver: SolverSettings): [number, number] => {
    const run = runModel(pulleyChaos, complex, { tEnd, every: tEnd, solver });
    const end = run.rows[run.rows.length - 1]!.slice(1, 5);
    return [Math.max(...end.map((v, i) => Math.abs(v - truth[i]!))), run.stats.evaluations!];
  };
  for (const method of ['dopri5', 'dop853', 'vern7', 'vern9'] as MethodName[]) {
    curves.set(
      method,
      tolerances.map((tol) => endError({ method, rtol: tol, atol: tol, dt: 0 })),
    );
  }
  curves.set(
    'rk4',
    [0.02, 0.01, 0.005, 0.0025, 0.00125].map((dt) => endError({ method: 'rk4', rtol: 1, atol: 1, dt })),
  );
  const scipy = scipyWorkPrecision('pulley', 'DOP853', tEnd, truth, tolerances);
  if (scipy) curves.set('scipy DOP853', scipy);
  const targets = [1e-4, 1e-6, 1e-8, 1e-9, 1e-10, 1e-11];
  report(`  evaluations for error  ${targets.map((target) => target.toExponential(0).padStart(7)).join('')}`);
  for (const [method, points] of curves) {
    report(`    ${method.padEnd(20)}${targets.map((target) => count(costAt(points, target)).padStart(7)).join('')}`);
  }
  const floor = (points: [number, number][]) => Math.min(...points.map(([error]) => error)).toExponential(1);
  report(`  smallest error reached: ${[...curves].map(([method, points]) => `${method} ${floor(points)}`).join(', ')}`);
  if (scipy) {
    for (const target of [1e-6, 1e-8]) {
      const ours = costAt(curves.get('dop853')!, target);
      const theirs = costAt(scipy, target);
      report(
        `  DOP853 against scipy's DOP853 at error ${target.toExponential(0)}: ${ours} / ${theirs} evaluations = ${(ours / theirs).toFixed(2)}× (goal ≤ 1)`,
      );
    }
    for (const method of ['vern7', 'vern9']) {
      for (const target of [1e-10, 1e-11]) {
        const ours = costAt(curves.get(method)!, target);
        const theirs = costAt(scipy, target);
        const ratio = Number.isNaN(theirs)
          ? `scipy's DOP853 does not reach it (smallest error ${floor(scipy)})`
          : `${(ours / theirs).toFixed(2)}×`;
        report(
          `  ${method} against scipy's DOP853 at error ${target.toExponential(0)}: ${count(ours)} / ${count(theirs)} evaluations = ${ratio} (goal ≤ 0.9)`,
        );
      }
    }
  } else {
    report("  (scipy is not installed here: no same-run comparison with scipy's DOP853)");
  }
}

// --- 3. Arenstorf orbit, the issue's reference figures -------------------------------------------------
{
  const { y0: start, derivative } = arenstorf;
  const period = ARENSTORF_PERIOD;
  const tolerances = Array.from({ length: 17 }, (_, i) => 10 ** -(6 + i / 2));
  report(
    '\nArenstorf orbit, one period, error max |Δy| at the period (issue: scipy DOP853 ≈ 4,300 evaluations at 1.5e-9, RK45 ≈ 19,000 at 3.6e-9):',
  );
  for (const [method, scipyMethod, target] of [
    ['dop853', 'DOP853', 1.5e-9],
    ['dopri5', 'RK45', 3.6e-9],
  ] as const) {
    const points: [number, number][] = tolerances.map((tol) => {
      const s = new ExplicitRungeKutta(methods[method], derivative, 4, { rtol: tol, atol: tol, fixedStep: 0 });
      s.reset(0, start);
      while (s.t < period) s.step(period);
      return [Math.max(...Array.from(s.y, (v, i) => Math.abs(v - start[i]!))), s.evaluations];
    });
    const ours = costAt(points, target);
    const scipy = scipyWorkPrecision('arenstorf', scipyMethod, period, Array.from(start), tolerances);
    const theirs = scipy ? costAt(scipy, target) : Number.NaN;
    report(
      `  ${method}: ${ours} evaluations at ${target.toExponential(1)}` +
        (scipy ? `; scipy ${scipyMethod} ${theirs}: ${(ours / theirs).toFixed(2)}×` : ' (scipy not installed)'),
    );
  }
}

// --- 4. The pulley's default settings over t = 1000 ------------------------------------------------------
{
  const params = defaultParams(pulleyChaos.params);
  const start = performance.now();
  const run = runModel(pulleyChaos, params, { tEnd: 1000, every: 1, solver: pulleyChaos.solverDefaults });
  const ms = performance.now() - start;
  report(
    `\npulley defaults (${pulleyChaos.solverDefaults.method}, rtol ${pulleyChaos.solverDefaults.rtol}), t = 0…1000: max |ΔH/H| = ${run.invariants.H!.largest.toExponential(2)} (goal < 1e-8), ${run.stats.evaluations} evaluations, ${(1000 / (ms / 1000)).toFixed(0)}× real time`,
  );
}

modelsBench(report);
stiffBench(report);
heatPlateBench(report);
lennardJonesBench(report);
kuramotoBench(report);
await kuramotoSweepBench(report);

/** An evaluation count, or a dash where the curve never reaches the error. */
function count(evaluations: number): string {
  return Number.isNaN(evaluations) ? '—' : String(evaluations);
}

/** scipy's solver on the same problem (error max |Δy| at tEnd against `truth`), when python3 with scipy is here. */
function scipyWorkPrecision(
  problem: keyof typeof PYTHON_PROBLEMS,
  method: string,
  tEnd: number,
  truth: number[],
  tolerances: number[],
): [number, number][] | null {
  const script = `
import json, sys
from scipy.integrate import solve_ivp
${PYTHON_PROBLEMS[problem]}
truth = json.loads(sys.argv[1]); out = []
for tol in json.loads(sys.argv[2]):
    r = solve_ivp(f, (0, ${tEnd}), y0, method='${method}', rtol=tol, atol=tol)
    out.append([max(abs(r.y[i, -1] - truth[i]) for i in range(4)), int(r.nfev)])
print(json.dumps(out))`;
  const result = spawnSync('python3', ['-c', script, JSON.stringify(truth), JSON.stringify(tolerances)], {
    encoding: 'utf8',
  });
  if (result.status !== 0) return null;
  return JSON.parse(result.stdout) as [number, number][];
}
