/// <reference lib="webworker" />
import { type ToSweepWorker, answerSweepJob } from './sweep';

/** A sweep worker in the browser: one job a message, answered with its outcome or why it failed. */
const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<ToSweepWorker>) => scope.postMessage(answerSweepJob(event.data));
