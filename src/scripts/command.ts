import type { OdeModel, ParamValues, SolverSettings } from '../core/model';
import { specsFor } from '../core/params';
import { shellQuote } from '../core/shell';

/**
 * The `simlab run` command a script stands for: the parameters that differ from their defaults,
 * the solver settings that differ from the model's, the end time and the output interval.
 */
export function runCommandLine(
  model: OdeModel,
  params: ParamValues,
  solver: SolverSettings,
  tEnd: number,
  every: number,
): string {
  const sets = specsFor(model, params)
    .filter((spec) => params[spec.name] !== spec.default)
    .map((spec) => `--set ${shellQuote(`${spec.name}=${String(params[spec.name])}`)}`);
  const solverFlags = (Object.keys(solver) as (keyof SolverSettings)[])
    .filter((name) => solver[name] !== model.solverDefaults[name])
    .map((name) => `--${name} ${String(solver[name])}`);
  return ['simlab run', model.id, ...sets, `--t-end ${tEnd}`, `--every ${every}`, ...solverFlags, '--format csv'].join(
    ' ',
  );
}
