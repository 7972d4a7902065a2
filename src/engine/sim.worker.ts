/// <reference lib="webworker" />
import type { CompanionRun, SimulationRun } from '../core/model';
import { createRun } from './createRun';
import { type AdvanceMessage, type FromWorker, type LoadMessage, type ToWorker, modelToPrepare } from './protocol';
import { loadWorkerModel, workerModel } from './workerModels';

/**
 * The worker owns the running simulation and its companions; the page only asks for frames and
 * draws them. Samples are collected into one growing buffer and shipped as a transferable each frame.
 */
const scope = self as unknown as DedicatedWorkerGlobalScope;

interface RunningCompanion {
  readonly run: CompanionRun;
  /** Its values at the latest sample, written in place. */
  readonly values: Float64Array;
}

let simulation: SimulationRun | null = null;
let companions: RunningCompanion[] = [];
let run = -1;
let sampleWidth = 0;
let buffer = new Float64Array(0);
let filled = 0;
/** State buffers handed back by the page, reused so that big fields make no garbage each frame. */
const pool: ArrayBuffer[] = [];

function stateCopy(state: Float64Array): Float64Array {
  const bytes = state.byteLength;
  const index = pool.findIndex((buffer) => buffer.byteLength === bytes);
  const copy = index >= 0 ? new Float64Array(pool.splice(index, 1)[0]!) : new Float64Array(state.length);
  copy.set(state);
  return copy;
}

function post(message: FromWorker, transfer: Transferable[] = []): void {
  scope.postMessage(message, transfer);
}

function collect(t: number, state: Float64Array, observables: Float64Array): void {
  if (filled + sampleWidth > buffer.length) {
    const grown = new Float64Array(Math.max(1024, buffer.length * 2));
    grown.set(buffer.subarray(0, filled));
    buffer = grown;
  }
  buffer[filled++] = t;
  buffer.set(state, filled);
  filled += state.length;
  buffer.set(observables, filled);
  filled += observables.length;
  for (const companion of companions) {
    companion.run.advanceTo(t);
    companion.run.values(companion.values);
    buffer.set(companion.values, filled);
    filled += companion.values.length;
  }
}

/** Ends the current run for the page's next one, whether or not that one loads. */
function dropRun(next: number): void {
  simulation = null;
  companions = [];
  run = next;
}

/**
 * Builds the whole run (simulation, companions, sample layout) before it replaces anything, so a
 * load that throws leaves no half-made run. The old run is dropped either way: the page has moved on.
 */
function load(message: LoadMessage): void {
  dropRun(message.run);
  const model = workerModel(message.modelId);
  if (!model) throw new Error(`unknown model ${message.modelId}`);
  const built = createRun(model, message.params, {
    solver: message.solver,
    every: message.every,
    perDecade: message.perDecade,
  });
  const specs = model.companions ?? [];
  const taken = new Set(built.columns);
  for (const spec of specs)
    for (const column of spec.columns) {
      if (taken.has(column)) throw new Error(`${model.id}: companion ${spec.name} repeats the column ${column}`);
      taken.add(column);
    }
  const builtCompanions = specs.map((spec) => ({
    run: spec.create(message.params),
    values: new Float64Array(spec.columns.length),
  }));
  simulation = built;
  companions = builtCompanions;
  sampleWidth = taken.size;
  filled = 0;
  post({
    kind: 'loaded',
    run,
    request: message.request,
    columns: built.columns,
    companions: specs.map(({ name, title, columns }) => ({ name, title, columns })),
  });
}

function advance(message: AdvanceMessage): void {
  pool.push(...message.recycled);
  if (pool.length > 4) pool.splice(0, pool.length - 4);
  if (!simulation || message.run !== run) throw new Error(`run ${message.run} is not loaded in the worker`);
  const started = performance.now();
  filled = 0;
  const complete = simulation.advanceTo(message.target, collect, started + message.budgetMs);
  const samples = buffer.slice(0, filled);
  const state = stateCopy(simulation.state);
  const observables = simulation.observables.slice();
  post(
    {
      kind: 'frame',
      run,
      request: message.request,
      t: simulation.t,
      target: message.target,
      cutShort: !complete,
      state,
      observables,
      samples,
      sampleWidth,
      events: simulation.drainEvents(),
      stats: simulation.stats,
      drift: simulation.drift.map(({ name, initial, current, largest, conserved }) => ({
        name,
        initial,
        current,
        largest,
        conserved,
      })),
      status: simulation.status,
      message: simulation.message,
      advice: simulation.advice ?? null,
      computeMs: performance.now() - started,
    },
    [samples.buffer, state.buffer, observables.buffer],
  );
}

/** A message that failed: the run is over, and the page is told why. */
function refuse(message: ToWorker, error: unknown): void {
  post({
    kind: 'error',
    run: message.run,
    request: message.kind === 'interact' ? null : message.request,
    message: error instanceof Error ? error.message : String(error),
  });
}

/**
 * Messages that came while a model's code was loading (loadWorkerModel): handled in order once it
 * has, so an advance never overtakes the load it follows. Null while nothing loads.
 */
let waiting: ToWorker[] | null = null;

function receive(message: ToWorker): void {
  if (waiting) {
    waiting.push(message);
    return;
  }
  if (message.kind !== 'load' || workerModel(message.modelId)) return handle(message);
  // The page has moved on: the old run is over even if this model's code fails to load.
  dropRun(message.run);
  const { modelId } = message;
  loadThen(
    () => loadWorkerModel(modelId),
    () => handle(message),
    (error) => refuse(message, error),
  );
}

/** Loads a model's code (loadWorkerModel), then goes on: the messages that come meanwhile wait. */
function loadThen(load: () => Promise<unknown>, loaded: () => void, failed: (error: unknown) => void): void {
  waiting = [];
  // From a resolved promise, so that a load that throws at once still ends in `finally`.
  void Promise.resolve()
    .then(load)
    .then(loaded, failed)
    .finally(() => {
      const queued = waiting ?? [];
      waiting = null;
      queued.forEach(receive);
    });
}

// A worker started ahead of its page loads the model's code at once (see workerName). A failure
// here is not reported: the page's `load` tries again and says why.
const preparing = modelToPrepare(scope.name);
if (preparing)
  loadThen(
    () => loadWorkerModel(preparing),
    () => undefined,
    () => undefined,
  );

scope.onmessage = (event: MessageEvent<ToWorker>) => receive(event.data);

function handle(message: ToWorker): void {
  try {
    switch (message.kind) {
      case 'load':
        load(message);
        return;
      case 'interact':
        if (simulation && message.run === run) simulation.interact?.(message.action);
        return;
      case 'advance':
        advance(message);
        return;
      default:
        unhandled(message);
    }
  } catch (error) {
    refuse(message, error);
  }
}

/**
 * The worker holds a lock named after itself until it ends; the page waits for the same lock, so
 * it learns at once when the worker is gone, whatever ended it. Web Locks need a secure context:
 * without them the page falls back on its deadlines.
 */
const locks = (scope.navigator as Navigator & { locks?: LockManager }).locks;
if (locks && scope.name)
  void locks.request(scope.name, () => {
    post({ kind: 'ready', lifeLock: true });
    return new Promise<never>(() => {});
  });
else post({ kind: 'ready', lifeLock: false });

/** A message kind added to `ToWorker` but not handled above is a compile error here. */
function unhandled(message: never): never {
  throw new Error(`unknown message ${JSON.stringify(message)}`);
}
