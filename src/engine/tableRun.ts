import {
  type EventRecord,
  type InvariantDrift,
  type ParamValues,
  type RunStatus,
  type SampleSink,
  type SimulationRun,
  type TableModel,
  observableNamesOf,
} from '../core/model';
import { firstNonFinite } from './finite';

/** A table's rows carry no state: its columns are the variable and the observables. */
const NO_STATE = new Float64Array(0);

/**
 * A table model's rows on the surface every runner takes: the first advance hands over every row,
 * in order, whatever its target, and the run stays at t = 0 with nothing more to give (a table
 * has no clock). A row with a value that is not finite is never handed over: the run fails at it,
 * naming the column and the variable's value, with the rows before it kept.
 */
export class TableRun implements SimulationRun {
  readonly columns: readonly string[];
  readonly state = NO_STATE;
  readonly observables: Float64Array;
  readonly drift: readonly InvariantDrift[] = [];
  readonly t = 0;
  status: RunStatus = 'running';
  message: string | null = null;
  private readonly rows: readonly Float64Array[];
  private handedOver = 0;

  constructor(model: TableModel, params: ParamValues) {
    const names = observableNamesOf(model, params);
    this.columns = [model.variable, ...names];
    this.observables = new Float64Array(names.length);
    this.rows = model.table(params);
    for (const row of this.rows)
      if (row.length !== this.columns.length)
        throw new Error(`${model.id}: a row of ${row.length} values for ${this.columns.length} columns`);
  }

  get stats(): Readonly<Record<string, number>> {
    return { rows: this.handedOver };
  }

  advanceTo(_target: number, sink?: SampleSink): boolean {
    if (this.status !== 'running' || this.handedOver === this.rows.length) return true;
    for (const row of this.rows) {
      const bad = firstNonFinite(row);
      if (bad >= 0) {
        this.status = 'failed';
        this.message = `${this.columns[bad]} is ${row[bad]} at ${this.columns[0]} = ${row[0]}: the table stops there, after ${this.handedOver} rows`;
        break;
      }
      this.observables.set(row.subarray(1));
      sink?.(row[0]!, NO_STATE, this.observables);
      this.handedOver++;
    }
    return true;
  }

  drainEvents(): EventRecord[] {
    return [];
  }
}
