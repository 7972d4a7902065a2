import { workerName } from './protocol';

/**
 * The page's simulation workers are started here, and the first of them can be started before the
 * page's own code has loaded (startWorkerEarly). This module is kept small and free of the rest of
 * the engine for that: the built page runs it from a chunk of its own, ahead of the main one.
 */

let workerCount = 0;

/** A worker's name, unique across the tabs of the lab: its life lock's too (see SimClient's `watchLife`). */
export const uniqueName = () =>
  `simlab-sim-${Date.now().toString(36)}-${++workerCount}-${Math.random().toString(36).slice(2)}`;

export function startWorker(name: string): Worker {
  return new Worker(new URL('./sim.worker.ts', import.meta.url), { type: 'module', name });
}

/**
 * A worker started before its page was built (`prepareWorker`), with what it posted before a
 * SimClient took it: a Worker's messages with no listener would be lost.
 */
export interface PreparedWorker {
  readonly worker: Worker;
  readonly name: string;
  readonly early: Event[];
}
let prepared: PreparedWorker | null = null;

/**
 * Starts the page's simulation worker before the page is built. The worker starts up while the
 * page does, and loads the model's code (its folder, and what ModelInfo.load brings in) while the
 * page loads the same code on its own thread (reaction-kinetics's mathjs takes about a fifth of a
 * second on each here). The first SimClient takes this worker; `discardPreparedWorker` ends it when no page will.
 */
export function prepareWorker(modelId: string): void {
  discardPreparedWorker();
  const name = workerName(uniqueName(), modelId);
  const worker = startWorker(name);
  const early: Event[] = [];
  worker.onmessage = (event) => void early.push(event);
  // Kept for the SimClient, which tells the reader in the page, not in the console.
  worker.onerror = (event) => {
    event.preventDefault();
    early.push(event);
  };
  prepared = { worker, name, early };
}

export function discardPreparedWorker(): void {
  prepared?.worker.terminate();
  prepared = null;
}

/** The prepared worker, once, for a SimClient that starts its workers the usual way. */
export function takePrepared(createWorker: (name: string) => Worker): PreparedWorker | null {
  if (createWorker !== startWorker || !prepared) return null;
  const taken = prepared;
  prepared = null;
  return taken;
}
