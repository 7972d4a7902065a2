import type { Model, ParamValue, ParamValues, SolverSettings } from '../core/model';
import { solverSpecs } from '../core/solverSettings';
import { ParamError, applyPreset, defaultParams, findSpec, parseParam } from '../core/params';
import { runModel } from '../engine/run';
import type { SweepJob } from '../engine/sweep';
import { type SweepPort, SweepPool } from '../engine/sweepPool';
import { findModel, models } from '../models/registry';
import { type MethodEntry, methodTable } from '../solvers/methods';

export interface CommandResult {
  stdout: string;
  stderr: string;
  code: number;
}

/** A usage error: reported as one line on stderr, exit code 2. */
class UsageError extends Error {}

/** The solver flags, one per solver setting: `--method a|b|c`, then `--name NAME` for the numeric ones. */
const SOLVER_USAGE = solverSpecs
  .map((spec) => `[--${spec.name} ${spec.choices ? spec.choices.join('|') : spec.name.toUpperCase()}]`)
  .join(' ');

const USAGE = `usage: simlab list
       simlab run <model> [--set name=value]... [--preset NAME] [--t-end T] [--every DT]
                  ${SOLVER_USAGE} [--format json|csv] [--field] [--state]
       simlab sweep <model> --vary name=from:to:count [--observable NAME] [--from T0] [--workers N]
                  [--set name=value]... [--preset NAME] [--t-end T] [--every DT] [solver options] [--format json|csv]`;

/** The most rows one run may print; beyond it the output is a mistake more often than a wish. */
const MAX_ROWS = 5_000_000;
/** The most values (rows × columns) one run may print: every phase of 100,000 oscillators adds up fast. */
const MAX_CELLS = 50_000_000;

export function runCommand(argv: readonly string[]): CommandResult {
  try {
    const [command, ...rest] = argv;
    if (command === 'list') return ok(`${JSON.stringify(models.map(describeModel), null, 2)}\n`);
    if (command === 'run') return run(rest);
    if (command === undefined || command === '--help' || command === '-h' || command === 'help')
      return ok(`${USAGE}\n`);
    throw new UsageError(`unknown command '${command}': use list, run or sweep`);
  } catch (error) {
    return failure(error);
  }
}

/**
 * `simlab sweep`: one run per value of a parameter, each reduced to the long-time average of an
 * observable, spread over a pool of workers (`spawn` makes one: a worker thread, or in tests an
 * in-process stand-in).
 */
export async function runSweepCommand(
  args: readonly string[],
  spawn: () => SweepPort,
  defaultWorkers: number,
): Promise<CommandResult> {
  try {
    return await sweep(args, spawn, defaultWorkers);
  } catch (error) {
    return failure(error);
  }
}

function failure(error: unknown): CommandResult {
  if (error instanceof UsageError || error instanceof ParamError)
    return { stdout: '', stderr: `simlab: ${error.message}`, code: 2 };
  const message = error instanceof Error ? error.message : String(error);
  return { stdout: '', stderr: `simlab: internal error: ${message}`, code: 1 };
}

function ok(stdout: string): CommandResult {
  return { stdout, stderr: '', code: 0 };
}

function describeModel(model: Model) {
  return {
    id: model.id,
    title: model.title,
    chapter: model.chapter,
    summary: model.summary,
    params: model.params.map((spec) => ({
      name: spec.name,
      label: spec.label,
      unit: spec.unit,
      kind: spec.kind,
      ...(spec.min !== undefined ? { min: spec.min } : {}),
      ...(spec.max !== undefined ? { max: spec.max } : {}),
      ...(spec.choices ? { choices: spec.choices } : {}),
      default: spec.default,
    })),
    state: model.stateNamesFor?.(defaultParams(model.params)) ?? model.stateNames,
    ...(model.compactColumns ? { compactColumns: 'the state is left out of the columns unless --state is given' } : {}),
    observables: model.observableNames,
    events: model.eventNames,
    presets: model.presets.map((preset) => ({ name: preset.name, label: preset.label, values: preset.values })),
    defaults: { ...model.defaults, ...(model.kind === 'ode' ? { solver: model.solverDefaults } : {}) },
    ...(model.kind === 'ode' ? { methods: methodTable.map(describeMethod) } : {}),
  };
}

function describeMethod(method: MethodEntry) {
  return {
    name: method.name,
    label: method.label,
    steps: method.stepControl,
    formulation: method.formulation,
    settings: method.settings,
  };
}

interface RunArguments {
  modelId: string;
  sets: [string, string][];
  preset?: string;
  options: Map<string, string>;
}

const SOLVER_OPTIONS = solverSpecs.map((spec) => `--${spec.name}`);
const VALUE_OPTIONS = ['--preset', '--t-end', '--every', ...SOLVER_OPTIONS, '--format'];
/** Options that switch on an extra output: the heat plate's final field, every phase of the Kuramoto ring. */
const FLAG_OPTIONS = ['--field', '--state'];

function parseArguments(
  command: string,
  args: readonly string[],
  valueOptions: readonly string[],
  flagOptions: readonly string[],
): RunArguments {
  const [modelId, ...rest] = args;
  if (modelId === undefined || modelId.startsWith('--'))
    throw new UsageError(`${command} needs a model id: see simlab list`);
  const sets: [string, string][] = [];
  const options = new Map<string, string>();
  for (let i = 0; i < rest.length; i++) {
    const arg = rest[i]!;
    const [flag, inline] =
      arg.includes('=') && arg.startsWith('--')
        ? [arg.slice(0, arg.indexOf('=')), arg.slice(arg.indexOf('=') + 1)]
        : [arg, undefined];
    if (flagOptions.includes(flag) && inline === undefined) {
      options.set(flag, 'true');
      continue;
    }
    if (flag !== '--set' && !valueOptions.includes(flag))
      throw new UsageError(`unknown option '${arg}' for ${command}`);
    const value = inline ?? rest[++i];
    if (value === undefined) throw new UsageError(`${flag} needs a value`);
    if (flag === '--set') {
      const eq = value.indexOf('=');
      if (eq <= 0) throw new UsageError(`--set takes name=value, got '${value}'`);
      sets.push([value.slice(0, eq), value.slice(eq + 1)]);
    } else {
      options.set(flag, value);
    }
  }
  const preset = options.get('--preset');
  return { modelId, sets, options, ...(preset !== undefined ? { preset } : {}) };
}

function positiveNumber(options: Map<string, string>, flag: string, fallback: number, allowZero = false): number {
  const raw = options.get(flag);
  if (raw === undefined) return fallback;
  const value = raw.trim() === '' ? Number.NaN : Number(raw);
  if (!Number.isFinite(value) || value < 0 || (!allowZero && value === 0))
    throw new UsageError(`${flag}=${raw} is not allowed: ${flag} must be a finite number ${allowZero ? '≥ 0' : '> 0'}`);
  return value;
}

/** Solver options are checked against the same specs as the page's solver panel and the URL. */
function solverOption(options: Map<string, string>, name: string, fallback: ParamValue): ParamValue {
  const raw = options.get(`--${name}`);
  if (raw === undefined) return fallback;
  const spec = findSpec(solverSpecs, name)!;
  return parseParam({ ...spec, name: `--${name}` }, raw);
}

/** The model named on the command line and its parameters: defaults, then the preset, then each --set. */
function modelAndParams(parsed: RunArguments): { model: Model; params: ParamValues } {
  const model = findModel(parsed.modelId);
  if (!model)
    throw new UsageError(`unknown model '${parsed.modelId}': known models are ${models.map((m) => m.id).join(', ')}`);
  let params: ParamValues = defaultParams(model.params);
  if (parsed.preset !== undefined) {
    const preset = model.presets.find((p) => p.name === parsed.preset);
    if (!preset)
      throw new UsageError(
        `unknown preset '${parsed.preset}' for ${model.id}: use one of ${model.presets.map((p) => p.name).join(', ')}`,
      );
    params = applyPreset(model.params, preset);
  }
  for (const [name, raw] of parsed.sets) {
    const spec = findSpec(model.params, name);
    if (!spec)
      throw new UsageError(
        `unknown parameter '${name}' for ${model.id}: parameters are ${model.params.map((p) => p.name).join(', ')}`,
      );
    params[name] = parseParam(spec, raw);
  }
  const conflict = model.checkParams?.(params);
  if (conflict) throw new UsageError(conflict);
  return { model, params };
}

/** The solver from the solver flags (--method, --rtol, ...) over the model's defaults; refused for field models. */
function solverFor(model: Model, options: Map<string, string>): SolverSettings | null {
  if (model.kind === 'ode') {
    const fallback = model.solverDefaults;
    const settings = solverSpecs.map((spec) => [
      spec.name,
      solverOption(options, spec.name, fallback[spec.name as keyof SolverSettings]),
    ]);
    return Object.fromEntries(settings) as SolverSettings;
  }
  const given = SOLVER_OPTIONS.find((flag) => options.has(flag));
  if (given)
    throw new UsageError(
      `${given} does not apply to ${model.id}: it has its own stepper, set its numerics with --set (parameters: ${model.params.map((p) => p.name).join(', ')})`,
    );
  return null;
}

function formatOf(options: Map<string, string>): 'json' | 'csv' {
  const format = options.get('--format') ?? 'json';
  if (format !== 'json' && format !== 'csv')
    throw new UsageError(`--format=${format} is not allowed: --format must be json or csv`);
  return format;
}

function output(
  format: 'json' | 'csv',
  result: { columns: readonly string[]; rows: readonly (readonly number[])[] },
  stderr: string,
  code: number,
): CommandResult {
  if (format === 'csv') {
    const lines = [result.columns.join(','), ...result.rows.map((row) => row.join(','))];
    return { stdout: `${lines.join('\n')}\n`, stderr, code };
  }
  return { stdout: `${JSON.stringify(result)}\n`, stderr, code };
}

function run(args: readonly string[]): CommandResult {
  const parsed = parseArguments('run', args, VALUE_OPTIONS, FLAG_OPTIONS);
  const { model, params } = modelAndParams(parsed);
  const defaults = model.defaults;
  const tEnd = positiveNumber(parsed.options, '--t-end', defaults.tEnd, true);
  const every = positiveNumber(parsed.options, '--every', defaults.every);
  const solver = solverFor(model, parsed.options);
  const format = formatOf(parsed.options);
  if (tEnd / every > MAX_ROWS)
    throw new UsageError(
      `--t-end=${tEnd} with --every=${every} gives more than ${MAX_ROWS} rows: raise --every or lower --t-end`,
    );

  const extras = new Set(FLAG_OPTIONS.filter((flag) => parsed.options.has(flag)).map((flag) => flag.slice(2)));
  const fullState = extras.delete('state');
  const width =
    1 +
    (fullState || !model.compactColumns ? (model.stateNamesFor?.(params) ?? model.stateNames).length : 0) +
    model.observableNames.length;
  if ((tEnd / every) * width > MAX_CELLS)
    throw new UsageError(
      `--t-end=${tEnd} with --every=${every} and ${width} columns gives more than ${MAX_CELLS} values: raise --every, lower --t-end or drop --state`,
    );
  const warnings = model.warnings?.(params, solver) ?? [];
  const result = {
    ...runModel(model, params, { tEnd, every, solver, extras, fullState }),
    ...(warnings.length > 0 ? { warnings } : {}),
  };
  // A failure the parameters were warned about says why, on the same one line.
  const reason = result.status === 'failed' && warnings.length > 0 ? ` (${warnings[0]})` : '';
  const note = result.message
    ? `simlab: ${result.status === 'failed' ? 'error' : 'note'}: ${result.message}${reason}`
    : '';
  return output(format, result, note, result.status === 'failed' ? 1 : 0);
}

const SWEEP_OPTIONS = [
  '--preset',
  '--t-end',
  '--every',
  ...SOLVER_OPTIONS,
  '--format',
  '--vary',
  '--observable',
  '--from',
  '--workers',
];
/** More runs than this in one sweep is a typo more often than a wish. */
const MAX_SWEEP_VALUES = 1000;

async function sweep(args: readonly string[], spawn: () => SweepPort, defaultWorkers: number): Promise<CommandResult> {
  const parsed = parseArguments('sweep', args, SWEEP_OPTIONS, []);
  const { model, params } = modelAndParams(parsed);
  const vary = parsed.options.get('--vary');
  if (vary === undefined) throw new UsageError('sweep needs --vary name=from:to:count (e.g. --vary K=0:3:20)');
  const match = /^([^=]+)=([^:]+):([^:]+):([^:]+)$/.exec(vary);
  if (!match) throw new UsageError(`--vary=${vary} is not allowed: --vary takes name=from:to:count`);
  const [, name, rawFrom, rawTo, rawCount] = match as unknown as [string, string, string, string, string];
  const spec = findSpec(model.params, name);
  if (!spec)
    throw new UsageError(
      `unknown parameter '${name}' for ${model.id}: parameters are ${model.params.map((p) => p.name).join(', ')}`,
    );
  if (spec.kind !== 'number' && spec.kind !== 'integer')
    throw new UsageError(`--vary ${name}: only numeric parameters can be swept, and ${name} is a ${spec.kind}`);
  const from = parseParam(spec, rawFrom) as number;
  const to = parseParam(spec, rawTo) as number;
  const count = parseParam(
    { name: '--vary count', label: 'count', unit: '', kind: 'integer', min: 2, max: MAX_SWEEP_VALUES, default: 20 },
    rawCount,
  ) as number;
  const values = Array.from({ length: count }, (_, i) => {
    const value = from + ((to - from) * i) / (count - 1);
    return spec.kind === 'integer' ? Math.round(value) : value;
  });
  for (const value of values) {
    const conflict = model.checkParams?.({ ...params, [name]: value });
    if (conflict) throw new UsageError(`--vary ${name}=${value}: ${conflict}`);
  }
  const observable = parsed.options.get('--observable') ?? model.observableNames[0]!;
  if (!model.observableNames.includes(observable))
    throw new UsageError(
      `--observable=${observable} is not allowed: ${model.id}'s observables are ${model.observableNames.join(', ')}`,
    );
  const tEnd = positiveNumber(parsed.options, '--t-end', model.defaults.tEnd);
  const averageFrom = positiveNumber(parsed.options, '--from', tEnd / 2, true);
  if (averageFrom >= tEnd)
    throw new UsageError(`--from=${averageFrom} is not allowed: the average needs --from below --t-end (${tEnd})`);
  const every = positiveNumber(parsed.options, '--every', model.defaults.every);
  const workers = parsed.options.has('--workers')
    ? (parseParam(
        { name: '--workers', label: 'workers', unit: '', kind: 'integer', min: 1, max: 256, default: 1 },
        parsed.options.get('--workers')!,
      ) as number)
    : defaultWorkers;
  const solver = solverFor(model, parsed.options);
  const format = formatOf(parsed.options);

  const jobs: SweepJob[] = values.map((value) => ({
    modelId: model.id,
    params: { ...params, [name]: value },
    solver,
    tEnd,
    from: averageFrom,
    every,
    observable,
  }));
  const outcomes = await new SweepPool(Math.min(workers, jobs.length), spawn).run(jobs);
  const failed = outcomes
    .map((outcome, i) => (outcome.message ? `${name}=${values[i]}: ${outcome.message}` : null))
    .filter((text) => text !== null);
  const result = {
    model: model.id,
    params,
    ...(solver ? { solver } : {}),
    vary: { name, values },
    observable,
    average: { from: averageFrom, to: tEnd },
    workers: Math.min(workers, jobs.length),
    columns: [name, `${observable}_mean`, `${observable}_spread`],
    rows: outcomes.map((outcome, i) => [values[i]!, outcome.mean, outcome.spread]),
    analysis: model.analysis?.(params) ?? {},
  };
  return output(
    format,
    result,
    failed.length > 0
      ? `simlab: error: ${failed.length} run${failed.length > 1 ? 's' : ''} failed, first ${failed[0]}`
      : '',
    failed.length > 0 ? 1 : 0,
  );
}
