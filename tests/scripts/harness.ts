import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect } from 'vitest';
import type { OdeModel, ParamValues, SolverSettings } from '../../src/core/model';
import { applyPreset, defaultParams } from '../../src/core/params';
import { runModel } from '../../src/engine/run';
import { type Language, generateScript } from '../../src/scripts';
import { runCommandLine } from '../../src/scripts/command';
import { models } from '../../src/models/registry';

/** Every ODE model of the registry, each of which must have a script. */
export const odeModels = models.filter((model): model is OdeModel => model.kind === 'ode');

/**
 * How far the script's numbers may stray from the engine's, in units of the solver's own error
 * bound rtol·|value| + atol (|value| the column's largest magnitude). Both runs keep their local
 * error below that bound; over the test's few seconds the global error grows from it, by at most
 * about e^{λt} for the chaotic models (the double pendulum: e^{2·2} ≈ 50), so 1e4 of it holds all.
 */
export const TOLERANCE_FACTOR = 1e4;

/** Whether a command runs here (`python3 -c 'import scipy'`, `octave --version`). */
export function available(command: string, args: readonly string[]): boolean {
  return spawnSync(command, args, { stdio: 'ignore' }).status === 0;
}

/** A uniform number in [0, 1) from a seed (mulberry32): the same "random" parameters every run. */
function seeded(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), a | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A random parameter set near the defaults that the model accepts and the engine runs through its
 * horizon: each number moved by up to a fifth of its range from its default (by up to a fifth of
 * the decades on a log scale), each choice at random, each whole number (a size: oscillators,
 * machines) from its minimum to twice its default. Sets the engine halts (a ball brought to rest,
 * a graze) are drawn again: the scripts leave those stops out, and say so.
 */
export function randomParams(model: OdeModel, seed: number): ParamValues {
  const random = seeded(seed);
  for (let attempt = 0; attempt < 100; attempt++) {
    const params: ParamValues = {};
    for (const spec of model.params) {
      const u = random();
      const shift = 0.4 * u - 0.2;
      if (spec.kind === 'choice') params[spec.name] = spec.choices![Math.floor(u * spec.choices!.length)]!;
      else if (spec.kind === 'integer') {
        const top = Math.min(spec.max!, Math.max(spec.min!, 2 * (spec.default as number)));
        params[spec.name] = spec.min! + Math.floor(u * (top - spec.min! + 1));
      } else if (spec.kind === 'number') {
        const { min, max } = spec as { min: number; max: number };
        const value = spec.default as number;
        const moved =
          spec.scale === 'log' && min > 0 && value > 0 ? value * (max / min) ** shift : value + shift * (max - min);
        params[spec.name] = Math.min(max, Math.max(min, moved));
      } else params[spec.name] = spec.default;
    }
    if (model.checkParams?.(params)) continue;
    const tEnd = horizonOf(model, params);
    if (
      runModel(model, params, { tEnd, every: model.defaults.every, solver: referenceSolver(model) }).status ===
      'completed'
    )
      return params;
  }
  throw new Error(`no random parameters for ${model.id} pass its checks and run to the end`);
}

export interface Case {
  readonly label: string;
  readonly params: ParamValues;
}

/** The defaults, the last preset, and a random set. */
export function casesOf(model: OdeModel): Case[] {
  const preset = model.presets.at(-1)!;
  return [
    { label: 'defaults', params: defaultParams(model.params) },
    { label: `preset ${preset.name}`, params: applyPreset(model.params, preset) },
    { label: 'random', params: randomParams(model, 7) },
  ];
}

/** The run's length in the test: two seconds, or past the last time event (a fault and its clearing). */
export function horizonOf(model: OdeModel, params: ParamValues): number {
  const times = (model.script!(params).timeEvents ?? []).map((event) => event.time);
  return Math.min(model.defaults.tEnd, Math.max(2, ...times.map((time) => time + 0.5)));
}

/** The solver the script runs: the model's, but adaptive for a fixed-step one (see solverNote). */
function referenceSolver(model: OdeModel): SolverSettings {
  const solver = model.solverDefaults;
  return solver.method === 'rk4' ? { ...solver, method: 'dop853' } : solver;
}

export interface Outcome {
  readonly columns: string[];
  readonly rows: number[][];
  readonly events: { name: string; t: number }[];
  readonly seconds: number;
}

/** Runs the script through the interpreter and reads its CSV and its events. */
export function runScript(command: string, args: readonly string[], file: string, script: string): Outcome {
  const directory = mkdtempSync(join(tmpdir(), 'simlab-script-'));
  try {
    const path = join(directory, file);
    writeFileSync(path, script);
    const started = performance.now();
    // A script that hangs fails the test instead of holding it.
    const result = spawnSync(command, [...args, path], { encoding: 'utf8', maxBuffer: 1 << 28, timeout: 300_000 });
    const seconds = (performance.now() - started) / 1000;
    expect(result.status, result.stderr).toBe(0);
    const [header, ...lines] = result.stdout.trim().split('\n');
    const events = [...result.stderr.matchAll(/^event (\S+) t=(\S+)$/gm)].map((m) => ({
      name: m[1]!,
      t: Number(m[2]),
    }));
    return { columns: header!.split(','), rows: lines.map((line) => line.split(',').map(Number)), events, seconds };
  } finally {
    rmSync(directory, { recursive: true, force: true });
  }
}

export interface Agreement {
  /** The largest difference over every column but h_step, in units of rtol·scale + atol. */
  readonly worst: number;
  readonly column: string;
  /** The largest difference of a jump or time event's time (s). */
  readonly eventTime: number;
}

/**
 * The script's run against the engine's with the same parameters, tolerances and sample times:
 * the same columns, the same times, every value within the bound, and the same jump and time
 * events (impacts, contacts, faults) at the same times.
 */
export function compare(
  model: OdeModel,
  params: ParamValues,
  language: Language,
  run: (script: string) => Outcome,
  options: { factor: number; eventTolerance: number },
): Agreement & { seconds: number } {
  const tEnd = horizonOf(model, params);
  const every = model.defaults.every;
  const solver = model.solverDefaults;
  const command = runCommandLine(model, params, solver, tEnd, every);
  const script = generateScript({ model, params, solver, tEnd, every, command }, language);
  const engine = runModel(model, params, { tEnd, every, solver: referenceSolver(model) });
  expect(engine.status, engine.message ?? '').toBe('completed');
  const outcome = run(script);
  expect(outcome.columns).toEqual(engine.columns);
  expect(outcome.rows.length).toBe(engine.rows.length);
  const { rtol, atol } = solver;
  let worst = 0;
  let column = '';
  engine.columns.forEach((name, j) => {
    if (name === 'h_step') return;
    const scale = Math.max(...engine.rows.map((row) => Math.abs(row[j]!)));
    const bound = rtol * scale + atol;
    engine.rows.forEach((row, i) => {
      const error = Math.abs(outcome.rows[i]![j]! - row[j]!) / bound;
      if (!(error <= worst)) {
        worst = error;
        column = name;
      }
    });
  });
  expect(worst, `${column} strays ${worst.toExponential(2)} bounds`).toBeLessThanOrEqual(options.factor);
  // Impacts, contacts and switches stop the integration in both: they must happen alike.
  const stopping = new Set([
    ...(model.script!(params).events ?? []).filter((event) => event.jump).map((event) => event.name),
    ...(model.script!(params).timeEvents ?? []).map((event) => event.name),
  ]);
  const theirs = outcome.events.filter((event) => stopping.has(event.name));
  const ours = engine.events.filter((event) => stopping.has(event.name));
  expect(theirs.map((event) => event.name)).toEqual(ours.map((event) => event.name));
  const eventTime = Math.max(0, ...ours.map((event, i) => Math.abs(event.t - theirs[i]!.t)));
  expect(eventTime).toBeLessThanOrEqual(options.eventTolerance);
  return { worst, column, eventTime, seconds: outcome.seconds };
}
