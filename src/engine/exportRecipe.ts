import type { Interaction, Model, ParamValues, SolverSettings } from '../core/model';
import { parseNumber, specsFor } from '../core/params';
import { shellQuote } from '../core/shell';
import { solverSpecs } from '../core/solverSettings';
import type { RunBudget } from './run';
import { runModel } from './run';
import { type OutputFormat, formatOutput, runWarnings, withWarnings } from './runOutput';

/**
 * What reproduces a run from t = 0: the model, its parameters and solver, the end time and the
 * sampling interval. The page's export runs it with the command line's own `runModel` and output
 * functions, and `commandArguments` writes it as the `simlab run` command that prints the same bytes.
 */
export interface ExportRecipe {
  readonly modelId: string;
  readonly params: ParamValues;
  readonly solver: SolverSettings | null;
  readonly tEnd: number;
  readonly every: number;
  /** Log-spaced samples, this many a decade from `every` on (see sampling.ts); 0 or none: linear. */
  readonly perDecade?: number;
  /** Pointer actions the page applied (painting): replayed, so the file is the run on screen, which the link cannot make again. */
  readonly interactions?: readonly TimedInteraction[];
}

/** A pointer action the page applied to its run, at the simulated time the worker applied it. */
export interface TimedInteraction {
  readonly t: number;
  readonly action: Interaction;
}

/** The program a copied command line starts: the project's own `bin`, which npx finds inside the project. */
export const COMMAND_PREFIX = 'npx simlab';

/** Significant digits of the end time a command line gives: short to read, and the export uses the same number. */
const END_TIME_DIGITS = 6;

/**
 * The end time of an export at simulated time `t`: `t` to six significant digits, as the command
 * line will read it back (`parseNumber`), so the page's run and the command's are the same to the bit.
 */
export function endTimeOf(t: number): { readonly text: string; readonly value: number } {
  const text = String(Number(Math.max(0, t).toPrecision(END_TIME_DIGITS)));
  return { text, value: parseNumber(text) };
}

/**
 * The parameters and solver in the order the command line builds them (the model's parameter
 * list, the solver specs), so the JSON's keys come out in the same order as `simlab run` prints them.
 */
export function canonicalRecipe(model: Model, recipe: ExportRecipe): ExportRecipe {
  const params = Object.fromEntries(
    specsFor(model, recipe.params).map((spec) => [spec.name, recipe.params[spec.name] ?? spec.default]),
  );
  const given = recipe.solver ?? (model.kind === 'ode' ? model.solverDefaults : null);
  const solver = given
    ? (Object.fromEntries(
        solverSpecs.map((spec) => [spec.name, given[spec.name as keyof SolverSettings]]),
      ) as unknown as SolverSettings)
    : null;
  return { ...recipe, params, solver };
}

/**
 * The `simlab run` arguments that reproduce the recipe: every parameter that differs from its
 * default as `--set`, every solver setting that differs from the model's, the end time and the
 * sampling (for a run in time: `--every`, and `--per-decade` where it is log-spaced), and the format.
 */
export function commandArguments(model: Model, recipe: ExportRecipe, format: OutputFormat): string[] {
  const sets = specsFor(model, recipe.params)
    .filter((spec) => recipe.params[spec.name] !== undefined && recipe.params[spec.name] !== spec.default)
    .flatMap((spec) => ['--set', `${spec.name}=${String(recipe.params[spec.name])}`]);
  const solver =
    model.kind === 'ode' && recipe.solver
      ? solverSpecs
          .filter(
            (spec) =>
              recipe.solver![spec.name as keyof SolverSettings] !==
              model.solverDefaults[spec.name as keyof SolverSettings],
          )
          .flatMap((spec) => [`--${spec.name}`, String(recipe.solver![spec.name as keyof SolverSettings])])
      : [];
  // A table has no times to give: its rows are the whole of it.
  const logSpaced = recipe.perDecade ? ['--per-decade', String(recipe.perDecade)] : [];
  const times =
    model.kind === 'table' ? [] : ['--t-end', String(recipe.tEnd), '--every', String(recipe.every), ...logSpaced];
  return ['run', model.id, ...sets, ...solver, ...times, '--format', format];
}

/** The command line that reproduces the recipe, quoted for a POSIX shell. */
export function commandLine(model: Model, recipe: ExportRecipe, format: OutputFormat = 'csv'): string {
  return [COMMAND_PREFIX, ...commandArguments(model, recipe, format).map(shellQuote)].join(' ');
}

/** The export of one run, in both formats. */
export interface ExportFiles {
  readonly csv: string;
  readonly json: string;
}

/**
 * Runs the recipe from t = 0 as `simlab run` does (runModel, the model's warnings, the same output
 * functions) and returns what the command prints for `--format csv` and `--format json`.
 * `progress` hears the simulated time reached as the run goes.
 */
export function exportRun(model: Model, recipe: ExportRecipe, progress?: (t: number) => void): ExportFiles {
  const { params, solver, tEnd, every, perDecade = 0, interactions = [] } = canonicalRecipe(model, recipe);
  // No time limit: a reader who asked for the file waits for it, and sees how far it got.
  const budget: RunBudget = {
    now: () => performance.now(),
    endsAt: Number.POSITIVE_INFINITY,
    stopMessage: () => '',
    ...(progress ? { progress: (t: number) => progress(t) } : {}),
  };
  const replayed = interactions.filter((entry) => entry.t <= tEnd);
  const result = withWarnings(
    runModel(model, params, { tEnd, every, perDecade, solver, budget, interactions: replayed }),
    [...runWarnings(model, params, solver), ...(replayed.length > 0 ? [notReproducible(replayed)] : [])],
  );
  return { csv: formatOutput('csv', result), json: formatOutput('json', result) };
}

/** The warning of an export whose run was changed by pointer actions: the link and the command line start it without them. */
export function notReproducible(interactions: readonly TimedInteraction[]): string {
  const first = interactions[0]!.t;
  const last = interactions.at(-1)!.t;
  const when = first === last ? `at t = ${first} s` : `from t = ${first} to ${last} s`;
  return (
    `the run was changed by ${interactions.length} pointer action${interactions.length === 1 ? '' : 's'} (painting) ${when}: ` +
    'this export replays them, but the link and the command line start the run without them, so they do not reproduce it'
  );
}
