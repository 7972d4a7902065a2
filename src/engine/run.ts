import type {
  EventRecord,
  Interaction,
  Model,
  ParamValues,
  SampleSink,
  SimulationRun,
  SolverSettings,
} from '../core/model';
import { createRun } from './createRun';
import { type Sampling, sampleTime, samplesTo } from './sampling';

export interface RunOptions {
  readonly tEnd: number;
  readonly every: number;
  /** Log-spaced samples, this many a decade from `every` on (see sampling.ts); 0 or none: linear. */
  readonly perDecade?: number;
  /** For ODE models (null: the model's defaults). */
  readonly solver: SolverSettings | null;
  /** Names of extra outputs asked for (e.g. 'field'). */
  readonly extras?: ReadonlySet<string>;
  /** Every state value in the columns, even for models that keep them compact. */
  readonly fullState?: boolean;
  /** A limit on wall time; none: the run goes to tEnd whatever it costs. */
  readonly budget?: RunBudget;
  /** Pointer actions (painting), each applied once the run reaches its time, in order: a page's run made again. */
  readonly interactions?: readonly { readonly t: number; readonly action: Interaction }[];
}

/** How long a run may take, in the wall time of `now`, and who hears how it goes. */
export interface RunBudget {
  /** The clock, in milliseconds. */
  readonly now: () => number;
  /** The run stops as halted when `now()` passes this. */
  readonly endsAt: number;
  /** An estimate of the whole run's cost from its start, to refuse what would outlast the limit; none: only the limit. */
  readonly probe?: RunProbe;
  /** The halted run's message, from the time it reached. */
  stopMessage(t: number): string;
  /** Called as the run goes, with the simulated time reached and the wall time spent (ms). */
  progress?(t: number, elapsedMs: number): void;
}

/**
 * After `afterMs` of `now`, the run's pace over the second half of that time (in `clock`'s
 * milliseconds: CPU time, say, which a busy machine does not stretch) is extrapolated to tEnd; a
 * run that would take more than `limitMs` of it throws a TooLongError instead of going on.
 */
export interface RunProbe {
  readonly afterMs: number;
  readonly limitMs: number;
  readonly clock: () => number;
}

/** A run whose pace at the start says it would end after its budget; it stopped at the probe. */
export class TooLongError extends Error {
  constructor(
    /** The estimated wall time of the whole run (ms; Infinity when it did not move). */
    readonly estimateMs: number,
    /** The simulated time reached in the probe, and the time it took (ms of the probe's clock). */
    readonly reached: number,
    readonly elapsedMs: number,
    /** The samples (rows) the probe took and the steps it made, to tell what costs. */
    readonly samples: number,
    readonly steps: number,
  ) {
    super(`the run would take about ${Math.round(estimateMs / 1000)} s`);
    this.name = 'TooLongError';
  }
}

/** The advance goes in about this many legs to tEnd, so the budget and the progress are looked at as it goes. */
const LEGS = 200;
/** The longest one leg runs before the budget is looked at anyway (ms of performance.now). */
const LEG_MS = 100;

/**
 * Advances `run` to tEnd within the budget: the one loop of a command-line run and a sweep job.
 * Returns whether it got there (or the model ended it); false when the budget ran out first.
 * The legs end on sample times (see sampling.ts), where the run reports what it just sampled,
 * so they change no number; only a leg that outlasts LEG_MS is cut at a step's end.
 */
export function advanceWithin(
  run: SimulationRun,
  tEnd: number,
  sampling: number | Sampling,
  sink: SampleSink,
  budget?: RunBudget,
): boolean {
  const times: Sampling = typeof sampling === 'number' ? { every: sampling, perDecade: 0 } : sampling;
  if (!budget) {
    run.advanceTo(tEnd, sink);
    return true;
  }
  const started = budget.now();
  let samples = 0;
  const counting: SampleSink = (t, state, observables) => {
    samples++;
    sink(t, state, observables);
  };
  const stride = Math.max(1, Math.ceil((samplesTo(tEnd, times) - 1) / LEGS));
  const probe = budget.probe;
  const workStarted = probe?.clock() ?? 0;
  let probed = probe === undefined;
  /** Where the probe's second half starts: the pace is taken from there on, past the start-up (JIT) work. */
  let checkpoint: { t: number; work: number } | null = null;
  for (let index = stride; run.status === 'running';) {
    const time = sampleTime(index, times);
    const target = time < tEnd ? time : tEnd;
    // A step still working when the budget runs out gives up (abortAt), so one step of minutes cannot outlast the limit.
    const legStart = performance.now();
    if (run.advanceTo(target, counting, legStart + LEG_MS, legStart + (budget.endsAt - budget.now()))) {
      if (target === tEnd) break;
      index += stride;
    }
    if (run.status !== 'running') break;
    const now = budget.now();
    const elapsed = now - started;
    if (!probed) {
      const outOfTime = now > budget.endsAt;
      const work = probe!.clock() - workStarted;
      if (checkpoint === null && !outOfTime && elapsed >= probe!.afterMs / 2) checkpoint = { t: run.t, work };
      else if (outOfTime || elapsed >= probe!.afterMs) {
        probed = true;
        // Without a checkpoint (the limit came first), the pace from the start has to do.
        const from = checkpoint ?? { t: 0, work: 0 };
        const pace = (run.t - from.t) / (work - from.work);
        const estimate = pace > 0 ? work + (tEnd - run.t) / pace : Number.POSITIVE_INFINITY;
        if (estimate > probe!.limitMs) throw new TooLongError(estimate, run.t, work, samples, run.stats.steps ?? 0);
      }
    }
    if (now > budget.endsAt) return false;
    budget.progress?.(run.t, elapsed);
  }
  return true;
}

export interface RunResult {
  readonly model: string;
  readonly params: ParamValues;
  readonly solver?: SolverSettings;
  readonly columns: readonly string[];
  readonly rows: number[][];
  readonly events: EventRecord[];
  readonly stats: Readonly<Record<string, number>>;
  readonly invariants: Record<string, { drift: number; largest: number; conserved: boolean }>;
  /**
   * completed: reached tEnd; halted: the model ended the run (an event) or its time budget ran out;
   * failed: numerics broke down.
   */
  readonly status: 'completed' | 'halted' | 'failed';
  readonly message: string | null;
  readonly analysis: Record<string, unknown>;
  readonly [extra: string]: unknown;
}

/** Runs a model headless from t = 0 to tEnd, sampling every `every` seconds (and at the end). */
export function runModel(model: Model, params: ParamValues, options: RunOptions): RunResult {
  const sampling: Sampling = { every: options.every, perDecade: options.perDecade ?? 0 };
  const run = createRun(model, params, {
    solver: options.solver,
    every: options.every,
    perDecade: sampling.perDecade,
    tEnd: options.tEnd,
    fullState: options.fullState === true,
  });
  const rows: number[][] = [];
  let lastSample = Number.NEGATIVE_INFINITY;
  const sink: SampleSink = (t, state, observables) => {
    rows.push([t, ...state, ...observables]);
    lastSample = t;
  };
  let inTime = true;
  for (const { t, action } of options.interactions ?? []) {
    if (t > options.tEnd || run.status !== 'running') break;
    inTime = advanceWithin(run, t, sampling, sink, options.budget);
    if (!inTime) break;
    run.interact?.(action);
  }
  // A table is whole at its first advance: it has no end time to pace toward.
  if (model.kind === 'table') run.advanceTo(0, sink);
  else if (inTime) inTime = advanceWithin(run, options.tEnd, sampling, sink, options.budget);
  // The last row is the final state, whether the run reached tEnd or halted before it.
  // Rows hold the state only when the columns do (not a field, not a compact state).
  const stateInRows = run.columns.length > 1 + run.observables.length;
  // A table's rows are all it has: no state at an end time to add.
  if (model.kind !== 'table' && run.t > lastSample)
    rows.push([run.t, ...(stateInRows ? run.state : []), ...run.observables]);
  const invariants: RunResult['invariants'] = {};
  for (const entry of run.drift)
    invariants[entry.name] = { drift: entry.current, largest: entry.largest, conserved: entry.conserved };
  const outOfTime = !inTime && run.status === 'running';
  return {
    model: model.id,
    params,
    ...(model.kind === 'ode' ? { solver: options.solver ?? model.solverDefaults } : {}),
    columns: run.columns,
    rows,
    // The last step may reach past the end (it is not shortened to land there): its later events are not the run's.
    events: run.drainEvents().filter((event) => event.t <= run.t),
    stats: run.stats,
    invariants,
    status: outOfTime ? 'halted' : run.status === 'running' ? 'completed' : run.status,
    message: outOfTime ? options.budget!.stopMessage(run.t) : run.message,
    analysis: model.analysis?.(params) ?? {},
    ...(run.extras && options.extras ? run.extras(options.extras) : {}),
  };
}
