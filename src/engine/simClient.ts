import type { Interaction, ParamValues, SolverSettings } from '../core/model';
import type { CompanionColumns, Frame, FromWorker, ToWorker } from './protocol';

export interface SimClientHandlers {
  /** A run started: its columns, then its companions, whose columns follow in each sample row. */
  loaded(columns: readonly string[], companions: readonly CompanionColumns[]): void;
  frame(frame: Frame): void;
  error(message: string): void;
}

/**
 * The page's side of the worker. At most one frame is in flight (back-pressure): a new advance is
 * asked for only when the last frame has arrived, so a slow frame never queues up work.
 */
export class SimClient {
  private readonly worker: Worker;
  private run = 0;
  private inFlight = false;
  /** States of frames the page has replaced, to hand back to the worker (no garbage per frame). */
  private readonly spent: ArrayBuffer[] = [];
  private current: Frame | null = null;

  constructor(private readonly handlers: SimClientHandlers) {
    this.worker = new Worker(new URL('./sim.worker.ts', import.meta.url), { type: 'module' });
    this.worker.onmessage = (event: MessageEvent<FromWorker>) => this.receive(event.data);
    this.worker.onerror = (event) => handlers.error(`simulation worker failed: ${event.message || 'unknown error'}`);
  }

  interact(action: Interaction): void {
    this.send({ kind: 'interact', run: this.run, action });
  }

  load(modelId: string, params: ParamValues, solver: SolverSettings | null, every: number): void {
    this.run++;
    this.inFlight = false;
    this.send({ kind: 'load', run: this.run, modelId, params, solver, every });
  }

  /** Asks for the next frame unless one is still on its way. Returns whether it asked. */
  requestFrame(target: number, budgetMs: number): boolean {
    if (this.inFlight) return false;
    this.inFlight = true;
    const recycled = this.spent.splice(0, this.spent.length);
    this.send({ kind: 'advance', run: this.run, target, budgetMs, recycled }, recycled);
    return true;
  }

  /** Stops the worker; nothing is received after this. */
  dispose(): void {
    this.worker.terminate();
    this.run++;
  }

  private send(message: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(message, transfer);
  }

  private receive(message: FromWorker): void {
    if (message.run !== this.run) return;
    switch (message.kind) {
      case 'loaded':
        this.handlers.loaded(message.columns, message.companions);
        return;
      case 'frame':
        this.inFlight = false;
        // The page draws the newest frame; the one before it is free to go back to the worker.
        if (this.current && this.current.state.buffer.byteLength > 0)
          this.spent.push(this.current.state.buffer as ArrayBuffer);
        this.current = message;
        this.handlers.frame(message);
        return;
      case 'error':
        this.inFlight = false;
        this.handlers.error(message.message);
        return;
      default:
        return unhandled(message);
    }
  }
}

/** A message kind added to `FromWorker` but not handled above is a compile error here. */
function unhandled(message: never): never {
  throw new Error(`unknown message from the simulation worker: ${JSON.stringify(message)}`);
}
