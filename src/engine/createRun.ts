import type { Model, ParamValues, SimulationRun, SolverSettings } from '../core/model';
import { FieldSimulation } from './fieldSimulation';
import { Simulation } from './simulation';
import { TableRun } from './tableRun';

export interface CreateRunOptions {
  /** For ODE models; field models bring their own steppers, and a table has none. */
  readonly solver: SolverSettings | null;
  readonly every: number;
  /** Log-spaced samples, this many a decade from `every` on (see sampling.ts); 0 or none: linear. */
  readonly perDecade?: number;
  readonly tEnd?: number;
  readonly fullState?: boolean;
}

/** The running simulation of any model: the shared ODE engine, the model's own stepper, or its table. */
export function createRun(model: Model, params: ParamValues, options: CreateRunOptions): SimulationRun {
  if (model.kind === 'table') return new TableRun(model, params);
  if (model.kind === 'field')
    return new FieldSimulation(model, params, model.create(params), {
      every: options.every,
      ...(options.perDecade ? { perDecade: options.perDecade } : {}),
      ...(options.tEnd !== undefined ? { tEnd: options.tEnd } : {}),
    });
  return new Simulation(model, params, {
    solver: options.solver ?? model.solverDefaults,
    every: options.every,
    ...(options.perDecade ? { perDecade: options.perDecade } : {}),
    ...(options.tEnd !== undefined ? { tEnd: options.tEnd } : {}),
    ...(options.fullState ? { fullState: true } : {}),
  });
}
