import type { Sampling } from './sampling';
import type { Interaction, ParamValues, SolverSettings } from '../core/model';
import {
  type AdvanceMessage,
  type CompanionColumns,
  type Frame,
  type FromWorker,
  type LoadMessage,
  type ToWorker,
} from './protocol';
import { startWorker, takePrepared, uniqueName } from './preparedWorker';

export interface SimClientHandlers {
  /** A run started: its columns, then its companions, whose columns follow in each sample row. */
  loaded(columns: readonly string[], companions: readonly CompanionColumns[]): void;
  frame(frame: Frame): void;
  /** The run is over without a frame to say so: its load or a step failed, or it could not be restored. */
  error(message: string): void;
  /** What happened to the worker, in plain words for the reader (it was replaced, the run was restored). */
  notice(message: string): void;
}

export interface SimClientOptions {
  /** Starts a simulation worker with the given name (tests pass a fake). */
  readonly createWorker?: (name: string) => Worker;
  /** Web Locks, to learn at once that a worker is gone; null: rely on the deadlines alone. */
  readonly locks?: LockManager | null;
}

/**
 * Once the page needs the worker (a load, a pause, a step), the work in progress may run this much
 * past its budget, or past the longest frame of the run, before the worker is replaced.
 */
export const ANSWER_MARGIN_MS = 250;
/** Wall time a replay asks for at a time: the page stays responsive and shows the progress. */
const REPLAY_BUDGET_MS = 100;
/** A frame taking longer than this (and twice the run's longest) is reported as a wait. */
const WAIT_NOTICE_MS = 1000;
/** Replacements in a row without a frame in between, before the client gives the run up. */
const MAX_RESTORES = 2;
/**
 * Wall time of a fresh worker's first advance past t = 0, if it was asked for less. The worker's
 * code is compiled as it first runs, so a fresh worker's first frames of the page's 10 ms reached
 * microseconds of simulated time each: reaction-kinetics's first three came cut short, and the
 * canvas stood still a tenth of a second longer. One longer frame reaches the first frame's time.
 */
export const COLD_WORKER_BUDGET_MS = 60;

type RunRecipe = Omit<LoadMessage, 'request'>;

/** A load or advance the worker has not answered yet. */
interface Pending {
  readonly request: number;
  readonly kind: 'load' | 'advance';
  readonly run: number;
  readonly sentAt: number;
  readonly budgetMs: number;
  readonly target: number;
  /** Part of a replay: the page does not see its frame. */
  readonly replay: boolean;
}

/** An interaction with the simulated time at which the worker applied it. */
interface LoggedInteraction {
  readonly action: Interaction;
  /** Null until the frame answering the advance before it arrives. */
  t: number | null;
  /** Not yet given to the current worker (it arrived during a replay, or the worker that had it died). */
  queued: boolean;
}

interface Replay {
  readonly target: number;
  /** Where the fresh worker's run is; −∞ before its first frame. */
  reached: number;
  /** The next logged interaction to apply. */
  next: number;
  readonly reason: string;
  /** The frame the page had asked for when the worker was lost, asked for again once restored. */
  readonly resume: Pending | null;
}

const seconds = (ms: number) => `${(ms / 1000).toFixed(ms < 10_000 ? 1 : 0)} s`;
const simulated = (t: number) => `t = ${Number(t.toPrecision(6))} s`;

/**
 * The page's side of the worker. At most one frame is in flight (back-pressure): a new advance is
 * asked for only when the last frame has arrived, so a slow frame never queues up work.
 *
 * It also keeps the worker honest. It records how to rebuild the current run: the load, and each
 * interaction with the simulated time the worker applied it. When the worker is gone (its life
 * lock is released, or it raised an error), or when the page needs it (a load, a pause) and the
 * frame in progress runs past its deadline, the worker is replaced by a fresh one, which replays
 * the run deterministically to the last frame the page has shown and carries on from there: the
 * page keeps its history, and no sample is shown twice.
 */
export class SimClient {
  private worker!: Worker;
  private lifeWatch: AbortController | null = null;
  /** The current worker has started (a worker that fails before that cannot start at all). */
  private started = false;
  /** The current worker has run no advance past t = 0 yet (COLD_WORKER_BUDGET_MS). */
  private coldWorker = true;
  private readonly createWorker: (name: string) => Worker;
  private readonly locks: LockManager | null;
  private run = 0;
  private request = 0;
  private recipe: RunRecipe | null = null;
  private loadedShown = false;
  private interactions: LoggedInteraction[] = [];
  private pending: Pending[] = [];
  /** When the worker last posted anything: it has been on its oldest pending request since then. */
  private lastHeard = 0;
  /** The longest a frame of the current run took in the worker. */
  private slowestMs = 0;
  private replay: Replay | null = null;
  /** The run is over (failed): it is not restored, and asks for nothing more. */
  private over = false;
  private restoresWithoutProgress = 0;
  /** The page waits for the worker: requests up to this one must be answered by their deadlines. */
  private urgentUpTo = 0;
  /** The worker could not start: the next load tries a fresh one. */
  private broken = false;
  private deadlineTimer: ReturnType<typeof setTimeout> | undefined;
  private disposed = false;
  /** States of frames the page has replaced, to hand back to the worker (no garbage per frame). */
  private readonly spent: ArrayBuffer[] = [];
  private current: Frame | null = null;

  constructor(
    private readonly handlers: SimClientHandlers,
    options: SimClientOptions = {},
  ) {
    this.createWorker = options.createWorker ?? startWorker;
    this.locks =
      options.locks !== undefined ? options.locks : ((navigator as Navigator & { locks?: LockManager }).locks ?? null);
    this.spawn();
  }

  interact(action: Interaction): void {
    if (this.over || !this.recipe) return;
    const awaiting = this.pending.some((work) => work.kind === 'advance' && work.run === this.run);
    const entry: LoggedInteraction = {
      action,
      t: awaiting || this.replay ? null : (this.current?.t ?? 0),
      queued: this.replay !== null,
    };
    this.interactions.push(entry);
    if (!entry.queued) this.send({ kind: 'interact', run: this.run, action });
  }

  /**
   * The current run's pointer actions, each with the simulated time the worker applied it (null
   * until the frame that tells it arrives): what an export replays to make the run on screen again.
   */
  interactionLog(): readonly { readonly action: Interaction; readonly t: number | null }[] {
    return this.interactions;
  }

  load(modelId: string, params: ParamValues, solver: SolverSettings | null, sampling: number | Sampling): void {
    this.run++;
    const { every, perDecade } = typeof sampling === 'number' ? { every: sampling, perDecade: 0 } : sampling;
    this.recipe = { kind: 'load', run: this.run, modelId, params, solver, every, perDecade };
    this.loadedShown = false;
    this.interactions = [];
    this.current = null;
    this.slowestMs = 0;
    this.replay = null;
    this.over = false;
    this.needAnswer();
    if (this.broken) this.spawn();
    this.sendLoad();
  }

  /** Asks for the next frame unless one is still on its way. Returns whether it asked. */
  requestFrame(target: number, budgetMs: number): boolean {
    if (this.over || this.replay || !this.recipe) return false;
    if (this.pending.some((work) => work.kind === 'advance' && work.run === this.run)) return false;
    this.sendAdvance(target, budgetMs, false);
    return true;
  }

  /**
   * The page needs the worker soon (it paused, or is about to load): the work in progress must
   * end by its deadline, or the worker is replaced.
   */
  needAnswer(): void {
    this.urgentUpTo = this.request;
    this.armDeadline();
  }

  /** What the worker is doing that the reader should see now (a replay, a long wait), or null. */
  condition(now: number): string | null {
    if (this.replay) {
      const { reached, target } = this.replay;
      const progress = Number.isFinite(reached) ? `, at ${simulated(reached)}` : '';
      return `restoring the run in a fresh worker: replaying to ${simulated(target)}${progress}`;
    }
    const work = this.pending[0];
    if (!work || work.kind !== 'advance') return null;
    const waited = now - Math.max(work.sentAt, this.lastHeard);
    if (waited < WAIT_NOTICE_MS || waited < 2 * this.slowestMs) return null;
    return `waiting for the worker: this frame has taken ${seconds(waited)} so far (budget ${work.budgetMs} ms)`;
  }

  /** Stops the worker; nothing is received after this. */
  dispose(): void {
    this.disposed = true;
    clearTimeout(this.deadlineTimer);
    this.stopWorker();
    this.run++;
  }

  private spawn(): void {
    const taken = takePrepared(this.createWorker);
    const name = taken?.name ?? uniqueName();
    const worker = taken?.worker ?? this.createWorker(name);
    this.worker = worker;
    this.coldWorker = true;
    this.started = false;
    this.broken = false;
    this.lastHeard = performance.now();
    const onMessage = (event: MessageEvent<FromWorker>) => {
      if (worker === this.worker) this.receive(event.data, name);
    };
    const onError = (event: ErrorEvent) => {
      // Handled here: the reader is told in the page, not in the console.
      event.preventDefault();
      if (worker === this.worker) this.workerFailed(event.message || 'an unknown error');
    };
    worker.onmessage = onMessage;
    worker.onerror = onError;
    for (const event of taken?.early ?? [])
      if (event instanceof MessageEvent) onMessage(event as MessageEvent<FromWorker>);
      else onError(event as ErrorEvent);
  }

  private stopWorker(): void {
    this.lifeWatch?.abort();
    this.lifeWatch = null;
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.terminate();
  }

  /** Waits on the worker's life lock: granted to the page only once the worker is gone. */
  private watchLife(name: string): void {
    if (!this.locks) return;
    const worker = this.worker;
    const watch = new AbortController();
    this.lifeWatch = watch;
    this.locks
      .request(name, { signal: watch.signal }, () => {
        // Aborted: the page ended this worker itself.
        if (!watch.signal.aborted && worker === this.worker)
          this.restore('The simulation worker stopped (it closed, crashed or ran out of memory).');
      })
      .catch(() => undefined);
  }

  private workerFailed(message: string): void {
    if (!this.started) {
      // A fresh worker would fail the same way: the next load tries again.
      this.stopWorker();
      this.broken = true;
      this.end(`The simulation worker could not start: ${message}.`);
      return;
    }
    this.restore(`The simulation worker failed: ${message}.`);
  }

  private send(message: ToWorker, transfer: Transferable[] = []): void {
    this.worker.postMessage(message, transfer);
  }

  private sendLoad(): void {
    if (!this.recipe) return;
    const request = ++this.request;
    this.pending.push({
      request,
      kind: 'load',
      run: this.run,
      sentAt: performance.now(),
      budgetMs: 0,
      target: 0,
      replay: false,
    });
    this.send({ ...this.recipe, request });
  }

  private sendAdvance(target: number, asked: number, replay: boolean): void {
    // A fresh worker's first advance past t = 0 (of a run, a replay or a step) runs its code cold.
    const budgetMs = this.coldWorker && target > 0 ? Math.max(asked, COLD_WORKER_BUDGET_MS) : asked;
    if (target > 0) this.coldWorker = false;
    const request = ++this.request;
    const recycled = replay ? [] : this.spent.splice(0, this.spent.length);
    this.pending.push({ request, kind: 'advance', run: this.run, sentAt: performance.now(), budgetMs, target, replay });
    const message: AdvanceMessage = { kind: 'advance', run: this.run, request, target, budgetMs, recycled };
    this.send(message, recycled);
  }

  private receive(message: FromWorker, name: string): void {
    this.lastHeard = performance.now();
    if (message.kind === 'ready') {
      this.started = true;
      if (message.lifeLock) this.watchLife(name);
      return;
    }
    if (message.request !== null) this.pending = this.pending.filter((work) => work.request > message.request!);
    this.armDeadline();
    if (message.run !== this.run) {
      if (message.kind === 'frame') this.recycle(message);
      return;
    }
    switch (message.kind) {
      case 'loaded':
        if (this.loadedShown) return;
        this.loadedShown = true;
        this.handlers.loaded(message.columns, message.companions);
        return;
      case 'frame':
        this.slowestMs = Math.max(this.slowestMs, message.computeMs);
        if (this.replay) {
          this.replayed(message);
          return;
        }
        for (const entry of this.interactions) if (entry.t === null && !entry.queued) entry.t = message.t;
        this.restoresWithoutProgress = 0;
        if (this.current) this.recycle(this.current);
        this.current = message;
        this.handlers.frame(message);
        return;
      case 'error':
        // After a failed load, the advance asked for with it fails too: the first reason is the one.
        if (this.over) return;
        this.over = true;
        this.replay = null;
        this.handlers.error(message.message);
        return;
      default:
        return unhandled(message);
    }
  }

  /** The page draws the newest frame; the one before it is free to go back to the worker. */
  private recycle(frame: Frame): void {
    if (frame.state.buffer.byteLength > 0) this.spent.push(frame.state.buffer as ArrayBuffer);
  }

  private armDeadline(): void {
    clearTimeout(this.deadlineTimer);
    const work = this.pending[0];
    // A load is bounded work; a replay is already the remedy. Only a step can run away.
    if (!work || work.request > this.urgentUpTo || work.kind !== 'advance' || (work.replay && work.run === this.run))
      return;
    const wait = this.deadline(work) - performance.now();
    this.deadlineTimer = setTimeout(() => this.checkDeadline(work), Math.max(0, wait));
  }

  /**
   * The frame of the current run may take as long as the longest one so far (a step can outlast
   * the budget); a frame of a replaced run only its budget, since replacing the worker costs little then.
   */
  private deadline(work: Pending): number {
    const allowed = work.run === this.run ? Math.max(work.budgetMs, this.slowestMs) : work.budgetMs;
    return Math.max(work.sentAt, this.lastHeard) + allowed + ANSWER_MARGIN_MS;
  }

  private checkDeadline(work: Pending): void {
    if (this.disposed || this.pending[0] !== work) return;
    const now = performance.now();
    if (now < this.deadline(work)) {
      this.armDeadline();
      return;
    }
    const took = now - Math.max(work.sentAt, this.lastHeard);
    const limit = work.run === this.run ? Math.max(work.budgetMs, this.slowestMs) : work.budgetMs;
    this.restore(
      `The simulation worker had been on one frame for ${seconds(took)}, longer than the ${Math.round(limit)} ms it may take, so it was replaced by a fresh one.`,
    );
  }

  /** Replaces the worker and brings a fresh one to where the page is. */
  private restore(reason: string): void {
    if (this.disposed) return;
    if (++this.restoresWithoutProgress > MAX_RESTORES) {
      this.giveUp(`${reason} It stopped again before the run could be restored, so the run ends here.`);
      return;
    }
    const lost = this.pending.filter((work) => work.kind === 'advance' && work.run === this.run && !work.replay);
    this.stopWorker();
    this.spawn();
    this.pending = [];
    clearTimeout(this.deadlineTimer);
    const resume = lost[lost.length - 1] ?? null;
    if (!this.recipe || this.over) {
      this.replay = null;
      this.handlers.notice(reason);
      return;
    }
    this.sendLoad();
    // Interactions the lost worker had not placed in time yet go to the fresh one after the replay.
    for (const entry of this.interactions) if (entry.t === null) entry.queued = true;
    if (this.current) {
      this.replay = { target: this.current.t, reached: Number.NEGATIVE_INFINITY, next: 0, reason, resume };
      this.handlers.notice(`${reason} It is replaying the run to ${simulated(this.current.t)}.`);
      this.continueReplay();
      return;
    }
    // Nothing of this run was shown yet: start it afresh, as it was asked for.
    this.replay = null;
    this.handlers.notice(`${reason.slice(0, -1)}, which started the run afresh.`);
    if (resume) this.sendAdvance(resume.target, resume.budgetMs, false);
    this.sendQueued(null);
  }

  /** Advances the fresh worker to the next logged interaction, applies it, and so on to the target. */
  private continueReplay(): void {
    const replay = this.replay!;
    for (;;) {
      const entry = this.interactions[replay.next];
      const stop = entry && entry.t !== null ? entry.t : replay.target;
      // The first advance always runs: it takes the t = 0 sample, as the original run did.
      if (replay.reached < stop || !Number.isFinite(replay.reached)) {
        this.sendAdvance(stop, REPLAY_BUDGET_MS, true);
        return;
      }
      if (!entry || entry.t === null) break;
      this.send({ kind: 'interact', run: this.run, action: entry.action });
      replay.next++;
    }
    this.replay = null;
    this.restoresWithoutProgress = 0;
    this.sendQueued(replay.target);
    // The frame the page was waiting for when the worker was lost.
    if (replay.resume) this.sendAdvance(replay.resume.target, replay.resume.budgetMs, false);
    this.handlers.notice(
      `${replay.reason} The run was restored at ${simulated(replay.target)} and goes on from there.`,
    );
  }

  private replayed(frame: Frame): void {
    const replay = this.replay!;
    // A complete advance is where the original run stood when it reached the same target.
    replay.reached = frame.cutShort && frame.status === 'running' ? frame.t : Math.max(frame.t, frame.target);
    this.recycle(frame);
    this.continueReplay();
  }

  /** Hands the queued interactions to the worker, which applies them at `t` (null: after the frame in flight). */
  private sendQueued(t: number | null): void {
    for (const entry of this.interactions) {
      if (!entry.queued) continue;
      entry.queued = false;
      entry.t = t;
      this.send({ kind: 'interact', run: this.run, action: entry.action });
    }
  }

  /** Ends the run with a message, and keeps a fresh worker ready for the next load. */
  private giveUp(message: string): void {
    this.stopWorker();
    this.spawn();
    this.end(message);
  }

  private end(message: string): void {
    this.over = true;
    this.replay = null;
    this.pending = [];
    clearTimeout(this.deadlineTimer);
    this.restoresWithoutProgress = 0;
    this.handlers.error(message);
  }
}

/** A message kind added to `FromWorker` but not handled above is a compile error here. */
function unhandled(message: never): never {
  throw new Error(`unknown message from the simulation worker: ${JSON.stringify(message)}`);
}
