import type { Model, SolverSettings } from '../core/model';
import type { RunResult } from './run';

/**
 * The text a run or a sweep prints, in one place for the command line (`simlab run … --format
 * csv|json`) and the page's export: the page's files are byte-equal to the command's output
 * because both come out of these functions.
 */
export type OutputFormat = 'json' | 'csv';

/** What is printed: named columns and their rows, and in JSON whatever else the result holds. */
export interface OutputTable {
  readonly columns: readonly string[];
  readonly rows: readonly (readonly (number | string | null)[])[];
}

/** A CSV cell: a number as JSON writes it (a non-finite one empty, as JSON's null), text quoted when it must be. */
export function csvCell(value: number | string | null): string {
  if (value === null) return '';
  if (typeof value === 'number') return Number.isFinite(value) ? String(value) : '';
  return /[",\n\r]/.test(value) ? `"${value.replaceAll('"', '""')}"` : value;
}

/** The whole output: CSV of the columns and rows, or the result as one line of JSON; either ends with a newline. */
export function formatOutput(format: OutputFormat, result: OutputTable): string {
  if (format === 'csv') {
    const lines = [result.columns.join(','), ...result.rows.map((row) => row.map(csvCell).join(','))];
    return `${lines.join('\n')}\n`;
  }
  return `${JSON.stringify(result)}\n`;
}

/** A run's result as `simlab run` prints it: with the model's warnings about these values, when it has any. */
export type ReportedRun = RunResult & { readonly warnings?: readonly string[] };

/** The model's warnings about the parameters and solver (allowed, but asking for trouble), before the run. */
export function runWarnings(model: Model, params: RunResult['params'], solver: SolverSettings | null): string[] {
  return model.warnings?.(params, solver) ?? [];
}

/** Adds the warnings to a run's result, only when there are some (the JSON has no empty `warnings`). */
export function withWarnings(result: RunResult, warnings: readonly string[]): ReportedRun {
  return { ...result, ...(warnings.length > 0 ? { warnings } : {}) };
}
