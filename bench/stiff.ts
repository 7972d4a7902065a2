import { spawnSync } from 'node:child_process';
import { type MethodEntry, methodTable } from '../src/solvers/methods';
import type { Derivative } from '../src/solvers/stepper';
import { costAt } from './workPrecision';

/**
 * Work–precision of the engine's implicit methods (rodas5p, radau9) on Hairer & Wanner's stiff test problems (Solving ODEs II, IV.10)
 * against scipy's Radau, BDF and LSODA in the same run: steps, f-evaluations, Jacobians and LU
 * factorisations at equal error. The reference solutions are scipy's Radau at rtol 1e-13: the
 * code under test plays no part in them. Without python3 and scipy it says so and skips.
 */
interface StiffProblem {
  readonly name: string;
  readonly tEnd: number;
  readonly y0: readonly number[];
  /** atol = rtol × this, per problem (Robertson's intermediate is 1e-5 at most). */
  readonly atolScale: number;
  readonly f: Derivative;
  /** The same right-hand side in Python, as `f(t, y)`. */
  readonly python: string;
}

const PROBLEMS: readonly StiffProblem[] = [
  {
    name: 'Robertson to t = 1e11',
    tEnd: 1e11,
    y0: [1, 0, 0],
    atolScale: 1e-4,
    f: (_t, y, d) => {
      d[0] = -0.04 * y[0]! + 1e4 * y[1]! * y[2]!;
      d[1] = 0.04 * y[0]! - 1e4 * y[1]! * y[2]! - 3e7 * y[1]! * y[1]!;
      d[2] = 3e7 * y[1]! * y[1]!;
    },
    python: `return [-0.04*y[0] + 1e4*y[1]*y[2], 0.04*y[0] - 1e4*y[1]*y[2] - 3e7*y[1]**2, 3e7*y[1]**2]`,
  },
  {
    name: 'Van der Pol, μ = 1000, t = 0…2000',
    tEnd: 2000,
    y0: [2, 0],
    atolScale: 1,
    f: (_t, y, d) => {
      d[0] = y[1]!;
      d[1] = 1000 * (1 - y[0]! * y[0]!) * y[1]! - y[0]!;
    },
    python: `return [y[1], 1000*(1 - y[0]**2)*y[1] - y[0]]`,
  },
  {
    name: 'HIRES, t = 0…321.8122',
    tEnd: 321.8122,
    y0: [1, 0, 0, 0, 0, 0, 0, 0.0057],
    atolScale: 1e-2,
    f: (_t, y, d) => {
      d[0] = -1.71 * y[0]! + 0.43 * y[1]! + 8.32 * y[2]! + 0.0007;
      d[1] = 1.71 * y[0]! - 8.75 * y[1]!;
      d[2] = -10.03 * y[2]! + 0.43 * y[3]! + 0.035 * y[4]!;
      d[3] = 8.32 * y[1]! + 1.71 * y[2]! - 1.12 * y[3]!;
      d[4] = -1.745 * y[4]! + 0.43 * y[5]! + 0.43 * y[6]!;
      d[5] = -280 * y[5]! * y[7]! + 0.69 * y[3]! + 1.71 * y[4]! - 0.43 * y[5]! + 0.69 * y[6]!;
      d[6] = 280 * y[5]! * y[7]! - 1.81 * y[6]!;
      d[7] = -d[6];
    },
    python: `r = 280*y[5]*y[7] - 1.81*y[6]
    return [-1.71*y[0] + 0.43*y[1] + 8.32*y[2] + 0.0007, 1.71*y[0] - 8.75*y[1], -10.03*y[2] + 0.43*y[3] + 0.035*y[4],
            8.32*y[1] + 1.71*y[2] - 1.12*y[3], -1.745*y[4] + 0.43*y[5] + 0.43*y[6],
            -280*y[5]*y[7] + 0.69*y[3] + 1.71*y[4] - 0.43*y[5] + 0.69*y[6], r, -r]`,
  },
  {
    name: 'OREGO, t = 0…360',
    tEnd: 360,
    y0: [1, 2, 3],
    atolScale: 1,
    f: (_t, y, d) => {
      d[0] = 77.27 * (y[1]! + y[0]! * (1 - 8.375e-6 * y[0]! - y[1]!));
      d[1] = (y[2]! - (1 + y[0]!) * y[1]!) / 77.27;
      d[2] = 0.161 * (y[0]! - y[2]!);
    },
    python: `return [77.27*(y[1] + y[0]*(1 - 8.375e-6*y[0] - y[1])), (y[2] - (1 + y[0])*y[1])/77.27, 0.161*(y[0] - y[2])]`,
  },
];

const TOLERANCES = Array.from({ length: 13 }, (_, i) => 10 ** -(3 + i / 2));
const SCIPY_METHODS = ['Radau', 'BDF', 'LSODA'] as const;

interface Costs {
  readonly error: number;
  readonly steps: number;
  readonly evaluations: number;
  readonly jacobians: number;
  readonly factorizations: number;
  readonly ms?: number;
}

/** Mixed error at the end: max |Δy_i| / max(|y_i|, 1e-6·max|y|), so that a component near 0 counts absolutely. */
function endError(y: ArrayLike<number>, reference: readonly number[]): number {
  const scale = Math.max(...reference.map(Math.abs));
  return Math.max(...reference.map((value, i) => Math.abs(y[i]! - value) / Math.max(Math.abs(value), 1e-6 * scale)));
}

/** The references and scipy's runs, from one Python process; null without scipy. */
function scipyRuns(): { references: number[][]; runs: Record<string, Costs[]>[] } | null {
  const script = `
import json, sys
from scipy.integrate import solve_ivp
${PROBLEMS.map((problem, i) => `def f${i}(t, y):\n    ${problem.python}`).join('\n')}
problems = [${PROBLEMS.map((p, i) => `(f${i}, ${p.tEnd}, ${JSON.stringify(p.y0)}, ${p.atolScale})`).join(', ')}]
tolerances = json.loads(sys.argv[1])
def error(y, ref):
    scale = max(abs(v) for v in ref)
    return max(abs(y[i] - v) / max(abs(v), 1e-6*scale) for i, v in enumerate(ref))
out = {'references': [], 'runs': []}
for f, t_end, y0, atol_scale in problems:
    ref = list(solve_ivp(f, (0, t_end), y0, method='Radau', rtol=1e-13, atol=1e-13*atol_scale).y[:, -1])
    out['references'].append(ref)
    runs = {}
    for method in ${JSON.stringify(SCIPY_METHODS)}:
        runs[method] = []
        for tol in tolerances:
            r = solve_ivp(f, (0, t_end), y0, method=method, rtol=tol, atol=tol*atol_scale)
            runs[method].append({'error': error(r.y[:, -1], ref) if r.success else float('inf'), 'steps': len(r.t) - 1,
                                 'evaluations': int(r.nfev), 'jacobians': int(r.njev), 'factorizations': int(r.nlu)})
    out['runs'].append(runs)
print(json.dumps(out))`;
  const result = spawnSync('python3', ['-c', script, JSON.stringify(TOLERANCES)], { encoding: 'utf8' });
  if (result.status !== 0) return null;
  return JSON.parse(result.stdout.replace(/Infinity/g, '1e308')) as ReturnType<typeof scipyRuns>;
}

/** The engine's implicit methods, each measured against scipy. */
const IMPLICIT = methodTable.filter((method) => method.formulation === 'implicit');

function ownRun(method: MethodEntry, problem: StiffProblem, tol: number, reference: readonly number[]): Costs {
  const stepper = method.create(
    { n: problem.y0.length, derivative: problem.f },
    { method: method.name as never, rtol: tol, atol: tol * problem.atolScale, dt: 0 },
  );
  // The best of three: a run takes milliseconds, and the first compiles the code.
  let ms = Number.POSITIVE_INFINITY;
  for (let repeat = 0; repeat < 3; repeat++) {
    const started = performance.now();
    stepper.reset(0, Float64Array.from(problem.y0));
    while (stepper.t < problem.tEnd && stepper.step(problem.tEnd));
    ms = Math.min(ms, performance.now() - started);
  }
  const { steps, evaluations, jacobians = 0, factorizations = 0 } = stepper;
  const error = stepper.failure ? Number.POSITIVE_INFINITY : endError(stepper.y, reference);
  return { error, steps, evaluations, jacobians, factorizations, ms };
}

const TARGETS = [1e-4, 1e-7] as const;

export function stiffBench(report: (line: string) => void): void {
  const own = IMPLICIT.map((method) => method.name);
  report(
    `\nstiff work–precision: ${own.join(', ')} against scipy at equal error (mixed error at the end against scipy Radau at rtol 1e-13; costs read off each method’s tolerance sweep, log–log):`,
  );
  const scipy = scipyRuns();
  if (!scipy) {
    report('  (python3 with scipy is not installed here: skipped; see the README)');
    return;
  }
  PROBLEMS.forEach((problem, p) => {
    const reference = scipy.references[p]!;
    const ours = Object.fromEntries(
      IMPLICIT.map((method) => [method.name, TOLERANCES.map((tol) => ownRun(method, problem, tol, reference))]),
    );
    const curves: Record<string, readonly Costs[]> = { ...ours, ...scipy.runs[p]! };
    const names = [...own, ...SCIPY_METHODS];
    report(`  ${problem.name}:`);
    for (const target of TARGETS) {
      const at = (costs: readonly Costs[], field: keyof Costs) =>
        costAt(
          costs.map((c) => [c.error, c[field] as number] as const),
          target,
        );
      const cell = (name: string) => {
        const costs = curves[name]!;
        const steps = at(costs, 'steps');
        if (Number.isNaN(steps)) return `${name} does not reach it`;
        return `${name} ${steps} steps, ${at(costs, 'evaluations')} f, ${at(costs, 'jacobians')} J, ${at(costs, 'factorizations')} LU`;
      };
      const ratios = own
        .map((name) => `${name}/Radau steps = ${(at(curves[name]!, 'steps') / at(curves.Radau!, 'steps')).toFixed(2)}×`)
        .join(', ');
      report(`    error ${target.toExponential(0)}: ${names.map(cell).join('; ')}; ${ratios} (goal < 1)`);
    }
    const i = TOLERANCES.findIndex((tol) => Math.abs(tol / 1e-6 - 1) < 1e-9);
    const row = (name: string) => {
      const c = curves[name]![i]!;
      return `${name} ${c.steps} steps (error ${c.error.toExponential(1)})`;
    };
    report(`    at rtol 1e-6, atol ${(1e-6 * problem.atolScale).toExponential(0)}: ${names.map(row).join(', ')}`);
    for (const name of own) {
      const slowest = Math.max(...ours[name]!.map((c) => c.ms!));
      report(`    each ${name} run of the sweep: ${slowest.toFixed(1)} ms at most (rtol 1e-3 … 1e-9)`);
    }
  });
}
