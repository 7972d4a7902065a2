import type { FromSweepWorker, SweepJob, SweepOutcome, ToSweepWorker } from './sweep';

export interface SweepProgress {
  readonly done: number;
  readonly total: number;
  /** Outcomes so far, by job index (undefined: not finished yet). */
  readonly outcomes: readonly (SweepOutcome | undefined)[];
}

/**
 * Runs independent jobs across a pool of workers, each taking the next job as it finishes one,
 * so the wall time scales down with the number of workers. The workers are gone when it ends.
 */
export class SweepPool {
  private readonly workers: Worker[] = [];
  private cancelled = false;

  constructor(readonly size: number) {}

  run(jobs: readonly SweepJob[], progress: (state: SweepProgress) => void): Promise<SweepOutcome[]> {
    const outcomes: (SweepOutcome | undefined)[] = new Array(jobs.length).fill(undefined);
    let next = 0;
    let done = 0;
    return new Promise((resolve, reject) => {
      if (jobs.length === 0) return resolve([]);
      const fail = (message: string) => {
        this.cancel();
        reject(new Error(message));
      };
      const give = (worker: Worker) => {
        if (this.cancelled || next >= jobs.length) return;
        const id = next++;
        worker.postMessage({ id, job: jobs[id]! } satisfies ToSweepWorker);
      };
      for (let w = 0; w < Math.min(this.size, jobs.length); w++) {
        const worker = new Worker(new URL('./sweep.worker.ts', import.meta.url), { type: 'module' });
        worker.onmessage = (event: MessageEvent<FromSweepWorker>) => {
          const answer = event.data;
          if (answer.kind === 'error') return fail(answer.message);
          outcomes[answer.id] = { mean: answer.mean, spread: answer.spread, message: answer.message };
          done++;
          progress({ done, total: jobs.length, outcomes });
          if (done === jobs.length) {
            this.cancel();
            resolve(outcomes as SweepOutcome[]);
          } else give(worker);
        };
        worker.onerror = (event) => fail(`a sweep worker failed: ${event.message || 'unknown error'}`);
        this.workers.push(worker);
        give(worker);
      }
    });
  }

  /** Stops every worker now; a running sweep's promise never settles after this. */
  cancel(): void {
    this.cancelled = true;
    for (const worker of this.workers) worker.terminate();
    this.workers.length = 0;
  }
}
