/// <reference lib="webworker" />
import { type ToSweepWorker, answerSweepJob } from './sweep';

/** A sweep worker in the browser: one job a message, answered with its outcome or why it failed. */
const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<ToSweepWorker>) => {
  // Answers carry their job's id: one that waits for its model's code may come after a later one.
  void answerSweepJob(event.data).then((answer) => scope.postMessage(answer));
};
