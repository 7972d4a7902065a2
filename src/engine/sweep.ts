import type { Model, ParamValues, SolverSettings } from '../core/model';
import { findModel } from '../models/registry';
import { createRun } from './createRun';

/** One run of a parameter sweep: the long-time average of one observable. */
export interface SweepJob {
  readonly modelId: string;
  readonly params: ParamValues;
  readonly solver: SolverSettings | null;
  readonly tEnd: number;
  /** The average is over the samples with t ≥ from (the transient before it is dropped). */
  readonly from: number;
  readonly every: number;
  readonly observable: string;
}

export interface SweepOutcome {
  /** Time average of the observable over [from, tEnd]; NaN when the run failed before `from`. */
  readonly mean: number;
  /** Its standard deviation over the same samples: how much the value fluctuates. */
  readonly spread: number;
  readonly message: string | null;
}

/** Messages to and from a sweep worker, one job each way. */
export type ToSweepWorker = { readonly id: number; readonly job: SweepJob };
export type FromSweepWorker =
  | ({ readonly id: number; readonly kind: 'done' } & SweepOutcome)
  | { readonly id: number; readonly kind: 'error'; readonly message: string };

/** Runs the job to its end and averages the observable: the same code in a sweep worker and a test. */
export function runSweepJob(model: Model, job: SweepJob): SweepOutcome {
  const index = model.observableNames.indexOf(job.observable);
  if (index < 0) throw new Error(`${model.id} has no observable ${job.observable}`);
  const run = createRun(model, job.params, { solver: job.solver, every: job.every, tEnd: job.tEnd });
  let count = 0;
  let sum = 0;
  let sumSquares = 0;
  run.advanceTo(job.tEnd, (t, _state, observables) => {
    if (t < job.from) return;
    const value = observables[index]!;
    count++;
    sum += value;
    sumSquares += value * value;
  });
  const mean = count > 0 ? sum / count : Number.NaN;
  const spread = count > 0 ? Math.sqrt(Math.max(0, sumSquares / count - mean * mean)) : Number.NaN;
  return { mean, spread, message: run.status === 'failed' ? run.message : null };
}

/** What a sweep worker (a Web Worker or a worker thread) answers to one job. */
export function answerSweepJob({ id, job }: ToSweepWorker): FromSweepWorker {
  try {
    const model = findModel(job.modelId);
    if (!model) throw new Error(`unknown model ${job.modelId}`);
    return { id, kind: 'done', ...runSweepJob(model, job) };
  } catch (error) {
    return { id, kind: 'error', message: error instanceof Error ? error.message : String(error) };
  }
}
