import { execFileSync, spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { runCommand, runSweepCommand } from '../../src/cli/commands';
import { threadSweepPort } from '../../src/cli/threadSweepPort';
import { type FromSweepWorker, answerSweepJob } from '../../src/engine/sweep';
import type { SweepPort } from '../../src/engine/sweepPool';
import type { PlateAnalysis } from '../../src/models/heat-plate/model';
import type { KuramotoAnalysis } from '../../src/models/kuramoto/model';
import type { GridAnalysis } from '../../src/models/power-grid/model';
import type { PulleyAnalysis } from '../../src/models/pulley-chaos/model';
import { models } from '../../src/models/registry';
import { methodNames } from '../../src/solvers/methods';
import { parseList, parseRun, parseSweep } from './output';

/** Matches any number. vitest types its matchers `any`: held as `unknown`, nothing can read it as a number. */
const aNumber: unknown = expect.any(Number);

/** The command's stdout, after checking it exited 0. */
function stdoutOf(argv: string[]): string {
  const result = runCommand(argv);
  expect(result.code, result.stderr).toBe(0);
  return result.stdout;
}

const list = () => parseList(stdoutOf(['list']));
const json = <A = Record<string, unknown>>(argv: string[]) => parseRun<A>(stdoutOf(argv));

function rejects(argv: string[], pattern: RegExp) {
  const result = runCommand(argv);
  expect(result.code).toBe(2);
  expect(result.stdout).toBe('');
  expect(result.stderr.trim().split('\n')).toHaveLength(1);
  expect(result.stderr).toMatch(pattern);
  expect(result.stderr).not.toMatch(/\n\s+at /);
}

describe('simlab list', () => {
  it('describes every model with its parameters, state names and presets', () => {
    const listed = list();
    expect(listed.map((m) => m.id)).toEqual(models.map((model) => model.id));
    const pulley = listed[1]!;
    expect(pulley).toMatchObject({ id: 'pulley-chaos', chapter: 'A', state: ['x1', 'x2', 'v1', 'v2'] });
    expect(pulley.params[0]).toEqual({
      name: 'omega',
      label: 'ω = √(k/m)',
      unit: 'rad/s',
      kind: 'number',
      min: 0.1,
      max: 5,
      default: 1,
    });
    expect(pulley.presets.map((p) => p.name)).toContain('complex');
  });

  it('lists the integration methods of the method table for ODE models, and none for a field model', () => {
    const listed = list();
    const pulley = listed[1]!;
    expect(pulley.methods!.map((m) => m.name)).toEqual(methodNames);
    expect(pulley.methods![0]).toEqual({
      name: 'rk4',
      label: 'Classic RK4 (fixed step)',
      steps: 'fixed',
      formulation: 'explicit',
      settings: ['dt'],
    });
    expect(pulley.methods![1]).toMatchObject({ name: 'dopri5', steps: 'adaptive', settings: ['rtol', 'atol'] });
    expect(listed.find((m) => m.id === 'heat-plate')!.methods).toBeUndefined();
    expect(runCommand(['--help']).stdout).toContain(
      `[--method ${methodNames.join('|')}] [--rtol RTOL] [--atol ATOL] [--dt DT]`,
    );
  });
});

describe('simlab run', () => {
  it('prints the contract JSON with columns, rows, events, stats and analysis', () => {
    const out = json<PulleyAnalysis>(['run', 'pulley-chaos', '--t-end', '20', '--every', '0.5', '--set', 'omega=1.5']);
    expect(Object.keys(out)).toEqual(
      expect.arrayContaining(['model', 'params', 'columns', 'rows', 'events', 'stats', 'analysis']),
    );
    expect(out.columns).toEqual(['t', 'x1', 'x2', 'v1', 'v2', 'H']);
    expect(out.rows).toHaveLength(41);
    expect(out.rows[40]![0]).toBe(20);
    expect(out.params.omega).toBe(1.5);
    expect(out.events.length).toBeGreaterThan(0);
    expect(out.events[0]).toMatchObject({ name: 'poincare', values: { x1: aNumber, v1: aNumber, x2: aNumber } });
    expect(out.stats).toMatchObject({ steps: aNumber, rejected: aNumber, evaluations: aNumber });
    expect(out.analysis.linearFrequencies.symmetric).toBe(3);
  });

  it('applies a preset, then --set on top of it', () => {
    const out = json(['run', 'pulley-chaos', '--preset', 'linear', '--set', 'v1=0.5', '--t-end', '0']);
    expect(out.rows[0]!.slice(0, 5)).toEqual([0, 0.4, -0.2, 0.5, 0]);
  });

  it('reports bounce events with their values', () => {
    const out = json(['run', 'parabola-ball', '--t-end', '3', '--method', 'dop853']);
    expect(out.events[0]!.name).toBe('bounce');
    expect(Object.keys(out.events[0]!.values)).toEqual(['x', 'y', 'vx', 'vy']);
  });

  it('prints CSV with the same columns', () => {
    const result = runCommand(['run', 'parabola-ball', '--t-end', '1', '--every', '0.25', '--format', 'csv']);
    const lines = result.stdout.trim().split('\n');
    expect(lines[0]).toBe('t,x,y,vx,vy,E,K');
    expect(lines).toHaveLength(6);
    expect(lines[1]!.split(',').map(Number)).toEqual([0, 0.3, 1.5, 0, 0, 14.715, 0.44145]);
  });

  it('runs each method', () => {
    for (const method of ['rk4', 'dopri5', 'dop853']) {
      const out = json(['run', 'pulley-chaos', '--method', method, '--dt', '0.01', '--t-end', '10']);
      expect(out.solver!.method).toBe(method);
      expect(Math.abs(out.invariants.H!.drift)).toBeLessThan(1e-5);
    }
  });

  it('runs the Verner pairs at tight tolerances to the same orbit as DOP853', () => {
    const tight = ['--rtol', '1e-12', '--atol', '1e-12', '--t-end', '10', '--every', '10'];
    const reference = json(['run', 'pulley-chaos', '--method', 'dop853', ...tight]);
    for (const method of ['vern7', 'vern9']) {
      const out = json(['run', 'pulley-chaos', '--method', method, ...tight]);
      expect(out.solver).toMatchObject({ method, rtol: 1e-12, atol: 1e-12 });
      expect(out.rows.at(-1)![0]).toBe(10);
      // The chaos amplifies each run's ~1e-12 error by about 1e2 over t = 0…10.
      out.rows
        .at(-1)!
        .slice(1, 5)
        .forEach((v, i) => expect(Math.abs(v - reference.rows.at(-1)![i + 1]!)).toBeLessThan(1e-9));
      expect(Math.abs(out.invariants.H!.drift)).toBeLessThan(1e-10);
    }
  });

  it.each([
    [['run', 'nope'], /unknown model 'nope'.*parabola-ball/],
    [['run'], /needs a model id/],
    [['run', 'pulley-chaos', '--set', 'bogus=1'], /unknown parameter 'bogus'.*omega/],
    [['run', 'pulley-chaos', '--set', 'omega=fast'], /omega=fast is not allowed: omega must be a number from 0.1 to 5/],
    [['run', 'pulley-chaos', '--set', 'omega=9'], /omega=9 .*from 0.1 to 5 rad\/s/],
    [['run', 'pulley-chaos', '--set', 'omega=NaN'], /omega=NaN/],
    [['run', 'pulley-chaos', '--set', 'omega='], /omega= is not allowed/],
    [['run', 'pulley-chaos', '--set', 'omega'], /--set takes name=value/],
    [['run', 'pulley-chaos', '--t-end', '-1'], /--t-end=-1 .*≥ 0/],
    [['run', 'pulley-chaos', '--t-end', 'soon'], /--t-end=soon/],
    [['run', 'pulley-chaos', '--every', '0'], /--every=0 .*> 0/],
    [['run', 'pulley-chaos', '--method', 'euler'], /--method=euler .*one of rk4, dopri5, dop853/],
    [['run', 'pulley-chaos', '--rtol', '2'], /--rtol=2 .*1e-14 to 0.01/],
    [['run', 'pulley-chaos', '--format', 'xml'], /--format=xml/],
    [['run', 'pulley-chaos', '--preset', 'wild'], /unknown preset 'wild'.*complex/],
    [['run', 'pulley-chaos', '--colour', 'red'], /unknown option '--colour'/],
    [['run', 'pulley-chaos', '--t-end'], /--t-end needs a value/],
    [['run', 'parabola-ball', '--set', 'x0=2', '--set', 'a=5'], /y0=1.5 is not above the floor/],
    [['fly'], /unknown command 'fly'/],
  ])('rejects %j with exit code 2 and one line on stderr', (argv, pattern) => rejects(argv, pattern));

  it('works as a real command, as a user runs it', () => {
    const stdout = execFileSync(
      'npm',
      ['run', '--silent', 'simlab', '--', 'run', 'pulley-chaos', '--t-end', '1', '--every', '1'],
      { encoding: 'utf8' },
    );
    expect(parseRun(stdout).rows).toHaveLength(2);
    const bad = spawnSync('npm', ['run', '--silent', 'simlab', '--', 'run', 'pulley-chaos', '--set', 'omega=99'], {
      encoding: 'utf8',
    });
    expect(bad.status).toBe(2);
    expect(bad.stdout).toBe('');
    expect(bad.stderr.trim().split('\n')).toEqual([
      'simlab: omega=99 is not allowed: omega must be a number from 0.1 to 5 rad/s',
    ]);
  });

  it('stops quietly when the reader closes the pipe, with the SIGPIPE status 141', () => {
    // 100,000 CSV rows are far more than a pipe buffers, so the writer meets the closed pipe.
    const piped = spawnSync(
      'bash',
      [
        '-c',
        'npm run --silent simlab -- run pulley-chaos --t-end 1000 --every 0.01 --format csv | head -1; exit "${PIPESTATUS[0]}"',
      ],
      { encoding: 'utf8' },
    );
    expect(piped.stdout).toBe('t,x1,x2,v1,v2,H\n');
    expect(piped.stderr).toBe('');
    expect(piped.status).toBe(141);
  });
});

describe('simlab run heat-plate', () => {
  it('gives the catalogue columns and, with --field, the final field', () => {
    const out = json<PlateAnalysis>([
      'run',
      'heat-plate',
      '--set',
      'nx=9',
      '--set',
      'ny=9',
      '--t-end',
      '100',
      '--every',
      '50',
      '--field',
    ]);
    expect(out.columns).toEqual(['t', 'T_center', 'T_mean', 'T_max', 'iterations', 'residual']);
    expect(out.rows.map((row) => row[0])).toEqual([0, 50, 100]);
    expect(out.field!.nx).toBe(9);
    expect(out.field!.values).toHaveLength(81);
    expect(out.field!.values.slice(0, 9)).toEqual([50, 100, 100, 100, 100, 100, 100, 100, 50]);
    expect(out.analysis.fourier).toBeCloseTo(0.25, 12);
    expect(out.stats).toMatchObject({ steps: aNumber, iterations: aNumber });
    expect(out).not.toHaveProperty('solver');
  });

  it('stops an unstable explicit run with a message naming the Fourier number, with finite rows', () => {
    const result = runCommand([
      'run',
      'heat-plate',
      '--set',
      'scheme=explicit',
      '--set',
      'dt=0.8',
      '--t-end',
      '100000',
      '--every',
      '1',
    ]);
    expect(result.code).toBe(1);
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(/unstable at Fourier number Fo = 0\.3277 > 0\.25/);
    const out = parseRun(result.stdout);
    expect(out.status).toBe('failed');
    for (const row of out.rows) for (const value of row) expect(Number.isFinite(value)).toBe(true);
  });

  it.each([
    [
      ['run', 'heat-plate', '--set', 'bc_left=wall'],
      /bc_left=wall is not allowed: bc_left must be one of dirichlet, neumann, robin/,
    ],
    [['run', 'heat-plate', '--set', 'bc_middle=neumann'], /unknown parameter 'bc_middle'/],
    [['run', 'heat-plate', '--set', 'scheme=leapfrog'], /scheme=leapfrog .*explicit, implicit, crank-nicolson/],
    [['run', 'heat-plate', '--set', 'solver=lu'], /solver=lu .*jacobi, gauss-seidel, sor, cg, multigrid/],
    [['run', 'heat-plate', '--set', 'nx=2'], /nx=2 .*whole number from 3 to 1025/],
    [['run', 'heat-plate', '--set', 'nx=10.5'], /nx=10.5/],
    [['run', 'heat-plate', '--method', 'rk4'], /--method does not apply to heat-plate/],
  ])('rejects %j with exit code 2', (argv, pattern) => rejects(argv, pattern));
});

describe('simlab run: models whose state depends on the parameters', () => {
  it('kuramoto prints t, r, psi by default and every phase with --state', () => {
    const compact = json<KuramotoAnalysis>(['run', 'kuramoto', '--set', 'N=1000', '--t-end', '2', '--every', '1']);
    expect(compact.columns).toEqual(['t', 'r', 'psi']);
    expect(compact.analysis.Kc).toBe(1);
    const full = json(['run', 'kuramoto', '--set', 'N=5', '--set', 'M=1', '--t-end', '1', '--every', '1', '--state']);
    expect(full.columns).toEqual([
      't',
      ...[1, 2, 3, 4, 5].map((i) => `theta_${i}`),
      ...[1, 2, 3, 4, 5].map((i) => `dtheta_${i}`),
      'r',
      'psi',
    ]);
    expect(full.rows[0]).toHaveLength(13);
  });

  it('kuramoto refuses to print every phase of a huge run, saying what to change', () => {
    rejects(
      ['run', 'kuramoto', '--set', 'N=100000', '--t-end', '1000', '--every', '0.1', '--state'],
      /100003 columns gives more than 50000000 values: raise --every/,
    );
  });

  it('kuramoto: a run the warning foresaw fails with exit 1 and says why on one line', () => {
    const result = runCommand(['run', 'kuramoto', '--set', 'M=0.01', '--set', 'N=50', '--t-end', '50']);
    expect(result.code).toBe(1);
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(
      /simlab: error: the solution became non-finite at t = .*\(M = 0.01 s with an RK4 step of 0.05 s/,
    );
    expect(parseRun(result.stdout).warnings).toHaveLength(1);
  });

  it('kuramoto refuses a ring too small for its neighbours, naming both, on one line', () => {
    rejects(
      ['run', 'kuramoto', '--set', 'coupling=ring', '--set', 'N=10', '--set', 'k_neighbors=5'],
      /k_neighbors = 5 is not allowed with N = 10/,
    );
  });

  it('power-grid prints each machine and the fault events, and reports the critical clearing time', () => {
    const result = json(['run', 'power-grid', '--set', 'n=3', '--set', 'topology=ring', '--t-end', '6']);
    expect(result.columns).toEqual([
      't',
      'delta_1',
      'delta_2',
      'delta_3',
      'domega_1',
      'domega_2',
      'domega_3',
      'delta12',
      'E',
    ]);
    expect(result.events.map((event) => [event.name, event.t])).toEqual([
      ['fault', 5],
      ['clear', 5.2],
    ]);
    const pair = json<GridAnalysis>(['run', 'power-grid', '--set', 'D1=0', '--set', 'D2=0', '--t-end', '1']);
    expect(pair.analysis.equalArea!.criticalTime).toBeCloseTo(1.3153, 4);
  });
});

describe('simlab sweep', () => {
  /** The pool's port, answered in this process: the sweep's logic without threads. */
  const inProcess = (): SweepPort => {
    let reply: (message: FromSweepWorker) => void = () => {};
    return {
      post: (message) => queueMicrotask(() => reply(answerSweepJob(message))),
      listen: (answer) => (reply = answer),
      terminate: () => {},
    };
  };
  const sweep = async (args: string[]) => {
    const result = await runSweepCommand(args, inProcess, 2);
    return result;
  };

  it('averages the observable over the second half of one run per value, Kc and theory alongside', async () => {
    const result = await sweep([
      'kuramoto',
      '--vary',
      'K=1.5:3:4',
      '--set',
      'N=20000',
      '--set',
      'sampling=quantile',
      '--t-end',
      '100',
      '--every',
      '0.5',
    ]);
    expect(result.code).toBe(0);
    const output = parseSweep(result.stdout);
    expect(output.columns).toEqual(['K', 'r_mean', 'r_spread']);
    expect(output.average).toEqual({ from: 50, to: 100 });
    for (const [K, r] of output.rows) expect(Math.abs(r - Math.sqrt(1 - 1 / K))).toBeLessThan(5e-3);
  });

  it('prints CSV and rounds integer parameters', async () => {
    const result = await sweep([
      'power-grid',
      '--vary',
      'n=2:4:3',
      '--set',
      'topology=complete',
      '--observable',
      'delta12',
      '--t-end',
      '4',
      '--format',
      'csv',
    ]);
    expect(result.code).toBe(0);
    expect(result.stdout.split('\n')[0]).toBe('n,delta12_mean,delta12_spread');
    expect(
      result.stdout
        .trim()
        .split('\n')
        .slice(1)
        .map((line) => Number(line.split(',')[0])),
    ).toEqual([2, 3, 4]);
  });

  it.each([
    [['kuramoto'], /sweep needs --vary name=from:to:count/],
    [['kuramoto', '--vary', 'K=0:30:5'], /K=30 is not allowed: K must be a number from 0 to 10/],
    [['kuramoto', '--vary', 'K=0:3:1'], /--vary count=1 is not allowed/],
    [['kuramoto', '--vary', 'dist=0:1:3'], /only numeric parameters can be swept/],
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--observable', 'E'],
      /--observable=E is not allowed: kuramoto's observables are r, psi/,
    ],
    [['kuramoto', '--vary', 'K=0:3:3', '--t-end', '10', '--from', '10'], /--from=10 is not allowed/],
    [
      ['kuramoto', '--vary', 'N=10:30:3', '--set', 'coupling=ring', '--set', 'k_neighbors=6'],
      /--vary N=10: k_neighbors = 6 is not allowed with N = 10/,
    ],
    [['kuramoto', '--vary', 'K=0:3:3', '--field'], /unknown option '--field' for sweep/],
  ])('refuses %j on one line, exit 2', async (args, pattern) => {
    const result = await sweep(args);
    expect(result.code).toBe(2);
    expect(result.stdout).toBe('');
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(pattern);
  });

  it('runs on real worker threads, as the command line does', async () => {
    const threads = threadSweepPort(new URL('../../src/cli/sweepThread.ts', import.meta.url));
    const result = await runSweepCommand(
      ['kuramoto', '--vary', 'K=0:3:4', '--t-end', '20', '--workers', '2'],
      threads,
      2,
    );
    expect(result.code).toBe(0);
    const output = parseSweep(result.stdout);
    expect(output.workers).toBe(2);
    expect(output.rows.map((row) => row[0])).toEqual([0, 1, 2, 3]);
  });
});
