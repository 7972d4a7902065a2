import { parentPort } from 'node:worker_threads';
import { type ToSweepWorker, answerSweepJob } from '../engine/sweep';

/** A sweep worker on the command line: the browser's sweep worker, as a Node worker thread. */
parentPort?.on('message', (message: ToSweepWorker) => {
  void answerSweepJob(message).then((answer) => parentPort?.postMessage(answer));
});
