import type { EventRecord, Interaction, ParamValues, RunStatus, SolverSettings } from '../core/model';

/**
 * Messages between the page and the simulation worker, typed on both sides: the page sends only
 * `ToWorker`, the worker posts only `FromWorker`. Every run is numbered (`run`): the page drops
 * frames of a run it has replaced, so a reload or a slider drag never shows stale data. Every load
 * and advance is numbered too (`request`) and answered exactly once, in order: the page knows what
 * the worker is busy with and since when, so it can tell a worker that is stuck or gone.
 */
export type ToWorker = LoadMessage | InteractMessage | AdvanceMessage;

/** Between a worker's unique name and the model it prepares: no unique name holds it, and the id is all after it. */
const PREPARE = ' prepare:';

/**
 * A worker's name: `unique` (it names the worker's life lock too) and, for a worker started before
 * its page is built, the model whose code it loads at once (its folder, and ModelInfo.load), ahead
 * of its run.
 * A name, not a message: what is posted to a worker that has not started yet waits for the page's
 * thread to hand it on, and a page building itself kept it waiting a sixth of a second here.
 */
export function workerName(unique: string, prepare: string): string {
  return `${unique}${PREPARE}${prepare}`;
}

/** The model a worker's name asks it to load at once, or null (a plain unique name). */
export function modelToPrepare(name: string): string | null {
  const at = name.indexOf(PREPARE);
  return at < 0 ? null : name.slice(at + PREPARE.length);
}

/** Starts a new run (and its companions); answered by `loaded` or `error`. */
export interface LoadMessage {
  readonly kind: 'load';
  readonly run: number;
  readonly request: number;
  readonly modelId: string;
  readonly params: ParamValues;
  readonly solver: SolverSettings | null;
  readonly every: number;
  /** Log-spaced samples, this many a decade from `every` on (see sampling.ts); 0: linear. */
  readonly perDecade: number;
}

/** A pointer action on the canvas (painting a field); the next frame shows its effect. */
export interface InteractMessage {
  readonly kind: 'interact';
  readonly run: number;
  readonly action: Interaction;
}

/** Advance to `target` (simulated seconds) within `budgetMs` of wall time, then send a frame. */
export interface AdvanceMessage {
  readonly kind: 'advance';
  readonly run: number;
  readonly request: number;
  readonly target: number;
  readonly budgetMs: number;
  /** State buffers of earlier frames the page is done with, handed back for reuse. */
  readonly recycled: ArrayBuffer[];
}

export type FromWorker = ReadyMessage | LoadedMessage | Frame | ErrorMessage;

/**
 * The worker started. With `lifeLock`, it holds the Web Lock named after the worker (its `name`)
 * for as long as it lives: the page asks for the same lock and is granted it the moment the worker
 * is gone (closed, crashed, killed for memory).
 */
export interface ReadyMessage {
  readonly kind: 'ready';
  readonly lifeLock: boolean;
}

/** A companion as the page sees it: its sample columns follow the run's and earlier companions'. */
export interface CompanionColumns {
  readonly name: string;
  readonly title: string;
  readonly columns: readonly string[];
}

export interface LoadedMessage {
  readonly kind: 'loaded';
  readonly run: number;
  readonly request: number;
  /** The run's own columns: t, the state names (unless compact), the observables, h_step for an ODE run. */
  readonly columns: readonly string[];
  /** In the order their columns appear in each sample row. */
  readonly companions: readonly CompanionColumns[];
}

export interface DriftReading {
  readonly name: string;
  /** The invariant's value it drifts from (at t = 0, or where a change on purpose rebased it). */
  readonly initial: number;
  readonly current: number;
  readonly largest: number;
  readonly conserved: boolean;
}

export interface Frame {
  readonly kind: 'frame';
  readonly run: number;
  readonly request: number;
  readonly t: number;
  readonly target: number;
  /** The compute budget ran out before `target`: the page's clock falls back to `t`. */
  readonly cutShort: boolean;
  readonly state: Float64Array;
  readonly observables: Float64Array;
  /**
   * Samples since the last frame, row-major, `sampleWidth` values a row: the run's columns, then
   * each companion's columns in the order of `loaded.companions`.
   */
  readonly samples: Float64Array;
  readonly sampleWidth: number;
  readonly events: readonly EventRecord[];
  readonly stats: Readonly<Record<string, number>>;
  readonly drift: readonly DriftReading[];
  readonly status: RunStatus;
  readonly message: string | null;
  /** The run's advice (see SimulationRun.advice). */
  readonly advice: string | null;
  /** Wall time the worker spent on this frame. */
  readonly computeMs: number;
}

/**
 * The load or a step failed (an unknown model, a model that threw, a failed allocation), or an
 * advance named a run the worker does not hold. The run is over: a failed load leaves no run.
 */
export interface ErrorMessage {
  readonly kind: 'error';
  readonly run: number;
  /** The load or advance this answers; null for a failed interaction. */
  readonly request: number | null;
  readonly message: string;
}
