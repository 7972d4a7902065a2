import { observableNamesOf, stateNamesOf } from '../core/model';
import type { Model, ParamValue, ParamValues, SolverSettings } from '../core/model';
import { solverSpecs } from '../core/solverSettings';
import {
  ParamError,
  assignParams,
  decimalCommaAsPoint,
  findSpec,
  modelDefaults,
  notationHint,
  parseNumber,
  parseParam,
  presetParams,
  shortValue,
  specsFor,
} from '../core/params';
import { type RunBudget, TooLongError, runModel } from '../engine/run';
import { type OutputFormat, type OutputTable, formatOutput, runWarnings, withWarnings } from '../engine/runOutput';
import {
  SWEEP_STATS,
  type SweepJob,
  type SweepOutcome,
  type SweepStat,
  isSweepStat,
  runSweepJob,
  samplesInWindow,
  sweepQuantities,
  sweepValues,
} from '../engine/sweep';
import { samplesTo, samplingText } from '../engine/sampling';
import { type SweepPort, SweepPool } from '../engine/sweepPool';
import { findModel, models } from '../models/registry';
import { type MethodEntry, methodTable } from '../solvers/methods';
import { ProgressLine, type ProgressSink, formatDuration } from './progress';
import { LANGUAGES, type Language, generateScript } from '../scripts';
import { runCommandLine } from '../scripts/command';

export interface CommandResult {
  stdout: string;
  stderr: string;
  code: number;
}

/** What a command sees of its surroundings, so a test can stand in for the terminal and the clock. */
export interface CommandIo {
  /** Where a long run draws its progress line: given only when stderr is a terminal. */
  readonly progress?: ProgressSink;
  /** The wall clock (ms) for the time limit and the progress; performance.now by default. */
  readonly now?: () => number;
  /**
   * The clock (ms) a run's pace is measured by, to refuse what would outlast the limit: the
   * process's CPU time by default, which a busy machine does not stretch as it does wall time.
   */
  readonly work?: () => number;
}

function cpuMilliseconds(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/** Exit codes besides 0, 1 (failed) and 2 (refused): a run its time limit stopped, with its rows so far. */
export const EXIT_TIME_LIMIT = 3;

/** A usage error: reported as one line on stderr, exit code 2. */
class UsageError extends Error {}

/** The solver flags, one per solver setting: `--method a|b|c`, then `--name NAME` for the numeric ones. */
const SOLVER_USAGE = solverSpecs
  .map((spec) => `[--${spec.name} ${spec.choices ? spec.choices.join('|') : spec.name.toUpperCase()}]`)
  .join(' ');

const USAGE = `usage: simlab list
       simlab run <model> [--set name=value]... [--preset NAME] [--t-end T] [--every DT] [--per-decade N]
                  ${SOLVER_USAGE} [--format json|csv] [--field] [--state] [--max-seconds S] [--quiet]
       simlab sweep <model> --vary name=from:to:count [--observable NAME] [--stat ${SWEEP_STATS.join('|')}] [--from T0] [--workers N]
                  [--set name=value]... [--preset NAME] [--t-end T] [--every DT] [solver options] [--format json|csv]
                  [--max-seconds S] [--quiet]
       simlab script <model> --lang ${LANGUAGES.join('|')} [--set name=value]... [--preset NAME] [--t-end T] [--every DT]
                  ${SOLVER_USAGE}

run prints the columns t, the state, the observables and, for an ODE model, h_step: the size (s) of
the solver step that covers each row's time; a table model (finite-difference) prints its variable (h) and
its columns instead, with no --t-end or --every. --per-decade N samples log-spaced instead, N a decade
from --every on (a run over decades: Robertson's network to 1e11 s). sweep takes the statistic (default mean) of the observable
over the samples from --from (default half of --t-end) to --t-end. script prints a Python (scipy's solve_ivp)
or MATLAB/Octave (ode45) script that reproduces the run and prints its CSV.`;

/** The most rows one run may print; beyond it the output is a mistake more often than a wish. */
const MAX_ROWS = 5_000_000;
/** The most values (rows × columns) one run may print: every phase of 100,000 oscillators adds up fast. */
const MAX_CELLS = 50_000_000;
/** The default limit on a command's wall time (s); --max-seconds sets another. */
const DEFAULT_MAX_SECONDS = 60;
/** How long a run goes before its pace is extrapolated to its end (ms). */
const PROBE_MS = 400;

export function runCommand(argv: readonly string[], io: CommandIo = {}): CommandResult {
  try {
    const [command, ...rest] = argv;
    if (command === 'list') {
      if (rest.length > 0) throw new UsageError(`list takes no arguments, got '${shortValue(rest[0]!)}'`);
      return ok(`${JSON.stringify(models.map(describeModel), null, 2)}\n`);
    }
    if (command === 'run') return run(rest, io);
    if (command === 'script') return script(rest);
    if (command === undefined || command === '--help' || command === '-h' || command === 'help')
      return ok(`${USAGE}\n`);
    throw new UsageError(`unknown command '${shortValue(command)}': use list, run, sweep or script`);
  } catch (error) {
    return failure(error);
  }
}

/**
 * `simlab sweep`: one run per value of a parameter, each reduced to a statistic of an observable
 * (the long-time average by default), spread over a pool of workers (`spawn` makes one: a worker
 * thread, or in tests an in-process stand-in).
 */
export async function runSweepCommand(
  args: readonly string[],
  spawn: () => SweepPort,
  defaultWorkers: number,
  io: CommandIo = {},
): Promise<CommandResult> {
  try {
    return await sweep(args, spawn, defaultWorkers, io);
  } catch (error) {
    return failure(error);
  }
}

function failure(error: unknown): CommandResult {
  if (error instanceof UsageError || error instanceof ParamError || error instanceof TooLongError)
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
    params: specsFor(model, modelDefaults(model)).map((spec) => ({
      name: spec.name,
      label: spec.label,
      unit: spec.unit,
      kind: spec.kind,
      ...(spec.min !== undefined ? { min: spec.min } : {}),
      ...(spec.max !== undefined ? { max: spec.max } : {}),
      ...(spec.choices ? { choices: spec.choices } : {}),
      default: spec.default,
    })),
    state: stateNamesOf(model, modelDefaults(model)),
    ...(model.compactColumns ? { compactColumns: 'the state is left out of the columns unless --state is given' } : {}),
    observables: observableNamesOf(model, modelDefaults(model)),
    events: model.eventNames,
    presets: model.presets.map((preset) => ({ name: preset.name, label: preset.label, values: preset.values })),
    ...(model.kind === 'table'
      ? { variable: model.variable }
      : { defaults: { ...model.defaults, ...(model.kind === 'ode' ? { solver: model.solverDefaults } : {}) } }),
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
/** Options of both run and sweep: the wall-time limit, and silence on the terminal. */
const LIMIT_OPTIONS = ['--max-seconds'];
const VALUE_OPTIONS = [
  '--preset',
  '--t-end',
  '--every',
  '--per-decade',
  ...SOLVER_OPTIONS,
  '--format',
  ...LIMIT_OPTIONS,
];
/** Options that switch on an extra output: the heat plate's final field, every phase of the Kuramoto ring, the particles. */
const FLAG_OPTIONS = ['--field', '--state', '--quiet'];

function parseArguments(
  command: string,
  args: readonly string[],
  valueOptions: readonly string[],
  flagOptions: readonly string[],
): RunArguments {
  const [modelId, ...rest] = args;
  if (modelId === undefined || modelId.startsWith('-'))
    throw new UsageError(`${command} needs a model id: see simlab list`);
  const sets: [string, string][] = [];
  const options = new Map<string, string>();
  for (let i = 0; i < rest.length; i++) {
    const arg = rest[i]!;
    if (!arg.startsWith('--'))
      throw new UsageError(
        `unexpected word '${shortValue(arg)}': ${command} takes one model id, then options (see simlab --help)`,
      );
    const [flag, inline] = arg.includes('=')
      ? [arg.slice(0, arg.indexOf('=')), arg.slice(arg.indexOf('=') + 1)]
      : [arg, undefined];
    if (flagOptions.includes(flag)) {
      if (inline !== undefined) throw new UsageError(`${flag} takes no value, got '${shortValue(arg)}'`);
      if (options.has(flag)) throw new UsageError(`${flag} is given twice: give it once`);
      options.set(flag, 'true');
      continue;
    }
    if (flag !== '--set' && !valueOptions.includes(flag))
      throw new UsageError(`unknown option '${shortValue(arg)}' for ${command}`);
    // A flag never takes the next flag as its value: `--t-end --format csv` lacks the end time.
    const next = rest[i + 1];
    const value = inline ?? (next !== undefined && !next.startsWith('--') ? rest[++i] : undefined);
    if (value === undefined) throw new UsageError(`${flag} needs a value`);
    if (flag === '--set') {
      const eq = value.indexOf('=');
      if (eq <= 0) throw new UsageError(`--set takes name=value, got '${shortValue(value)}'`);
      const name = value.slice(0, eq);
      const earlier = sets.find(([given]) => given === name);
      if (earlier) throw new UsageError(twice(`--set ${name}`, earlier[1], value.slice(eq + 1)));
      sets.push([name, value.slice(eq + 1)]);
    } else {
      const earlier = options.get(flag);
      if (earlier !== undefined) throw new UsageError(twice(flag, earlier, value));
      options.set(flag, value);
    }
  }
  const preset = options.get('--preset');
  return { modelId, sets, options, ...(preset !== undefined ? { preset } : {}) };
}

function twice(what: string, first: string, second: string): string {
  return `${shortValue(what)} is given twice ('${shortValue(first)}' and '${shortValue(second)}'): give it once`;
}

function positiveNumber(options: Map<string, string>, flag: string, fallback: number, allowZero = false): number {
  const raw = options.get(flag);
  if (raw === undefined) return fallback;
  const value = parseNumber(raw);
  if (!Number.isFinite(value) || value < 0 || (!allowZero && value === 0))
    throw new UsageError(
      `${flag}=${shortValue(raw)} is not allowed: ${flag} must be a finite number ${allowZero ? '≥ 0' : '> 0'}${decimalCommaAsPoint(raw) === null ? ', in decimal or scientific notation' : notationHint(raw)}`,
    );
  return value;
}

/** The most samples a decade of a log-spaced run (--per-decade). */
const MOST_PER_DECADE = 1000;

/** --per-decade N: log-spaced samples, N a decade (1 to MOST_PER_DECADE); 0 when not given: linear. */
function perDecadeOf(options: Map<string, string>): number {
  const raw = options.get('--per-decade');
  if (raw === undefined) return 0;
  return parseParam(
    {
      name: '--per-decade',
      label: 'samples a decade',
      unit: '',
      kind: 'integer',
      min: 1,
      max: MOST_PER_DECADE,
      default: 40,
    },
    raw,
  ) as number;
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
    throw new UsageError(
      `unknown model '${shortValue(parsed.modelId)}': known models are ${models.map((m) => m.id).join(', ')}`,
    );
  let params: ParamValues = modelDefaults(model);
  if (parsed.preset !== undefined) {
    const preset = model.presets.find((p) => p.name === parsed.preset);
    if (!preset)
      throw new UsageError(
        `unknown preset '${shortValue(parsed.preset)}' for ${model.id}: use one of ${model.presets.map((p) => p.name).join(', ')}`,
      );
    params = presetParams(model, preset);
  }
  const assigned = assignParams(model, params, parsed.sets);
  const [problem] = assigned.problems;
  if (problem?.kind === 'refused') throw problem.error;
  if (problem)
    throw new UsageError(
      `unknown parameter '${shortValue(problem.name)}' for ${model.id}: parameters are ${problem.known.join(', ')}`,
    );
  params = assigned.params;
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

function formatOf(options: Map<string, string>): OutputFormat {
  const format = options.get('--format') ?? 'json';
  if (format !== 'json' && format !== 'csv')
    throw new UsageError(`--format=${shortValue(format)} is not allowed: --format must be json or csv`);
  return format;
}

function output(format: OutputFormat, result: OutputTable, stderr: string, code: number): CommandResult {
  return { stdout: formatOutput(format, result), stderr, code };
}

/** A number in a message: a few digits, in exponent form when large or small. */
function short(value: number): string {
  const size = Math.abs(value);
  if (size !== 0 && (size >= 1e6 || size < 1e-3))
    return value
      .toExponential(2)
      .replace(/\.?0+e/, 'e')
      .replace('e+', 'e');
  return String(Number(value.toPrecision(4)));
}

/** The time limit from --max-seconds (or the default), in ms. */
function limitOf(options: Map<string, string>): { seconds: number; ms: number } {
  const seconds = positiveNumber(options, '--max-seconds', DEFAULT_MAX_SECONDS);
  return { seconds, ms: seconds * 1000 };
}

/** The settings that make each step cost what it does, for a message: the ones given, the numerics, the solver flags. */
function costSettings(model: Model, parsed: RunArguments, exclude = ''): string {
  const given = parsed.sets.filter(([name]) => name !== exclude).map(([name, value]) => `${name}=${shortValue(value)}`);
  const numerics = model.params
    .filter((spec) => spec.group === 'numerics' && !parsed.sets.some(([name]) => name === spec.name))
    .map((spec) => spec.name);
  const settings = [...given, ...numerics, ...(model.kind === 'ode' ? SOLVER_OPTIONS : [])];
  return settings.length > 0 ? `, make each step cheaper (${settings.join(', ')})` : '';
}

/** The message of a run refused for its estimated wall time: what it reached, what it would take, what to change. */
function tooLongMessage(
  what: string,
  error: TooLongError,
  tEnd: number,
  limit: { seconds: number },
  model: Model,
  parsed: RunArguments,
  extraAdvice = '',
): string {
  if (error.steps === 0) {
    // Not one step ended within the limit (the step gave up at it): there is no pace to extrapolate.
    const cheaper = costSettings(model, parsed);
    return (
      `${what} did not finish its first step within the limit of ${limit.seconds} s ` +
      `(${short(error.elapsedMs / 1000)} s of CPU time). To run it${cheaper}${cheaper ? ' or' : ','} raise --max-seconds`
    );
  }
  const estimate = error.estimateMs / 1000;
  const fits = error.reached > 0 ? (tEnd * limit.seconds) / estimate : 0;
  const outputBound = error.samples > error.steps;
  const advice = [
    `lower --t-end${fits > 0 ? ` (about ${short(fits)} s fits)` : ''}`,
    ...(outputBound ? [`raise --every (${error.samples} samples in ${error.steps} steps)`] : []),
  ].join(', ');
  return (
    `${what} would take about ${formatDuration(estimate)}, over the limit of ${limit.seconds} s: ` +
    `its first ${short(error.elapsedMs / 1000)} s of CPU time reached t = ${short(error.reached)} of ${short(tEnd)} s. ` +
    `To run it, ${advice}${extraAdvice}${costSettings(model, parsed)} or raise --max-seconds`
  );
}

/** A table model's rows run over its variable, not time: the flags that set a run's times are refused by name. */
function refuseTimeFlags(model: Model, options: Map<string, string>, flags: readonly string[]): void {
  if (model.kind !== 'table') return;
  const given = flags.find((flag) => options.has(flag));
  if (given)
    throw new UsageError(
      `${given} does not apply to ${model.id}: it is a table over ${model.variable}, not a run in time (parameters: ${model.params.map((p) => p.name).join(', ')})`,
    );
}

function run(args: readonly string[], io: CommandIo): CommandResult {
  const parsed = parseArguments('run', args, VALUE_OPTIONS, FLAG_OPTIONS);
  const { model, params } = modelAndParams(parsed);
  refuseTimeFlags(model, parsed.options, ['--t-end', '--every', '--per-decade']);
  const defaults = model.defaults;
  const tEnd = positiveNumber(parsed.options, '--t-end', defaults.tEnd, true);
  const every = positiveNumber(parsed.options, '--every', defaults.every);
  const perDecade = perDecadeOf(parsed.options);
  const solver = solverFor(model, parsed.options);
  const format = formatOf(parsed.options);
  const limit = limitOf(parsed.options);
  const rows = model.kind === 'table' ? 0 : samplesTo(tEnd, { every, perDecade });
  if (rows > MAX_ROWS)
    throw new UsageError(
      `--t-end=${tEnd} with ${samplingText({ every, perDecade })} gives more than ${MAX_ROWS} rows: raise --every${perDecade ? ', lower --per-decade' : ''} or lower --t-end`,
    );
  checkExtras(model, parsed.options);

  const extras = new Set(
    FLAG_OPTIONS.filter((flag) => flag !== '--quiet' && parsed.options.has(flag)).map((flag) => flag.slice(2)),
  );
  // --state puts the whole state in every row of an ODE run; a field model adds its state at the end.
  const fullState = model.kind !== 'field' && extras.delete('state');
  const width =
    1 +
    (fullState || !model.compactColumns ? stateNamesOf(model, params).length : 0) +
    observableNamesOf(model, params).length +
    (model.kind === 'ode' ? 1 : 0); // an ODE run's step size, h_step
  if (rows * width > MAX_CELLS)
    throw new UsageError(
      `--t-end=${tEnd} with --every=${every} and ${width} columns gives more than ${MAX_CELLS} values: raise --every, lower --t-end or drop --state`,
    );
  const warnings = runWarnings(model, params, solver);
  const now = io.now ?? (() => performance.now());
  const line = new ProgressLine(parsed.options.has('--quiet') ? undefined : io.progress, now);
  const budget: RunBudget = {
    now,
    endsAt: now() + limit.ms,
    probe: { afterMs: Math.min(PROBE_MS, limit.ms / 2), limitMs: limit.ms, clock: io.work ?? cpuMilliseconds },
    stopMessage: (t) =>
      `the time limit of ${limit.seconds} s (--max-seconds) stopped the run at t = ${short(t)} s, before --t-end = ${short(tEnd)} s: the rows so far are kept`,
    progress: (t, elapsedMs) => {
      const rate = t / (elapsedMs / 1000);
      const left = rate > 0 ? (tEnd - t) / rate : Number.POSITIVE_INFINITY;
      line.update(
        t / tEnd,
        `t = ${short(t)} of ${short(tEnd)} s, ${short(rate)} simulated s/s, ${formatDuration(left)} left`,
      );
    },
  };
  let ran;
  try {
    ran = runModel(model, params, { tEnd, every, perDecade, solver, extras, fullState, budget });
  } catch (error) {
    if (error instanceof TooLongError)
      throw new UsageError(
        tooLongMessage(`run ${model.id} to --t-end=${short(tEnd)}`, error, tEnd, limit, model, parsed),
      );
    throw error;
  } finally {
    line.clear();
  }
  const result = withWarnings(ran, warnings);
  // A failure the parameters were warned about says why, on the same one line.
  const reason = result.status === 'failed' && warnings.length > 0 ? ` (${warnings[0]})` : '';
  const note = result.message
    ? `simlab: ${result.status === 'failed' ? 'error' : 'note'}: ${result.message}${reason}`
    : '';
  const outOfTime = result.status === 'halted' && (result.rows.at(-1)?.[0] ?? 0) < tEnd && budget.now() > budget.endsAt;
  return output(format, result, note, result.status === 'failed' ? 1 : outOfTime ? EXIT_TIME_LIMIT : 0);
}

const SCRIPT_OPTIONS = ['--lang', '--preset', '--t-end', '--every', ...SOLVER_OPTIONS];

/** `simlab script`: the run's equations as a script in one of the course's languages. */
function script(args: readonly string[]): CommandResult {
  const parsed = parseArguments('script', args, SCRIPT_OPTIONS, []);
  const { model, params } = modelAndParams(parsed);
  const language = parsed.options.get('--lang');
  if (language === undefined) throw new UsageError(`script needs --lang ${LANGUAGES.join('|')}`);
  if (!(LANGUAGES as readonly string[]).includes(language))
    throw new UsageError(`--lang=${shortValue(language)} is not allowed: --lang must be ${LANGUAGES.join(' or ')}`);
  if (model.kind !== 'ode' || !model.script)
    throw new UsageError(
      `${model.id} has no script: it advances with its own stepper, not an ODE solver (scripts exist for ${models
        .filter((m) => m.kind === 'ode' && m.script)
        .map((m) => m.id)
        .join(', ')})`,
    );
  const tEnd = positiveNumber(parsed.options, '--t-end', model.defaults.tEnd, true);
  const every = positiveNumber(parsed.options, '--every', model.defaults.every);
  const solver = solverFor(model, parsed.options)!;
  const command = runCommandLine(model, params, solver, tEnd, every);
  return ok(generateScript({ model, params, solver, tEnd, every, command }, language as Language));
}

/** A field model's extra outputs (see FieldModel.extraOutputs). */
const extraOutputsOf = (model: Model) => (model.kind === 'field' ? (model.extraOutputs ?? []) : []);

/** --field and --state ask for what only some models have; elsewhere they are refused, not ignored. */
function checkExtras(model: Model, options: Map<string, string>): void {
  if (options.has('--field') && !extraOutputsOf(model).includes('field'))
    throw new UsageError(
      `--field does not apply to ${model.id}: only a model with a field prints it (${models
        .filter((m) => extraOutputsOf(m).includes('field'))
        .map((m) => m.id)
        .join(', ')})`,
    );
  if (options.has('--state') && !model.compactColumns && !extraOutputsOf(model).includes('state'))
    throw new UsageError(`--state does not apply to ${model.id}: its rows hold the whole state already`);
}

const SWEEP_OPTIONS = [
  '--preset',
  '--t-end',
  '--every',
  ...SOLVER_OPTIONS,
  '--format',
  '--vary',
  '--observable',
  '--stat',
  '--from',
  '--workers',
  ...LIMIT_OPTIONS,
];
/** Each statistic's name in a message about its window. */
const STAT_WORDS: Readonly<Record<SweepStat, string>> = {
  mean: 'average',
  rms: 'rms',
  max: 'maximum',
  min: 'minimum',
};

function statOf(options: Map<string, string>): SweepStat {
  const stat = options.get('--stat') ?? 'mean';
  if (!isSweepStat(stat))
    throw new UsageError(`--stat=${shortValue(stat)} is not allowed: --stat must be one of ${SWEEP_STATS.join(', ')}`);
  return stat;
}

/** More runs than this in one sweep is a typo more often than a wish. */
const MAX_SWEEP_VALUES = 1000;

async function sweep(
  args: readonly string[],
  spawn: () => SweepPort,
  defaultWorkers: number,
  io: CommandIo,
): Promise<CommandResult> {
  const parsed = parseArguments('sweep', args, SWEEP_OPTIONS, ['--quiet']);
  const { model, params } = modelAndParams(parsed);
  if (model.kind === 'table')
    throw new UsageError(
      `sweep does not apply to ${model.id}: a sweep takes a statistic of a run over time, and ${model.id} is a table over ${model.variable}; run it once for each value with simlab run`,
    );
  const vary = parsed.options.get('--vary');
  if (vary === undefined) throw new UsageError('sweep needs --vary name=from:to:count (e.g. --vary K=0:3:20)');
  const match = /^([^=]+)=([^:]+):([^:]+):([^:]+)$/.exec(vary);
  if (!match) throw new UsageError(`--vary=${shortValue(vary)} is not allowed: --vary takes name=from:to:count`);
  const [, name, rawFrom, rawTo, rawCount] = match as unknown as [string, string, string, string, string];
  const specs = specsFor(model, params);
  const spec = findSpec(specs, name);
  if (!spec)
    throw new UsageError(
      `unknown parameter '${shortValue(name)}' for ${model.id}: parameters are ${specs.map((p) => p.name).join(', ')}`,
    );
  if (spec.kind !== 'number' && spec.kind !== 'integer')
    throw new UsageError(`--vary ${name}: only numeric parameters can be swept, and ${name} is a ${spec.kind}`);
  if (parsed.sets.some(([set]) => set === name))
    throw new UsageError(`--vary ${name} and --set ${name} both give ${name}: give it once`);
  const from = parseParam(spec, rawFrom) as number;
  const to = parseParam(spec, rawTo) as number;
  const count = parseParam(
    { name: '--vary count', label: 'count', unit: '', kind: 'integer', min: 2, max: MAX_SWEEP_VALUES, default: 20 },
    rawCount,
  ) as number;
  const values = sweepValues(spec.kind, from, to, count);
  const distinct = new Set(values).size;
  if (distinct < count)
    throw new UsageError(
      `--vary ${shortValue(vary)} gives ${count} runs but only ${distinct} distinct values of the whole number ${name}: use a count of at most ${Math.abs(to - from) + 1}`,
    );
  for (const value of values) {
    const conflict = model.checkParams?.({ ...params, [name]: value });
    if (conflict) throw new UsageError(`--vary ${name}=${value}: ${conflict}`);
  }
  const observable = parsed.options.get('--observable') ?? model.observableNames[0]!;
  const quantities = sweepQuantities(model);
  if (!quantities.includes(observable))
    throw new UsageError(
      `--observable=${shortValue(observable)} is not allowed: ${model.id}'s observables are ${quantities.join(', ')}`,
    );
  const stat = statOf(parsed.options);
  const tEnd = positiveNumber(parsed.options, '--t-end', model.defaults.tEnd);
  const averageFrom = positiveNumber(parsed.options, '--from', tEnd / 2, true);
  if (averageFrom >= tEnd)
    throw new UsageError(
      `--from=${averageFrom} is not allowed: the ${STAT_WORDS[stat]} needs --from below --t-end (${tEnd})`,
    );
  const every = positiveNumber(parsed.options, '--every', model.defaults.every);
  if (tEnd / every > MAX_ROWS)
    throw new UsageError(
      `--t-end=${tEnd} with --every=${every} gives more than ${MAX_ROWS} samples a run: raise --every or lower --t-end`,
    );
  const samples = samplesInWindow(averageFrom, tEnd, every);
  if (samples < 2)
    throw new UsageError(
      `the ${STAT_WORDS[stat]} from --from=${averageFrom} to --t-end=${tEnd} with --every=${every} holds ${samples} sample${samples === 1 ? '' : 's'}: it needs at least 2; lower --every (to at most ${short((tEnd - averageFrom) / 2)}) or lower --from`,
    );
  const workers = parsed.options.has('--workers')
    ? (parseParam(
        { name: '--workers', label: 'workers', unit: '', kind: 'integer', min: 1, max: 256, default: 1 },
        parsed.options.get('--workers')!,
      ) as number)
    : defaultWorkers;
  const solver = solverFor(model, parsed.options);
  const format = formatOf(parsed.options);
  const limit = limitOf(parsed.options);
  const poolSize = Math.min(workers, values.length);

  const jobs: SweepJob[] = values.map((value) => ({
    modelId: model.id,
    params: { ...params, [name]: value },
    solver,
    tEnd,
    from: averageFrom,
    every,
    observable,
  }));
  const now = io.now ?? (() => performance.now());
  const started = now();
  const deadline = Date.now() + limit.ms;
  refuseLongSweep(model, parsed, jobs, poolSize, limit, now, io.work ?? cpuMilliseconds);
  const line = new ProgressLine(parsed.options.has('--quiet') ? undefined : io.progress, now);
  let done = 0;
  // Redrawn on a timer too, since one run may take longer than the line may stand still.
  const draw = () => {
    const elapsed = (now() - started) / 1000;
    const left = done > 0 ? `, ${formatDuration(((jobs.length - done) * elapsed) / done)} left` : '';
    line.update(done / jobs.length, `${done} of ${jobs.length} runs, ${formatDuration(elapsed)} so far${left}`);
  };
  const timer = io.progress ? setInterval(draw, 250) : undefined;
  let outcomes: SweepOutcome[];
  try {
    outcomes = await new SweepPool(poolSize, spawn).run(
      jobs.map((job) => ({ ...job, deadline })),
      (progress) => {
        done = progress.done;
        draw();
      },
    );
  } finally {
    clearInterval(timer);
    line.clear();
  }
  const result = {
    model: model.id,
    params,
    ...(solver ? { solver } : {}),
    vary: { name, values },
    observable,
    stat,
    average: { from: averageFrom, to: tEnd, samples },
    workers: poolSize,
    columns: [name, `${observable}_${stat}`, `${observable}_spread`, 'status', 'message'],
    rows: outcomes.map((outcome, i) => [values[i]!, outcome[stat], outcome.spread, outcome.status, outcome.message]),
    analysis: model.analysis?.(params) ?? {},
  };
  const { stderr, code } = sweepVerdict(name, values, outcomes, stat, `${observable}_${stat}`, Date.now() > deadline);
  return output(format, result, stderr, code);
}

/**
 * Runs the sweep's first and last job (the ends of the range, where the cost differs most) for a
 * moment each, and refuses the sweep when either one's pace says the sweep would outlast its limit.
 */
function refuseLongSweep(
  model: Model,
  parsed: RunArguments,
  jobs: readonly SweepJob[],
  poolSize: number,
  limit: { seconds: number; ms: number },
  now: () => number,
  clock: () => number,
): void {
  const ends = jobs.length > 1 ? [jobs[0]!, jobs.at(-1)!] : [jobs[0]!];
  const probeMs = Math.min(PROBE_MS, limit.ms / 4);
  /** The share of the limit one run may take, the runs spread over the pool. */
  const share = (limit.ms * poolSize) / jobs.length;
  for (const job of ends) {
    const started = now();
    try {
      runSweepJob(model, job, {
        now,
        endsAt: started + probeMs,
        probe: { afterMs: probeMs, limitMs: share, clock },
        stopMessage: () => '',
      });
    } catch (error) {
      if (!(error instanceof TooLongError)) throw error;
      const total = (error.estimateMs * jobs.length) / poolSize;
      throw new UsageError(
        tooLongMessage(
          `sweep ${model.id} of ${jobs.length} runs to --t-end=${short(job.tEnd)} on ${poolSize} worker${poolSize > 1 ? 's' : ''}`,
          new TooLongError(total, error.reached, error.elapsedMs, error.samples, error.steps),
          job.tEnd,
          limit,
          model,
          parsed,
          `, fewer values in --vary ${shortValue(parsed.options.get('--vary')!)}, more --workers`,
        ),
      );
    }
  }
}

/** The sweep's stderr line and exit code: failures first, then runs without a value, then halts. */
function sweepVerdict(
  name: string,
  values: readonly number[],
  outcomes: readonly SweepOutcome[],
  stat: SweepStat,
  column: string,
  outOfTime: boolean,
): { stderr: string; code: number } {
  const first = (status: SweepOutcome['status']) => {
    const indices = outcomes.flatMap((outcome, i) => (outcome.status === status ? [i] : []));
    if (indices.length === 0) return null;
    const i = indices[0]!;
    return `${indices.length} of ${outcomes.length} runs ${status}, the first ${name}=${values[i]}: ${outcomes[i]!.message}`;
  };
  const failed = first('failed');
  const halted = first('halted');
  const valued = outcomes.filter((outcome) => outcome.samples > 0 && Number.isFinite(outcome[stat])).length;
  const empty = valued === 0 ? `no run gave a value of ${column}` : null;
  const parts = [failed, empty, halted].filter((part) => part !== null);
  if (parts.length === 0) return { stderr: '', code: 0 };
  const bad = failed !== null || empty !== null;
  return {
    stderr: `simlab: ${bad ? 'error' : 'note'}: ${parts.join('; ')}`,
    code: bad ? 1 : halted !== null && outOfTime ? EXIT_TIME_LIMIT : 0,
  };
}
