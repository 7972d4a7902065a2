import type { EventRecord, Interaction, ParamValue, ParamValues, SolverSettings } from '../core/model';
import { conformParams, presetParams } from '../core/params';
import type { Frame } from '../engine/protocol';
import { pageSampling } from '../engine/sampling';
import { SimClient } from '../engine/simClient';
import type { ModelEntry } from '../models/registry';
import { Store } from '../store/store';
import type { LabState } from '../store/urlState';
import { SampleHistory } from './sampleHistory';
import { strings } from './strings';
import type { Theme } from './theme';

/** Wall time the worker may spend on one frame; the rest of the 16.7 ms frame is the page's. */
export const FRAME_BUDGET_MS = 10;
const HISTORY_ROWS = 20000;
/**
 * Wall time of one frame while the lab runs to a start time (t= in the link): longer than a frame
 * of play, since nothing is drawn on the way, so that little of the seek goes to messages.
 */
const SEEK_BUDGET_MS = 50;
/**
 * Events kept for the views (a fault and its clearing): the Poincaré maps keep their own points, so
 * a few thousand are enough. Trimmed back once twice that, so the copy is rare, not every frame.
 */
const MAX_EVENTS = 5000;
/** How long the pace (simulated over asked-for time) is measured over before it is reported. */
const PACE_WINDOW_MS = 1000;

/** What a lab announces; panels subscribe with `lab.on`. */
export interface LabEvents {
  /** A run was started (parameters or solver changed, a reset, a preset): its state is in the store. */
  restart: LabState;
  /** The reader asked to start again (the reset button, the r key); a restart follows. */
  reset: LabState;
  /** The worker told the columns of the new run: `lab.history` was replaced. */
  loaded: SampleHistory;
  frame: Frame;
  /** Messages for the reader (a rejected value, a failed worker); an empty list clears them. */
  messages: readonly string[];
  /** The run cannot go on (it failed or halted, or never started): why, in plain words. */
  stopped: string;
  /** Once an animation frame, after the lab has advanced its clock and asked for the next frame. */
  tick: number;
  /** Something the plots show changed outside the run (a probe moved, a sweep progressed). */
  invalidate: void;
  /** The share of the chosen speed the physics kept up with over the last second while playing (1: all of it). */
  pace: number;
  /** A run to a start time (`seek`) ended, paused, at this time: it got there, the run stopped, or the reader took over. */
  seeked: number;
}

type Listeners = { [K in keyof LabEvents]: Set<(value: LabEvents[K]) => void> };

/**
 * One simulation on a page: the store of its slow state (parameters, solver, speed, playing), the
 * worker client, the sample history and events of the current run, and the clock that paces it.
 * Panels and the view subscribe to it and drive it through its methods; `dispose()` stops the
 * worker and the animation loop and removes every listener a part registered through it.
 */
export class Lab {
  readonly store: Store<LabState>;
  readonly model: ModelEntry['model'];
  history: SampleHistory;
  events: EventRecord[] = [];
  /** Values of every column at t = 0 of the current run (for drift). */
  initial = new Map<string, number>();
  latest: Frame | null = null;
  /** Why the run ended without a frame that says so (a failed load or step, a worker that could not be restored). */
  private failure: string | null = null;
  /** Whether this run's advice (a stiff problem on an explicit method) has been shown. */
  private advised = false;
  /** The simulated time the page asks the worker to reach. */
  private clock = 0;
  /**
   * A pointer action on a paused run asked for a frame to show it while one was still on its way:
   * the next tick asks again, or the later actions of a quick stroke would show only at Play.
   */
  private frameOwed = false;
  private readonly client: SimClient;
  private readonly listeners: Listeners = {
    restart: new Set(),
    reset: new Set(),
    loaded: new Set(),
    frame: new Set(),
    messages: new Set(),
    stopped: new Set(),
    tick: new Set(),
    invalidate: new Set(),
    pace: new Set(),
    seeked: new Set(),
  };
  private readonly teardowns: (() => void)[] = [];
  private companionStart = 0;
  private companionValues: Float64Array | null = null;
  private animation = 0;
  private lastTick = 0;
  private paceWindowStart = 0;
  /** Simulated time that frames actually advanced in the current pace window. */
  private pacedSim = 0;
  private disposed = false;
  /** The time the lab is running to, paused, as fast as the worker can (`seek`); null when it is not. */
  private seekTarget: number | null = null;
  /** What the messages panel shows now, so that a part can add to it (`addMessages`). */
  private shownMessages: readonly string[] = [];
  /** Query parameters the page keeps in its link besides the lab's state (embed=1, origin=, show=). */
  private readonly extras: Record<string, string>;

  constructor(
    readonly entry: ModelEntry,
    state: LabState,
    readonly theme: Theme,
    linkExtras: Readonly<Record<string, string>> = {},
  ) {
    this.extras = { ...linkExtras };
    this.model = entry.model;
    this.store = new Store<LabState>(state);
    this.history = new SampleHistory(this.model.stateNames, 1);
    this.client = new SimClient({
      loaded: (columns, companions) => {
        const companionColumns = companions.flatMap((companion) => companion.columns);
        this.history = new SampleHistory([...columns, ...companionColumns], HISTORY_ROWS);
        this.companionStart = columns.length;
        this.companionValues = companionColumns.length > 0 ? new Float64Array(companionColumns.length) : null;
        this.emit('loaded', this.history);
      },
      frame: (frame) => this.receive(frame),
      error: (message) => {
        this.failure = this.latest
          ? strings.run.stoppedAt(this.latest.t.toFixed(3), message)
          : strings.run.couldNotStart(message);
        this.store.set({ playing: false });
        this.report([this.failure]);
        this.emit('stopped', this.failure);
      },
      notice: (message) => this.report([message]),
    });
  }

  get params(): ParamValues {
    return this.store.get().params;
  }

  get solver(): SolverSettings | null {
    return this.store.get().solver;
  }

  get playing(): boolean {
    return this.store.get().playing;
  }

  /** Query parameters the page keeps in its link besides the lab's state (embed=1, origin=, show=). */
  get linkExtras(): Readonly<Record<string, string>> {
    return this.extras;
  }

  /** Keeps `key=value` in the page's link from the next change of state on (a part's own key, such as origin=). */
  keepInLink(key: string, value: string): void {
    this.extras[key] = value;
  }

  /** Whether the lab is running to a start time (`seek`). */
  get seeking(): boolean {
    return this.seekTarget !== null;
  }

  /** Why the run cannot go on (it failed, halted or never started), or null while it can. */
  get stopReason(): string | null {
    if (this.failure) return this.failure;
    const latest = this.latest;
    return latest && latest.status !== 'running' ? (latest.message ?? strings.run.ended(latest.status)) : null;
  }

  /** What the worker is doing that the reader should see (restoring a run, a long frame), or null. */
  workerCondition(): string | null {
    return this.client.condition(performance.now());
  }

  /** The model's analysis of the current parameters (critical values, grid spacings). */
  analysis(): Record<string, unknown> {
    return this.model.analysis?.(this.params) ?? {};
  }

  /**
   * The newest frame's values of the run's own columns by name, but t: the state (where the columns
   * hold it), the observables and h_step, the numbers of a row of `simlab run` at that time.
   */
  currentValues(): Record<string, number> {
    const values: Record<string, number> = {};
    const latest = this.latest;
    if (!latest) return values;
    const columns = this.history.columns;
    const stateColumns = this.companionStart - 1 - latest.observables.length;
    for (let i = 0; i < stateColumns; i++) values[columns[1 + i]!] = latest.state[i]!;
    latest.observables.forEach((value, i) => (values[columns[1 + stateColumns + i]!] = value));
    return values;
  }

  /** The companion's values at the newest sample, if the model runs one beside the main run. */
  companion(): Float64Array | null {
    const values = this.companionValues;
    if (!values || this.history.length === 0) return values;
    for (let i = 0; i < values.length; i++)
      values[i] = this.history.at(this.history.length - 1, this.companionStart + i);
    return values;
  }

  on<K extends keyof LabEvents>(kind: K, listener: (value: LabEvents[K]) => void): () => void {
    const set = this.listeners[kind] as Set<(value: LabEvents[K]) => void>;
    set.add(listener);
    return () => set.delete(listener);
  }

  /** Calls `listener` with the store's state now and on every change, until `dispose()`. */
  watch(listener: (state: LabState, previous: LabState | null) => void): void {
    listener(this.store.get(), null);
    this.own(this.store.subscribe(listener));
  }

  /** Asks for every plot to be redrawn. */
  invalidatePlots(): void {
    this.emit('invalidate', undefined);
  }

  /** Adds a DOM listener that `dispose()` removes. */
  listen<T extends EventTarget>(
    target: T,
    type: string,
    handler: (event: Event) => void,
    options?: AddEventListenerOptions,
  ): void {
    target.addEventListener(type, handler, options);
    this.own(() => target.removeEventListener(type, handler, options));
  }

  /** Registers work for `dispose()` (a pool to cancel, an observer to disconnect). */
  own(teardown: () => void): void {
    this.teardowns.push(teardown);
  }

  /** Starts the first run and the animation loop. */
  start(): void {
    this.restart();
    this.lastTick = performance.now();
    this.paceWindowStart = this.lastTick;
    this.animation = requestAnimationFrame(this.tick);
  }

  /** Starts the run again from t = 0 with the store's parameters and solver. */
  restart(): void {
    this.endSeek();
    const state = this.store.get();
    this.initial = new Map();
    this.events = [];
    this.latest = null;
    this.frameOwed = false;
    this.failure = null;
    this.advised = false;
    this.clock = 0;
    this.emit('restart', state);
    this.client.load(this.model.id, state.params, state.solver, pageSampling(this.model, state.params));
    this.client.requestFrame(0, FRAME_BUDGET_MS);
  }

  /** Starts again from t = 0 at the reader's request: what the controls show goes back to the run's settings. */
  reset(): void {
    this.emit('reset', this.store.get());
    this.restart();
  }

  /** Sets one parameter and restarts; refused (with the model's reason) if it conflicts with the others. */
  setParam(name: string, value: ParamValue): boolean {
    return this.setParams({ [name]: value });
  }

  /** Why these values may not be set over the current ones (the model's reason), or null. */
  conflict(values: Readonly<ParamValues>): string | null {
    return this.model.checkParams?.(conformParams(this.model, { ...this.params, ...values })) ?? null;
  }

  /** Sets several parameters at once (a dragged body's position) and restarts; refused as `setParam` is. */
  setParams(values: Readonly<ParamValues>): boolean {
    const params = conformParams(this.model, { ...this.params, ...values });
    const conflict = this.conflict(values);
    if (conflict) {
      this.report([conflict]);
      return false;
    }
    this.report([]);
    this.store.set({ params });
    this.restart();
    return true;
  }

  applyPreset(name: string): void {
    const preset = this.model.presets.find((p) => p.name === name);
    if (!preset) return;
    this.report([]);
    this.store.set({ params: presetParams(this.model, preset) });
    this.restart();
  }

  setSolver(solver: SolverSettings): void {
    this.report([]);
    this.store.set({ solver });
    this.restart();
  }

  setSpeed(speed: number): void {
    this.store.set({ speed });
  }

  /**
   * Runs, paused, to the simulated time `t` as fast as the worker can (no frame is drawn on the way
   * but the newest at each animation frame), then stays paused there; `seeked` tells where it ended.
   * The run does not depend on how time is sliced, so the state at `t` is the command line's
   * `simlab run --t-end t`. Play, Step or a restart end the seek where it is.
   */
  seek(t: number): void {
    this.seekTarget = t;
    this.store.set({ playing: false });
    this.client.requestFrame(t, SEEK_BUDGET_MS);
  }

  /** Ends a seek where it is, paused (its time was up, or the reader took over). */
  endSeek(): void {
    if (this.seekTarget === null) return;
    this.seekTarget = null;
    this.clock = this.latest?.t ?? 0;
    this.emit('seeked', this.clock);
  }

  /** A run that has stopped stays paused, and a table has no clock to play. A pause needs the worker's answer soon: it must not be stuck. */
  setPlaying(playing: boolean): void {
    if (playing) this.endSeek();
    if (playing && (this.stopReason !== null || this.model.kind === 'table')) return;
    if (!playing) this.client.needAnswer();
    this.store.set({ playing });
  }

  togglePlaying(): void {
    this.setPlaying(!this.playing);
  }

  /** Pauses and advances one frame's worth of simulated time. */
  step(): void {
    this.endSeek();
    this.setPlaying(false);
    const latest = this.latest;
    if (!latest || latest.status !== 'running') return;
    const speed = this.store.get().speed;
    this.clock = latest.t + (Number.isFinite(speed) ? speed / 60 : this.model.defaults.every);
    this.client.requestFrame(this.clock, FRAME_BUDGET_MS);
  }

  /** Sends a pointer action to the run; paused, it asks for a frame at once so the change shows. */
  interact(action: Interaction): void {
    this.client.interact(action);
    if (!this.playing && this.latest) this.frameOwed = !this.client.requestFrame(this.latest.t, FRAME_BUDGET_MS);
  }

  /** Hook for the export panel: the pointer actions that changed the current run, and when (see SimClient). */
  interactionLog(): ReturnType<SimClient['interactionLog']> {
    return this.client.interactionLog();
  }

  report(messages: readonly string[]): void {
    this.shownMessages = messages;
    this.emit('messages', messages);
  }

  /** Adds messages to those shown, instead of replacing them (a part's own link keys, read after the page's). */
  addMessages(messages: readonly string[]): void {
    if (messages.length > 0) this.report([...this.shownMessages, ...messages]);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelAnimationFrame(this.animation);
    this.client.dispose();
    for (const teardown of this.teardowns.splice(0).reverse()) teardown();
    for (const set of Object.values(this.listeners)) set.clear();
  }

  private emit<K extends keyof LabEvents>(kind: K, value: LabEvents[K]): void {
    for (const listener of this.listeners[kind] as Set<(value: LabEvents[K]) => void>) listener(value);
  }

  private receive(frame: Frame): void {
    if (this.initial.size === 0 && frame.samples.length > 0)
      this.history.columns.forEach((name, i) => this.initial.set(name, frame.samples[i]!));
    if (this.latest) this.pacedSim += Math.max(0, frame.t - this.latest.t);
    this.latest = frame;
    this.history.push(frame.samples, frame.sampleWidth);
    if (frame.events.length > 0) {
      this.events.push(...frame.events);
      if (this.events.length > 2 * MAX_EVENTS) this.events = this.events.slice(-MAX_EVENTS);
    }
    // The clock slows rather than the physics degrading: a frame cut short by its budget sets it back.
    if (frame.cutShort) this.clock = frame.t;
    // A stiff problem on an explicit method is slow for a reason the reader can fix: said once a run.
    if (frame.cutShort && frame.advice && !this.advised) {
      this.advised = true;
      // Beside what is shown, not over it: a value just refused must stay named.
      this.addMessages([strings.run.advice(frame.advice)]);
    }
    const stopped = frame.status !== 'running';
    if (stopped) this.setPlaying(false);
    this.emit('frame', frame);
    if (stopped) this.emit('stopped', this.stopReason!);
    if (this.seekTarget !== null) this.continueSeek(frame);
  }

  /** The next frame of a seek, at once rather than at the next animation frame; or its end. */
  private continueSeek(frame: Frame): void {
    const target = this.seekTarget!;
    // A field model's steps may end short of the target: a complete frame is as near as its steps come.
    const arrived = frame.status !== 'running' || (!frame.cutShort && frame.target === target) || frame.t >= target;
    if (arrived) this.endSeek();
    else this.client.requestFrame(target, SEEK_BUDGET_MS);
  }

  private readonly tick = (now: number): void => {
    const elapsed = Math.min(0.1, (now - this.lastTick) / 1000);
    this.lastTick = now;
    const { speed, playing } = this.store.get();
    const running = playing && this.latest !== null && this.latest.status === 'running';
    if (running) {
      this.clock += speed * elapsed;
      this.client.requestFrame(this.clock, FRAME_BUDGET_MS);
    } else if (this.frameOwed && this.latest)
      this.frameOwed = !this.client.requestFrame(this.latest.t, FRAME_BUDGET_MS);
    if (now - this.paceWindowStart > PACE_WINDOW_MS) {
      const pace =
        running && Number.isFinite(speed) ? this.pacedSim / (speed * ((now - this.paceWindowStart) / 1000)) : 1;
      this.paceWindowStart = now;
      this.pacedSim = 0;
      this.emit('pace', pace);
    }
    this.emit('tick', now);
    this.animation = requestAnimationFrame(this.tick);
  };
}
