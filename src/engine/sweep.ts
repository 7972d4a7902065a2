import type { Model, ParamSpec, ParamValues, SolverSettings } from '../core/model';
import { loadedModel } from '../models/registry';
import { createRun } from './createRun';
import { type RunBudget, advanceWithin } from './run';

/** What a sweep run reduces its observable to, over the samples of its window. */
export const SWEEP_STATS = ['mean', 'rms', 'max', 'min'] as const;
export type SweepStat = (typeof SWEEP_STATS)[number];

export function isSweepStat(name: string): name is SweepStat {
  return (SWEEP_STATS as readonly string[]).includes(name);
}

/**
 * What a sweep may take the statistics of: the observables, then the state's variables where the
 * model names them once (a building's roof x1), not a state sized by its parameters.
 */
export function sweepQuantities(model: Model): readonly string[] {
  return model.stateNamesFor || model.compactColumns
    ? model.observableNames
    : [...model.observableNames, ...model.stateNames];
}

/**
 * The values of a sweep from `from` to `to` in `count` even steps, whole numbers for an integer
 * parameter. The steps between the ends are rounded to 15 significant digits: 0.1:0.8:8 runs at
 * 0.3, the value meant, not at 0.30000000000000004, which the sum would give (and print).
 */
export function sweepValues(kind: ParamSpec['kind'], from: number, to: number, count: number): number[] {
  return Array.from({ length: count }, (_, i) => {
    if (i === 0) return from;
    if (i === count - 1) return to;
    const value = from + ((to - from) * i) / (count - 1);
    return kind === 'integer' ? Math.round(value) : Number(value.toPrecision(15));
  });
}

/** One run of a parameter sweep: the statistics of one observable (or state variable) over the end of the run. */
export interface SweepJob {
  readonly modelId: string;
  readonly params: ParamValues;
  readonly solver: SolverSettings | null;
  readonly tEnd: number;
  /** The window is the samples with t ≥ from (the transient before it is dropped). */
  readonly from: number;
  readonly every: number;
  readonly observable: string;
  /** When the run must stop, as a Date.now() value (a clock every thread shares); none: no limit. */
  readonly deadline?: number;
}

/**
 * The statistics of the observable over the window: every sample at a multiple of `every` in
 * [from, tEnd] (fewer when the run stopped early); each is NaN when the window has no sample.
 */
export interface WindowStatistics {
  /** Time average (samples are evenly spaced). */
  readonly mean: number;
  /** Standard deviation about the mean: how much the value fluctuates. */
  readonly spread: number;
  /** Root mean square. */
  readonly rms: number;
  /** Largest and smallest sample. */
  readonly max: number;
  readonly min: number;
  /** How many samples the window holds. */
  readonly samples: number;
}

/**
 * Accumulates the window's statistics one sample at a time, without keeping the samples. Where
 * round-off in the sums would break what holds of the exact values (a constant's mean an ulp above
 * its max, rms an ulp below |mean|), the result is brought back inside: min ≤ mean ≤ max and
 * |mean| ≤ rms always. Values beyond about 1e154 overflow the sum of squares (rms, spread: ∞).
 */
export class WindowAccumulator {
  private count = 0;
  private sum = 0;
  private sumSquares = 0;
  private largest = Number.NEGATIVE_INFINITY;
  private smallest = Number.POSITIVE_INFINITY;

  add(value: number): void {
    this.count++;
    this.sum += value;
    this.sumSquares += value * value;
    if (value > this.largest) this.largest = value;
    if (value < this.smallest) this.smallest = value;
  }

  result(): WindowStatistics {
    const { count } = this;
    if (count === 0)
      return { mean: Number.NaN, spread: Number.NaN, rms: Number.NaN, max: Number.NaN, min: Number.NaN, samples: 0 };
    const mean = Math.min(this.largest, Math.max(this.smallest, this.sum / count));
    const meanSquare = Math.max(this.sumSquares / count, mean * mean);
    return {
      mean,
      spread: Math.sqrt(meanSquare - mean * mean),
      rms: Math.sqrt(meanSquare),
      max: this.largest,
      min: this.smallest,
      samples: count,
    };
  }
}

export interface SweepOutcome extends WindowStatistics {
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

/** The samples at multiples of `every` in [from, tEnd]: the points the window holds. */
export function samplesInWindow(from: number, tEnd: number, every: number): number {
  // The same slack as the engines' sample clocks, so a sample that lands on an end counts.
  const slack = 1e-12;
  const first = Math.ceil((from / every) * (1 - slack));
  const last = Math.floor((tEnd / every) * (1 + slack));
  return Math.max(0, last - first + 1);
}

/** Runs the job to its end (or its deadline) and takes the observable's statistics: the same code in a sweep worker and a test. */
export function runSweepJob(model: Model, job: SweepJob, budget?: RunBudget): SweepOutcome {
  const index = model.observableNames.indexOf(job.observable);
  const stateIndex = sweepQuantities(model).includes(job.observable) ? model.stateNames.indexOf(job.observable) : -1;
  if (index < 0 && stateIndex < 0) throw new Error(`${model.id} has no observable ${job.observable}`);
  const run = createRun(model, job.params, { solver: job.solver, every: job.every, tEnd: job.tEnd });
  const window = new WindowAccumulator();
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
    (t, state, observables) => {
      if (t >= job.from) window.add(index >= 0 ? observables[index]! : state[stateIndex]!);
    },
    limit,
  );
  const outOfTime = !inTime && run.status === 'running';
  return {
    ...window.result(),
    reached: run.t,
    status: outOfTime ? 'halted' : run.status === 'running' ? 'completed' : run.status,
    message: outOfTime ? limit!.stopMessage(run.t) : run.message,
  };
}

/** What a sweep worker (a Web Worker or a worker thread) answers to one job. */
export async function answerSweepJob({ id, job }: ToSweepWorker): Promise<FromSweepWorker> {
  try {
    const model = await loadedModel(job.modelId);
    if (!model) throw new Error(`unknown model ${job.modelId}`);
    return { id, kind: 'done', ...runSweepJob(model, job) };
  } catch (error) {
    return { id, kind: 'error', message: error instanceof Error ? error.message : String(error) };
  }
}
