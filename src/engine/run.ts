import type { OdeModel, ParamValues, SolverSettings } from '../core/model';
import { type EventRecord, Simulation } from './simulation';

export interface RunOptions {
  readonly tEnd: number;
  readonly every: number;
  readonly solver: SolverSettings;
}

export interface RunResult {
  readonly model: string;
  readonly params: ParamValues;
  readonly solver: SolverSettings;
  readonly columns: readonly string[];
  readonly rows: number[][];
  readonly events: EventRecord[];
  readonly stats: { steps: number; rejected: number; evaluations: number };
  readonly invariants: Record<string, { drift: number; largest: number; conserved: boolean }>;
  /** completed: reached tEnd; halted: the model ended the run (an event); failed: numerics broke down. */
  readonly status: 'completed' | 'halted' | 'failed';
  readonly message: string | null;
  readonly analysis: Record<string, unknown>;
}

/** Runs a model headless from t = 0 to tEnd, sampling every `every` seconds (and at tEnd). */
export function runModel(model: OdeModel, params: ParamValues, options: RunOptions): RunResult {
  const simulation = new Simulation(model, params, { solver: options.solver, every: options.every, tEnd: options.tEnd });
  const rows: number[][] = [];
  let lastSample = Number.NEGATIVE_INFINITY;
  simulation.advanceTo(options.tEnd, (t, state, observables) => {
    rows.push([t, ...state, ...observables]);
    lastSample = t;
  });
  // The last row is the final state, whether the run reached tEnd or halted before it.
  if (simulation.t > lastSample) rows.push([simulation.t, ...simulation.state, ...simulation.observables]);
  const invariants: RunResult['invariants'] = {};
  for (const entry of simulation.drift)
    invariants[entry.name] = { drift: entry.current, largest: entry.largest, conserved: entry.conserved };
  return {
    model: model.id,
    params,
    solver: options.solver,
    columns: simulation.columns,
    rows,
    events: simulation.drainEvents(),
    stats: simulation.stats,
    invariants,
    status: simulation.status === 'running' ? 'completed' : simulation.status,
    message: simulation.message,
    analysis: model.analysis?.(params) ?? {},
  };
}
