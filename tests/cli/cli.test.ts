import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { EXIT_TIME_LIMIT, runCommand, runSweepCommand } from '../../src/cli/commands';
import { terminalProgress } from '../../src/cli/progress';
import { threadSweepPort } from '../../src/cli/threadSweepPort';
import { type FromSweepWorker, answerSweepJob, runSweepJob } from '../../src/engine/sweep';
import type { SweepPort } from '../../src/engine/sweepPool';
import type { PlateAnalysis } from '../../src/models/heat-plate/model';
import type { KuramotoAnalysis } from '../../src/models/kuramoto/model';
import type { GridAnalysis } from '../../src/models/power-grid/model';
import type { PulleyAnalysis } from '../../src/models/pulley-chaos/model';
import { findModel, models } from '../../src/models/registry';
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
    expect(out.columns).toEqual(['t', 'x1', 'x2', 'v1', 'v2', 'H', 'h_step']);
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
    expect(lines[0]).toBe('t,x,y,vx,vy,E,K,h_step');
    expect(lines).toHaveLength(6);
    const first = lines[1]!.split(',').map(Number);
    expect(first.slice(0, 7)).toEqual([0, 0.3, 1.5, 0, 0, 14.715, 0.44145]);
    // The sample at t = 0 reports the first step: the ball falls from rest, the step is short but real.
    expect(first[7]).toBeGreaterThan(0);
    expect(first[7]).toBeLessThan(0.25);
  });

  it('ends each ODE row with h_step: RK4 prints its dt, and the last step shortened to land on --t-end', () => {
    const out = json(['run', 'pendulum', '--method', 'rk4', '--dt', '0.01', '--t-end', '1', '--every', '0.1']);
    expect(out.columns.at(-1)).toBe('h_step');
    const steps = out.rows.map((row) => row.at(-1)!);
    expect(steps).toHaveLength(11);
    for (const h of steps.slice(0, -1)) expect(h).toBe(0.01);
    // A hundred steps of 0.01 add up to an ulp or so off 1: the last one is what lands on it.
    expect(Math.abs(steps.at(-1)! - 0.01)).toBeLessThan(1e-12);
    const adaptive = json(['run', 'pendulum', '--t-end', '10', '--every', '0.5']);
    const sizes = adaptive.rows.map((row) => row.at(-1)!);
    expect(sizes.every((h) => h > 0 && h <= 10)).toBe(true);
    expect(new Set(sizes).size).toBeGreaterThan(1);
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
    [['run', 'pulley-chaos', '--t-end', '--format', 'csv'], /^simlab: --t-end needs a value$/],
    [['run', 'pulley-chaos', '--set', '--t-end', '1'], /^simlab: --set needs a value$/],
    [
      ['run', 'pulley-chaos', '--set', 'omega=0x2'],
      /^simlab: omega=0x2 is not allowed: omega must be a number from 0.1 to 5 rad\/s, written in decimal or scientific notation$/,
    ],
    [['run', 'pulley-chaos', '--set', 'omega=0b11'], /omega=0b11 is not allowed: .*decimal or scientific notation/],
    [['run', 'pulley-chaos', '--set', 'omega=0o7'], /omega=0o7 is not allowed/],
    [['run', 'pulley-chaos', '--set', 'omega=Infinity'], /omega=Infinity is not allowed/],
    [['run', 'pulley-chaos', '--t-end', '0x10'], /--t-end=0x10 is not allowed: .*decimal or scientific notation/],
    [['run', 'pulley-chaos', '--t-end', 'Infinity'], /--t-end=Infinity is not allowed/],
    [['run', 'pulley-chaos', '--every', ''], /--every= is not allowed/],
    [
      ['run', 'pulley-chaos', '--max-seconds', '0'],
      /--max-seconds=0 is not allowed: --max-seconds must be a finite number > 0/,
    ],
    [
      ['run', 'pulley-chaos', '--set', 'omega=1', '--set', 'omega=2'],
      /^simlab: --set omega is given twice \('1' and '2'\): give it once$/,
    ],
    [['run', 'pulley-chaos', '--t-end', '1', '--t-end=2'], /--t-end is given twice \('1' and '2'\)/],
    [['list', 'extra'], /^simlab: list takes no arguments, got 'extra'$/],
    [['run', 'pulley-chaos', 'extra'], /unexpected word 'extra': run takes one model id, then options/],
    [
      ['run', 'pulley-chaos', '--field'],
      /--field does not apply to pulley-chaos: only a model with a field prints it \(heat-plate\)/,
    ],
    [['run', 'pulley-chaos', '--state'], /--state does not apply to pulley-chaos/],
    [['run', 'heat-plate', '--field=yes'], /--field takes no value/],
  ])('rejects %j with exit code 2 and one line on stderr', (argv, pattern) => rejects(argv, pattern));

  it('cuts a huge value short in its message, naming its length', () => {
    const huge = '7'.repeat(100_000);
    for (const argv of [
      ['run', 'pulley-chaos', '--set', `omega=${huge}`],
      ['run', 'pulley-chaos', '--t-end', huge],
      ['run', huge],
      ['run', 'pulley-chaos', '--set', `${huge}=1`],
    ]) {
      const result = runCommand(argv);
      expect(result.code).toBe(2);
      expect(result.stderr).toContain(`${'7'.repeat(40)}… (100000 characters)`);
      expect(result.stderr.length).toBeLessThan(400);
    }
  });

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
    expect(piped.stdout).toBe('t,x1,x2,v1,v2,H,h_step\n');
    expect(piped.stderr).toBe('');
    expect(piped.status).toBe(141);
  });
});

describe('simlab with stdout closed', () => {
  it.skipIf(!existsSync('/proc/self/fdinfo'))(
    'exits 1 with one line when the shell closed stdout, 0 into /dev/null',
    () => {
      const closed = spawnSync('bash', ['-c', 'npm run --silent simlab -- list >&-'], { encoding: 'utf8' });
      expect(closed.stderr).toBe('simlab: write error: stdout is closed (Bad file descriptor)\n');
      expect(closed.status).toBe(1);
      const discarded = spawnSync('bash', ['-c', 'npm run --silent simlab -- list > /dev/null'], { encoding: 'utf8' });
      expect(discarded.stderr).toBe('');
      expect(discarded.status).toBe(0);
    },
  );
});

describe('simlab run: bounded work', () => {
  it.each([
    [['run', 'pulley-chaos', '--t-end', '1e12', '--every', '1e7'], /lower --t-end \(about .* s fits\)/],
    [['run', 'pulley-chaos', '--t-end', '1e308', '--every', '1e306'], /--t-end=1e308/],
  ])('refuses %j, whose pace says it would outlast the limit, naming what to change', (argv, pattern) => {
    const result = runCommand(argv);
    expect(result.code).toBe(2);
    expect(result.stdout).toBe('');
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(
      /would take about .*, over the limit of 60 s: its first .* s of CPU time reached t = /,
    );
    expect(result.stderr).toMatch(pattern);
    expect(result.stderr).toMatch(/make each step cheaper \(--method, --rtol, --atol, --dt\) or raise --max-seconds$/);
  });

  it('refuses a 1025 × 1025 plate at its default end time, naming the grid', () => {
    rejects(
      ['run', 'heat-plate', '--set', 'nx=1025', '--set', 'ny=1025'],
      /run heat-plate to --t-end=600 would take .*make each step cheaper \(nx=1025, ny=1025, scheme, dt/,
    );
  });

  it('refuses a run whose first step outlasts the limit, giving that step up at the limit', () => {
    // One Jacobi solve to 1e-12 on 513² at Fo ≈ 1e7 runs 20,000 sweeps, many seconds: it gives up at 1 s.
    const grid = ['nx=513', 'ny=513', 'scheme=implicit', 'solver=jacobi', 'tol=1e-12', 'dt=1e6'];
    rejects(
      ['run', 'heat-plate', ...grid.flatMap((value) => ['--set', value]), '--t-end', '1e6', '--max-seconds', '1'],
      /did not finish its first step within the limit of 1 s \(.* s of CPU time\)\. To run it, make each step cheaper \(nx=513, ny=513, scheme=implicit, solver=jacobi, tol=1e-12, dt=1e6/,
    );
  });

  /** A clock that speeds up (k² ms at its k-th reading): the start's pace looks fine, then time runs out. */
  const acceleratingClock = () => {
    let readings = 0;
    return () => (++readings) ** 2;
  };

  it('halts a run its time limit stops, with its rows so far and a distinct exit code', () => {
    const argv = ['run', 'pulley-chaos', '--t-end', '100', '--every', '0.5', '--max-seconds', '10'];
    const result = runCommand(argv, { now: acceleratingClock() });
    expect(result.code).toBe(EXIT_TIME_LIMIT);
    expect(result.stderr).toMatch(
      /^simlab: note: the time limit of 10 s \(--max-seconds\) stopped the run at t = [\d.]+ s, before --t-end = 100 s: the rows so far are kept$/,
    );
    const out = parseRun(result.stdout);
    expect(out.status).toBe('halted');
    const last = out.rows.at(-1)![0]!;
    expect(last).toBeGreaterThan(0);
    expect(last).toBeLessThan(100);
    // The rows so far are the full run's rows: stopping early changes no number.
    const full = json([...argv.slice(0, -2), '--max-seconds', '3600']);
    expect(full.status).toBe('completed');
    expect(out.rows.slice(0, -1)).toEqual(full.rows.slice(0, out.rows.length - 1));
  });

  it('draws a progress line in place on a terminal once a run passes 2 s, and wipes it at the end', () => {
    const written: string[] = [];
    let readings = 0;
    // 100 ms a reading: the run "lasts" long enough to show progress, whatever the machine.
    const clock = () => 100 * ++readings;
    const argv = ['run', 'pulley-chaos', '--t-end', '50', '--every', '1', '--max-seconds', '1e6'];
    const result = runCommand(argv, { progress: (text) => written.push(text), now: clock });
    expect(result.code, result.stderr).toBe(0);
    expect(written.length).toBeGreaterThan(2);
    for (const text of written) expect(text.startsWith('\r')).toBe(true);
    expect(written[0]).toMatch(
      /^\rsimlab: \[[#.]{20}\] +\d+% {2}t = [\d.]+ of 50 s, [\d.e]+ simulated s\/s, [\d.]+ (s|min) left$/,
    );
    expect(written.at(-1)).toMatch(/^\r +\r$/);
    expect(parseRun(result.stdout).rows).toEqual(json(argv).rows);
  });

  it('shows no progress with --quiet, nor when stderr is not a terminal', () => {
    const written: string[] = [];
    let readings = 0;
    const clock = () => 100 * ++readings;
    const argv = ['run', 'pulley-chaos', '--t-end', '50', '--every', '1', '--max-seconds', '1e6', '--quiet'];
    expect(runCommand(argv, { progress: (text) => written.push(text), now: clock }).code).toBe(0);
    expect(written).toEqual([]);
    const file = { isTTY: false, write: (text: string) => written.push(text) };
    expect(terminalProgress(file)).toBeUndefined();
    expect(terminalProgress({ write: (text: string) => written.push(text) })).toBeUndefined();
    const terminal = { isTTY: true, write: (text: string) => written.push(text) };
    terminalProgress(terminal)!('\rsimlab: 50%');
    expect(written).toEqual(['\rsimlab: 50%']);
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
  it('kuramoto prints t, r, psi, h_step by default and every phase with --state', () => {
    const compact = json<KuramotoAnalysis>(['run', 'kuramoto', '--set', 'N=1000', '--t-end', '2', '--every', '1']);
    expect(compact.columns).toEqual(['t', 'r', 'psi', 'h_step']);
    expect(compact.analysis.Kc).toBe(1);
    const full = json(['run', 'kuramoto', '--set', 'N=5', '--set', 'M=1', '--t-end', '1', '--every', '1', '--state']);
    expect(full.columns).toEqual([
      't',
      ...[1, 2, 3, 4, 5].map((i) => `theta_${i}`),
      ...[1, 2, 3, 4, 5].map((i) => `dtheta_${i}`),
      'r',
      'psi',
      'h_step',
    ]);
    expect(full.rows[0]).toHaveLength(14);
  });

  it('kuramoto refuses to print every phase of a huge run, saying what to change', () => {
    rejects(
      ['run', 'kuramoto', '--set', 'N=100000', '--t-end', '1000', '--every', '0.1', '--state'],
      /100004 columns gives more than 50000000 values: raise --every/,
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
      'h_step',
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
      post: (message) => void answerSweepJob(message).then(reply),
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
      // Four runs of 20,000 oscillators, one after another in this process: a loaded machine may need more than a minute.
      '--max-seconds',
      '3600',
    ]);
    expect(result.code, result.stderr).toBe(0);
    const output = parseSweep(result.stdout);
    expect(output.columns).toEqual(['K', 'r_mean', 'r_spread', 'status', 'message']);
    expect(output.average).toEqual({ from: 50, to: 100, samples: 101 });
    for (const [K, r, , status, message] of output.rows) {
      expect(Math.abs(r! - Math.sqrt(1 - 1 / K))).toBeLessThan(5e-3);
      expect([status, message]).toEqual(['completed', null]);
    }
  });

  describe('--stat: the mean, rms, max or min over the same window', () => {
    // With g = 0 and no damping the drive alone turns the pendulum: ω = (A/Ω) sin Ωt, so
    // E = ½ L² ω² = c sin²(Ωt) with c = ½ (L A/Ω)². With Ω = π/2, the 101 samples of t = 10…20 at
    // 0.1 s hold five periods of sin² and one more sample (t = 20, where sin² = 0): Σ sin² = 50 and
    // Σ sin⁴ = 100·3/8, so mean = 50c/101 and rms = c√(37.5/101); max = c (t = 11), min = 0 (t = 10).
    const Omega = Math.PI / 2;
    const driven = (stat: string) =>
      sweep([
        'pendulum',
        ...['--vary', 'A=1:3:2', '--set', 'g=0', '--set', 'L=2', '--set', 'theta0=0', '--set', `Omega=${Omega}`],
        ...['--observable', 'E', '--stat', stat, '--t-end', '20', '--from', '10', '--every', '0.1'],
        ...['--rtol', '1e-12', '--atol', '1e-14'],
      ]);
    const expected = { mean: 50 / 101, rms: Math.sqrt(37.5 / 101), max: 1, min: 0 };

    it.each(Object.entries(expected))('%s of a driven free rotor is its closed form', async (stat, factor) => {
      const result = await driven(stat);
      expect(result.code, result.stderr).toBe(0);
      const output = parseSweep(result.stdout);
      expect(output.stat).toBe(stat);
      expect(output.columns).toEqual(['A', `E_${stat}`, 'E_spread', 'status', 'message']);
      expect(output.average).toEqual({ from: 10, to: 20, samples: 101 });
      expect(output.rows.map((row) => row[0])).toEqual([1, 3]);
      for (const [A, value, , status] of output.rows) {
        const c = 0.5 * ((2 * A) / Omega) ** 2;
        expect(status).toBe('completed');
        expect(Math.abs(value! - factor * c)).toBeLessThan(1e-9 * c);
      }
    });

    it('sweeps a state variable as well as an observable: the swing of a free rotor', async () => {
      // g = 0 and ω(0) = 0 with the drive alone: θ = θ0 + (A/Ω²)(1 − cos Ωt), whose max over whole
      // periods is θ0 + 2A/Ω² and min θ0.
      const rotor = (stat: string) =>
        sweep([
          'pendulum',
          ...['--vary', 'theta0=0:0.5:2', '--set', 'g=0', '--set', 'A=1', '--set', `Omega=${Omega}`],
          ...['--observable', 'theta', '--stat', stat, '--t-end', '20', '--from', '10', '--every', '0.1'],
          ...['--rtol', '1e-12', '--atol', '1e-14'],
        ]);
      for (const [stat, offset] of [
        ['max', 2 / Omega ** 2],
        ['min', 0],
      ] as const) {
        const result = await rotor(stat);
        expect(result.code, result.stderr).toBe(0);
        const output = parseSweep(result.stdout);
        expect(output.columns).toEqual(['theta0', `theta_${stat}`, 'theta_spread', 'status', 'message']);
        for (const [theta0, value] of output.rows) expect(Math.abs(value! - theta0 - offset)).toBeLessThan(1e-9);
      }
      // A name that is neither is refused with the ones allowed, states included.
      const unknown = await sweep(['pendulum', '--vary', 'A=0:1:2', '--observable', 'phi']);
      expect(unknown.code).toBe(2);
      expect(unknown.stderr).toMatch(/phi.*E, theta_exact, theta, omega/);
    });

    it('takes max and min over every sample of the window that `run` prints, not fewer', async () => {
      // A damped, driven pendulum: no closed form, so the rows of `run` are the reference.
      const settings = [
        '--set',
        'alpha=0.3',
        '--set',
        'A=1.2',
        '--set',
        'Omega=2.2',
        '--t-end',
        '30',
        '--every',
        '0.05',
      ];
      const run = json(['run', 'pendulum', ...settings]);
      const energies = run.rows.filter((row) => row[0]! >= 12).map((row) => row[run.columns.indexOf('E')]!);
      const stats = await Promise.all(
        ['mean', 'rms', 'max', 'min'].map(async (stat) => {
          const result = await sweep([
            'pendulum',
            ...['--vary', 'L=1:2:2', '--observable', 'E', '--stat', stat, '--from', '12', ...settings],
          ]);
          return parseSweep(result.stdout);
        }),
      );
      const [mean, rms, max, min] = stats.map((output) => output.rows[0]![1]!);
      expect(stats[0]!.average.samples).toBe(energies.length);
      expect(max).toBe(Math.max(...energies));
      expect(min).toBe(Math.min(...energies));
      const sum = energies.reduce((total, value) => total + value, 0);
      expect(mean).toBeCloseTo(sum / energies.length, 12);
      expect(rms).toBeCloseTo(Math.sqrt(energies.reduce((total, e) => total + e * e, 0) / energies.length), 12);
      // The mean's row is the same as without --stat: the default is today's sweep.
      const plain = await sweep(['pendulum', '--vary', 'L=1:2:2', '--observable', 'E', '--from', '12', ...settings]);
      expect(parseSweep(plain.stdout).rows).toEqual(stats[0]!.rows);
      expect(parseSweep(plain.stdout).columns).toEqual(['L', 'E_mean', 'E_spread', 'status', 'message']);
    });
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
    expect(result.stdout.split('\n')[0]).toBe('n,delta12_mean,delta12_spread,status,message');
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
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--stat', 'median'],
      /^simlab: --stat=median is not allowed: --stat must be one of mean, rms, max, min$/,
    ],
    [['kuramoto', '--vary', 'K=0:3:3', '--stat'], /^simlab: --stat needs a value$/],
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--stat', 'max', '--t-end', '50', '--every', '40'],
      /^simlab: the maximum from --from=25 to --t-end=50 with --every=40 holds 1 sample: it needs at least 2/,
    ],
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--t-end', '50', '--every', '100'],
      /^simlab: the average from --from=25 to --t-end=50 with --every=100 holds 0 samples: it needs at least 2; lower --every \(to at most 12.5\) or lower --from$/,
    ],
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--t-end', '50', '--every', '40'],
      /--every=40 holds 1 sample: it needs at least 2/,
    ],
    [['kuramoto', '--vary', 'K=0:3:3', '--every', '1e-9'], /more than 5000000 samples a run: raise --every/],
    [
      ['kuramoto', '--vary', 'N=2:3:10'],
      /^simlab: --vary N=2:3:10 gives 10 runs but only 2 distinct values of the whole number N: use a count of at most 2$/,
    ],
    [['kuramoto', '--vary', 'K=0x0:3:3'], /K=0x0 is not allowed/],
    [['kuramoto', '--vary', 'K=0:3:3', '--set', 'K=1'], /--vary K and --set K both give K/],
    [['kuramoto', '--vary', 'K=0:3:3', 'extra'], /unexpected word 'extra'/],
    [
      ['kuramoto', '--vary', 'K=0:3:3', '--t-end', '1e12', '--every', '1e9'],
      /sweep kuramoto of 3 runs to --t-end=1e12 on 2 workers would take about .*, fewer values in --vary K=0:3:3, more --workers/,
    ],
  ])('refuses %j on one line, exit 2', async (args, pattern) => {
    const result = await sweep(args);
    expect(result.code).toBe(2);
    expect(result.stdout).toBe('');
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(pattern);
  });

  it('gives each row its run status and message: a halted run says why, with exit 0 and a note', async () => {
    const result = await sweep(['parabola-ball', '--vary', 'e=0:0.5:3', '--t-end', '20']);
    expect(result.code, result.stderr).toBe(0);
    expect(result.stderr).toMatch(
      /^simlab: note: 1 of 3 runs halted, the first e=0: the ball stays on the floor at t = /,
    );
    const output = parseSweep(result.stdout);
    expect(output.rows[0]!.slice(0, 4)).toEqual([0, null, null, 'halted']);
    expect(output.rows[0]![4]).toMatch(/the ball stays on the floor/);
    for (const row of output.rows.slice(1)) expect(row.slice(3)).toEqual(['completed', null]);
    const csv = await sweep(['parabola-ball', '--vary', 'e=0:0.5:3', '--t-end', '20', '--format', 'csv']);
    const lines = csv.stdout.trim().split('\n');
    expect(lines[0]).toBe('e,E_mean,E_spread,status,message');
    expect(lines[1]).toMatch(/^0,,,halted,"the ball stays on the floor at t = [\d.]+ s \(e = 0\): .*"$/);
    expect(lines[2]).toMatch(/^0.25,[\d.e-]+,[\d.e-]+,completed,$/);
  });

  it('exits 1 when every run failed, each row saying so', async () => {
    const result = await sweep(['kuramoto', '--vary', 'K=1:2:2', '--set', 'M=0.01', '--set', 'N=50', '--t-end', '50']);
    expect(result.code).toBe(1);
    expect(result.stderr.trim().split('\n')).toHaveLength(1);
    expect(result.stderr).toMatch(/^simlab: error: 2 of 2 runs failed, the first K=1: the solution became non-finite/);
    const output = parseSweep(result.stdout);
    for (const row of output.rows) {
      expect(row[3]).toBe('failed');
      expect(row[4]).toMatch(/non-finite/);
    }
  });

  it('halts a job whose deadline has passed, saying so', () => {
    const outcome = runSweepJob(findModel('pulley-chaos')!, {
      modelId: 'pulley-chaos',
      params: { omega: 1, x1: 1.6, x2: -0.4, v1: 0, v2: 0 },
      solver: null,
      tEnd: 100,
      from: 50,
      every: 0.05,
      observable: 'H',
      deadline: Date.now() - 1,
    });
    expect(outcome.status).toBe('halted');
    expect(outcome.message).toMatch(/^the sweep's time limit ran out at t = [\d.]+ s, before --t-end = 100 s$/);
    expect(outcome.reached).toBeLessThan(100);
    expect(outcome.samples).toBe(0);
  });

  it('draws its progress in runs done on a terminal, and wipes it at the end', async () => {
    const written: string[] = [];
    let readings = 0;
    // A second a reading: each run finished "takes" long enough to show progress.
    const clock = () => 1000 * ++readings;
    const result = await runSweepCommand(
      ['parabola-ball', '--vary', 'e=0.2:0.6:3', '--t-end', '10', '--max-seconds', '1e6'],
      inProcess,
      2,
      { progress: (text) => written.push(text), now: clock },
    );
    expect(result.code, result.stderr).toBe(0);
    expect(
      written.some((text) => /^\rsimlab: \[[#.]{20}\] +\d+% {2}[1-3] of 3 runs, [\d.]+ s so far, /.test(text)),
    ).toBe(true);
    expect(written.at(-1)).toMatch(/^\r +\r$/);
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
