/// <reference lib="webworker" />
import { findModel } from '../models/registry';
import { type FromSweepWorker, type ToSweepWorker, runSweepJob } from './sweep';

/** A sweep worker: runs one job a message and answers with its outcome (or why it failed). */

const scope = self as unknown as DedicatedWorkerGlobalScope;

scope.onmessage = (event: MessageEvent<ToSweepWorker>) => {
  const { id, job } = event.data;
  try {
    const model = findModel(job.modelId);
    if (!model) throw new Error(`unknown model ${job.modelId}`);
    const outcome = runSweepJob(model, job);
    scope.postMessage({ id, kind: 'done', ...outcome } satisfies FromSweepWorker);
  } catch (error) {
    scope.postMessage({ id, kind: 'error', message: error instanceof Error ? error.message : String(error) } satisfies FromSweepWorker);
  }
};
