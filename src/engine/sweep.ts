import type { Model, ParamValues, SolverSettings } from '../core/model';
import { findModel } from '../models/registry';
import { createRun } from './createRun';
import { type RunBudget, advanceWithin } from './run';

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
  /** When the run must stop, as a Date.now() value (a clock every thread shares); none: no limit. */
  readonly deadline?: number;
}

export interface SweepOutcome {
  /** Time average of the observable over the samples in [from, tEnd]; NaN when there were none. */
  readonly mean: number;
  /** Its standard deviation over the same samples: how much the value fluctuates. */
  readonly spread: number;
  /** How many samples the average holds. */
  readonly samples: number;
  /** The simulated time the run got to (tEnd unless it halted or failed). */
  readonly reached: number;
  /** completed: reached tEnd; halted: the model ended it, or the sweep's time ran out; failed: numerics broke down. */
  readonly status: 'completed' | 'halted' | 'failed';
  /** Why the run halted or failed; null when it completed. */
  readonly message: string | null;
}

/** Messages to and from a sweep worker, one job each way. */
export type ToSweepWorker = { readonly id: number; readonly job: SweepJob };
export type FromSweepWorker =
  | ({ readonly id: number; readonly kind: 'done' } & SweepOutcome)
  | { readonly id: number; readonly kind: 'error'; readonly message: string };

/** The samples at multiples of `every` in [from, tEnd]: the points an average of the window holds. */
export function samplesInWindow(from: number, tEnd: number, every: number): number {
  // The same slack as the engines' sample clocks, so a sample that lands on an end counts.
  const slack = 1e-12;
  const first = Math.ceil((from / every) * (1 - slack));
  const last = Math.floor((tEnd / every) * (1 + slack));
  return Math.max(0, last - first + 1);
}

/** Runs the job to its end (or its deadline) and averages the observable: the same code in a sweep worker and a test. */
export function runSweepJob(model: Model, job: SweepJob, budget?: RunBudget): SweepOutcome {
  const index = model.observableNames.indexOf(job.observable);
  if (index < 0) throw new Error(`${model.id} has no observable ${job.observable}`);
  const run = createRun(model, job.params, { solver: job.solver, every: job.every, tEnd: job.tEnd });
  let count = 0;
  let sum = 0;
  let sumSquares = 0;
  const limit: RunBudget | undefined =
    budget ??
    (job.deadline !== undefined
      ? {
          now: Date.now,
          endsAt: job.deadline,
          stopMessage: (t) =>
            `the sweep's time limit ran out at t = ${Number(t.toPrecision(6))} s, before --t-end = ${job.tEnd} s`,
        }
      : undefined);
  const inTime = advanceWithin(
    run,
    job.tEnd,
    job.every,
    (t, _state, observables) => {
      if (t < job.from) return;
      const value = observables[index]!;
      count++;
      sum += value;
      sumSquares += value * value;
    },
    limit,
  );
  const mean = count > 0 ? sum / count : Number.NaN;
  const spread = count > 0 ? Math.sqrt(Math.max(0, sumSquares / count - mean * mean)) : Number.NaN;
  const outOfTime = !inTime && run.status === 'running';
  return {
    mean,
    spread,
    samples: count,
    reached: run.t,
    status: outOfTime ? 'halted' : run.status === 'running' ? 'completed' : run.status,
    message: outOfTime ? limit!.stopMessage(run.t) : run.message,
  };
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
