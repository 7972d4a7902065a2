import type { ParamValues, SolverSettings } from '../core/model';
import type { EventRecord, Interaction, RunStatus } from '../core/model';

/**
 * Messages between the page and the simulation worker. Every run is numbered (`run`): the page
 * drops frames of a run it has replaced, so a reload or a slider drag never shows stale data.
 */
export type ToWorker =
  | { kind: 'load'; run: number; modelId: string; params: ParamValues; solver: SolverSettings | null; every: number }
  /** A pointer action on the canvas (painting a field); the next frame shows its effect. */
  | { kind: 'interact'; run: number; action: Interaction }
  /** Advance to `target` (simulated seconds) within `budgetMs` of wall time, then send a frame. */
  | {
      kind: 'advance';
      run: number;
      target: number;
      budgetMs: number;
      /** State buffers of earlier frames the page is done with, handed back for reuse. */
      recycled: ArrayBuffer[];
    };

export interface DriftReading {
  readonly name: string;
  readonly current: number;
  readonly largest: number;
  readonly conserved: boolean;
}

export interface Frame {
  readonly kind: 'frame';
  readonly run: number;
  readonly t: number;
  readonly target: number;
  /** The compute budget ran out before `target`: the page's clock falls back to `t`. */
  readonly cutShort: boolean;
  readonly state: Float64Array;
  readonly observables: Float64Array;
  /** Samples since the last frame, row-major, `sampleWidth` values a row: t, state, observables, companion. */
  readonly samples: Float64Array;
  readonly sampleWidth: number;
  readonly events: readonly EventRecord[];
  readonly stats: Readonly<Record<string, number>>;
  readonly drift: readonly DriftReading[];
  readonly status: RunStatus;
  readonly message: string | null;
  /** Wall time the worker spent on this frame. */
  readonly computeMs: number;
}

export type FromWorker =
  | { kind: 'loaded'; run: number; columns: readonly string[]; companionColumns: readonly string[] }
  | Frame
  | { kind: 'error'; run: number; message: string };
