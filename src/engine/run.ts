import type { EventRecord, Model, ParamValues, SolverSettings } from '../core/model';
import { createRun } from './createRun';

export interface RunOptions {
  readonly tEnd: number;
  readonly every: number;
  /** For ODE models (null: the model's defaults). */
  readonly solver: SolverSettings | null;
  /** Names of extra outputs asked for (e.g. 'field'). */
  readonly extras?: ReadonlySet<string>;
  /** Every state value in the columns, even for models that keep them compact. */
  readonly fullState?: boolean;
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
  /** completed: reached tEnd; halted: the model ended the run (an event); failed: numerics broke down. */
  readonly status: 'completed' | 'halted' | 'failed';
  readonly message: string | null;
  readonly analysis: Record<string, unknown>;
  readonly [extra: string]: unknown;
}

/** Runs a model headless from t = 0 to tEnd, sampling every `every` seconds (and at the end). */
export function runModel(model: Model, params: ParamValues, options: RunOptions): RunResult {
  const run = createRun(model, params, {
    solver: options.solver,
    every: options.every,
    tEnd: options.tEnd,
    fullState: options.fullState === true,
  });
  const rows: number[][] = [];
  let lastSample = Number.NEGATIVE_INFINITY;
  run.advanceTo(options.tEnd, (t, state, observables) => {
    rows.push([t, ...state, ...observables]);
    lastSample = t;
  });
  // The last row is the final state, whether the run reached tEnd or halted before it.
  // Rows hold the state only when the columns do (not a field, not a compact state).
  const stateInRows = run.columns.length > 1 + run.observables.length;
  if (run.t > lastSample) rows.push([run.t, ...(stateInRows ? run.state : []), ...run.observables]);
  const invariants: RunResult['invariants'] = {};
  for (const entry of run.drift)
    invariants[entry.name] = { drift: entry.current, largest: entry.largest, conserved: entry.conserved };
  return {
    model: model.id,
    params,
    ...(model.kind === 'ode' ? { solver: options.solver ?? model.solverDefaults } : {}),
    columns: run.columns,
    rows,
    events: run.drainEvents(),
    stats: run.stats,
    invariants,
    status: run.status === 'running' ? 'completed' : run.status,
    message: run.message,
    analysis: model.analysis?.(params) ?? {},
    ...(run.extras && options.extras ? run.extras(options.extras) : {}),
  };
}
