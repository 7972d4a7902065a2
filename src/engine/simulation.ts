import type {
  CrossingEvent,
  EventRecord,
  InvariantDrift,
  Modes,
  OdeModel,
  OdeSystem,
  ParamValues,
  RunStatus,
  SampleSink,
  SimulationRun,
  SolverSettings,
  ReportedEvent,
  TimeEvent,
} from '../core/model';
import { observableNamesOf, stateNamesOf } from '../core/model';
import { LastFinite, allFinite, firstNonFinite, formatTime, stoppedAt } from './finite';
import { InvariantTracker } from './invariantTracker';
import { type Sampling, sampleTime } from './sampling';
import { crosses, cubicAt, cubicCriticalPoints, locateRoot } from '../solvers/events';
import { findMethod, methodTable } from '../solvers/methods';
import { type Stepper, type StepperProblem, type StepperStats, stepperStats } from '../solvers/stepper';

/** What a stiff run's message tells the user to use instead: the implicit methods of the table, or auto. */
const STIFF_REMEDY = `use an implicit method (${methodTable
  .filter((method) => method.formulation === 'implicit')
  .map((method) => method.name)
  .join(' or ')}), or auto`;

export interface SimulationOptions {
  readonly solver: SolverSettings;
  /** Output sampling interval; samples fall on exact multiples of it. 0 = no samples. */
  readonly every: number;
  /** Log-spaced samples instead, this many a decade from `every` on (see sampling.ts); 0 or none: linear. */
  readonly perDecade?: number;
  /** The integration never steps past this time. */
  readonly tEnd?: number;
  /** Put the whole state in the output columns even when the model keeps them compact. */
  readonly fullState?: boolean;
}

const NO_STATE = new Float64Array(0);

/** The event `auto` reports where it takes its implicit method. */
export const STIFF_EVENT = 'stiff';

/** Steps of a stiff run within one sample interval beyond which an explicit method counts as crawling. */
export const CRAWL_STEPS = 5000;

/**
 * Steps still to go to the end time, at the step a stiff run is held to, beyond which an explicit
 * method counts as crawling however cheap each sample is (Robertson's network to t = 1e5 at its
 * limit of 3e-4 s: 3e8 steps), and stops at once. Well above what a mildly stiff run takes that
 * finishes in seconds (the motor at L = 0.01 H to 1e4 s on DOPRI5: 3e6 steps, 2.4 s).
 */
export const CRAWL_REMAINING = 20_000_000;

/** The last column of every ODE run: the size (s) of the solver step whose dense output gave the sample. */
export const STEP_SIZE_COLUMN = 'h_step';

/** Jumps closer together than this (relative to t) count as one accumulation (Zeno) streak. */
const ZENO_SPACING = 1e-9;
const ZENO_STREAK = 50;
/** Work between two looks at the clock, when there is a deadline (ms), and the most steps between two. */
const CLOCK_INTERVAL_MS = 0.05;
const MAX_CLOCK_STRIDE = 16;
/** Samples sent between two looks at the clock, when one step holds many of them. */
const SAMPLES_BETWEEN_CLOCKS = 16;

/**
 * A model, its parameters and a solver: advances in time, samples output at exact times from the
 * dense output, locates crossing events, lands on time events, applies impacts and mode switches
 * and tracks the drift of the invariants. The stepper runs ahead freely; what is reported (state,
 * modes, samples, events) never passes the requested time, so the trajectory does not depend on
 * how the caller slices time.
 *
 * Modes are right-continuous: a sample or report exactly at a switching time sees the new modes
 * (the state there is the one before a jump, as for impacts).
 */
export class Simulation implements SimulationRun {
  readonly system: OdeSystem;
  readonly stepper: Stepper;
  readonly columns: readonly string[];
  readonly state: Float64Array;
  /** The modes at the reported time `t`. */
  readonly modes: Modes;
  /** The values after the state in a sample row: the model's observables, then `h_step`. */
  readonly observables: Float64Array;
  readonly drift: readonly InvariantDrift[];
  t: number;
  status: RunStatus = 'running';
  message: string | null = null;

  private readonly events: readonly CrossingEvent[];
  /** Time events after the start, in time order (equal times in declaration order). */
  private readonly timeEvents: readonly TimeEvent[];
  private nextTimeEvent = 0;
  /** The modes the stepper integrates with: those of the current segment, up to `segmentEnd`. */
  private readonly stepperModes: Modes;
  /** The modes after the pending jump, taking over when the integration restarts. */
  private readonly jumpModes: Modes;
  private readonly eventBefore: Float64Array;
  private readonly eventAfter: Float64Array;
  private readonly candidateOffsets: Float64Array;
  private readonly candidateEvents: Int32Array;
  private readonly probe: Float64Array;
  /** What a sample reports as its state: the probe, or nothing when the columns are compact. */
  private readonly sampleState: Float64Array;
  /** The model's part of `observables` (a view on it), which `observe` writes. */
  private readonly modelObservables: Float64Array;
  /** Where `h_step` sits in `observables`. */
  private readonly stepSizeIndex: number;
  /**
   * The last accepted step's size, kept over a restart (which zeroes the stepper's): a sample or
   * report at a jump's time belongs to the step that ended there. 0 until the first step.
   */
  private stepSize = 0;
  private readonly pending: EventRecord[] = [];
  private readonly invariants: InvariantTracker;
  private readonly lastFinite: LastFinite;
  private readonly every: number;
  private readonly sampling: Sampling;
  private readonly t0: number;
  private readonly tEnd: number;
  private readonly critical = new Float64Array(2);
  private sampleIndex = 0;
  /** The sample interval being filled, and the stepper's step count when it began (`crawlsStiff`). */
  private crawlSample = -1;
  private crawlSteps = 0;
  private readonly method: string;
  private switchReported = false;
  private segmentEnd: number;
  private jumpPending = false;
  private readonly jumpState: Float64Array;
  private haltPending: string | null = null;
  private lastJumpTime = Number.NEGATIVE_INFINITY;
  private jumpStreak = 0;

  constructor(
    readonly model: OdeModel,
    readonly params: ParamValues,
    options: SimulationOptions,
  ) {
    const system = model.create(params);
    this.system = system;
    const y0 = system.initialState();
    const n = y0.length;
    this.t0 = 0;
    const modeSpecs = system.modes ?? [];
    this.stepperModes = Int32Array.from(modeSpecs, (mode) => mode.initial);
    this.jumpModes = Int32Array.from(this.stepperModes);
    this.modes = Int32Array.from(this.stepperModes);
    const modes = this.stepperModes;
    const { derivative, jacobian } = system;
    const problem: StepperProblem = {
      n,
      derivative: (t, y, dydt) => derivative(t, y, dydt, modes),
      ...(jacobian ? { jacobian: (t: number, y: Float64Array, out: Float64Array) => jacobian(t, y, out, modes) } : {}),
      ...(system.maxStep !== undefined ? { maxStep: system.maxStep } : {}),
    };
    this.stepper = findMethod(options.solver.method).create(problem, options.solver);
    this.method = options.solver.method;
    const timeEvents = [...(system.timeEvents ?? [])].sort((a, b) => a.time - b.time);
    // Switches at or before the start set up the initial modes (and state): nothing to record.
    for (const event of timeEvents) if (event.time <= this.t0) event.apply(this.t0, y0, modes);
    this.timeEvents = timeEvents.filter((event) => event.time > this.t0);
    this.modes.set(modes);
    this.t = 0;
    this.every = options.every;
    this.sampling = { every: options.every, perDecade: options.perDecade ?? 0 };
    this.tEnd = options.tEnd ?? Number.POSITIVE_INFINITY;
    this.probe = new Float64Array(n);
    const stateInColumns = !model.compactColumns || options.fullState === true;
    const stateNames = stateInColumns ? stateNamesOf(model, params) : [];
    const observableNames = observableNamesOf(model, params);
    if (stateInColumns && stateNames.length !== n)
      throw new Error(`${model.id}: ${stateNames.length} state names for a state of ${n} values`);
    this.columns = ['t', ...stateNames, ...observableNames, STEP_SIZE_COLUMN];
    this.sampleState = stateInColumns ? this.probe : NO_STATE;
    this.state = new Float64Array(n);
    this.jumpState = new Float64Array(n);
    this.stepSizeIndex = observableNames.length;
    this.observables = new Float64Array(this.stepSizeIndex + 1);
    this.modelObservables = this.observables.subarray(0, this.stepSizeIndex);
    this.events = this.system.events;
    this.eventBefore = new Float64Array(this.events.length);
    this.eventAfter = new Float64Array(this.events.length);
    // At most three monotonic pieces of each event's cubic per step.
    this.candidateOffsets = new Float64Array(this.events.length * 3);
    this.candidateEvents = new Int32Array(this.events.length * 3);

    this.stepper.reset(this.t0, y0);
    this.segmentEnd = this.t0;
    this.state.set(y0);
    system.observe(this.t0, y0, this.modelObservables, this.modes);
    this.invariants = new InvariantTracker(model, params);
    this.invariants.rebase(this.observables);
    this.drift = this.invariants.entries;
    this.lastFinite = new LastFinite(n, this.observables.length, this.modes.length);
    this.evaluateEvents(this.t0, y0, this.eventBefore);
    if (allFinite(y0) && allFinite(this.observables))
      this.lastFinite.keep(this.t0, this.observables, this.state, this.modes);
    else
      this.fail(
        `${this.nonFiniteName(this.state, this.observables)} is not finite at the start, t = ${formatTime(this.t0)} s`,
      );
  }

  /**
   * Advances the reported time to `target` (or to where the run halts), sending each sample due on
   * the way to `sink`. With a `deadline` (performance.now() value), returns early when time is up;
   * the reported time then lags the target and the caller's clock should slow down.
   */
  advanceTo(target: number, sink?: SampleSink, deadline?: number): boolean {
    if (this.status !== 'running') return true;
    const goal = Math.min(target, this.tEnd);
    // Reading the clock costs about as much as a small step: look every step while steps are
    // slow (100,000 oscillators), every few when they are fast, and only after a first step, so
    // that every call makes progress.
    let clockStride = 1;
    let clockCountdown = 2;
    let lastClock = deadline === undefined ? 0 : performance.now();
    for (;;) {
      if (this.every > 0 && !this.emitSamples(Math.min(this.segmentEnd, goal), sink, deadline)) {
        // Out of time inside one long step (a structure at rest steps 10⁴ s at a time): stop at the last sample sent.
        this.report(sampleTime(this.sampleIndex - 1, this.sampling));
        return this.status !== 'running';
      }
      if (this.status !== 'running') return true;
      if (this.segmentEnd >= goal) {
        this.report(goal);
        return true;
      }
      if (this.haltPending !== null) {
        this.report(this.segmentEnd);
        if (this.status === 'running') {
          this.status = 'halted';
          this.message = this.haltPending;
        }
        return true;
      }
      if (deadline !== undefined && --clockCountdown === 0) {
        const now = performance.now();
        if (now > deadline) {
          this.report(this.segmentEnd);
          return this.status !== 'running';
        }
        clockStride =
          now - lastClock < CLOCK_INTERVAL_MS
            ? Math.min(2 * clockStride, MAX_CLOCK_STRIDE)
            : Math.max(1, clockStride >> 1);
        clockCountdown = clockStride;
        lastClock = now;
      }
      if (this.jumpPending) {
        this.jumpPending = false;
        this.stepperModes.set(this.jumpModes);
        this.stepper.restart(this.segmentEnd, this.jumpState);
        this.evaluateEvents(this.segmentEnd, this.jumpState, this.eventBefore);
      }
      // A crossing may have restarted the integration right on the next switching time.
      if (!this.timeEventDue()) {
        // Steps never shorten to land on tEnd, only on time events: a run to tEnd is then the start of
        // the run to any later time, sample for sample, and the page (which has no end) matches it.
        const bound =
          this.nextTimeEvent < this.timeEvents.length
            ? this.timeEvents[this.nextTimeEvent]!.time
            : Number.POSITIVE_INFINITY;
        if (!this.stepper.step(bound)) {
          // The stepper keeps its last accepted step, whose state is finite.
          this.report(this.stepper.t);
          if (this.status === 'running')
            this.fail(`${this.stepper.failure ?? 'the solver stopped'}: ${stoppedAt(this.t)}`);
          return true;
        }
        if (this.crawlsStiff()) {
          this.report(this.stepper.t);
          if (this.status === 'running') this.fail(`${this.stiffness()}: ${stoppedAt(this.t)}`);
          return true;
        }
        this.reportSwitch();
        this.segmentEnd = this.stepper.t;
        this.stepSize = this.stepper.hLast;
        if (this.events.length > 0) this.detectEvents();
      }
      if (!this.jumpPending && this.haltPending === null && this.timeEventDue()) this.applyTimeEvents();
    }
  }

  /**
   * Whether the integration stands on the next time event: landing on it may leave an ulp either
   * side, and one nearer ahead than the shortest step a stepper takes (16 ε·max(1, |t|)) cannot be
   * stepped to at all (a fault at t = 1e-131 s), so it happens here.
   */
  private timeEventDue(): boolean {
    if (this.nextTimeEvent >= this.timeEvents.length) return false;
    const time = this.timeEvents[this.nextTimeEvent]!.time;
    const t = this.stepper.t;
    return (
      t >= time - 4 * Number.EPSILON * Math.abs(time) || time - t <= 16 * Number.EPSILON * Math.max(1, Math.abs(t))
    );
  }

  /** Applies every time event due now, as one jump: the integration restarts from their combined effect. */
  private applyTimeEvents(): void {
    const time = this.timeEvents[this.nextTimeEvent]!.time;
    // At or just short of the event the state there is the step's end, to within what a step resolves.
    if (time >= this.stepper.t) this.jumpState.set(this.stepper.y);
    else this.stepper.denseAt(time, this.jumpState);
    this.jumpModes.set(this.stepperModes);
    for (
      ;
      this.nextTimeEvent < this.timeEvents.length && this.timeEvents[this.nextTimeEvent]!.time === time;
      this.nextTimeEvent++
    ) {
      const event = this.timeEvents[this.nextTimeEvent]!;
      const reason = event.apply(time, this.jumpState, this.jumpModes);
      this.pending.push(this.record(event, time, this.jumpState, this.jumpModes));
      if (reason !== null && this.haltPending === null) this.haltPending = reason;
    }
    this.segmentEnd = time;
    this.jumpPending = true;
  }

  /**
   * Whether an explicit method crawls on a stiff problem: its step is held at its stability limit
   * (the stepper's stiffness test) and one sample interval has cost more than CRAWL_STEPS steps, or
   * the end time is more than CRAWL_REMAINING steps away. A mildly stiff system (a motor's
   * electrical time constant) passes: its samples stay cheap and its run ends in seconds.
   */
  private crawlsStiff(): boolean {
    if (this.sampleIndex !== this.crawlSample) {
      this.crawlSample = this.sampleIndex;
      this.crawlSteps = this.stepper.steps;
      return false;
    }
    if ((this.stepper.stiffAt ?? null) === null) return false;
    return this.stepper.steps - this.crawlSteps > CRAWL_STEPS || this.stepsToEnd() > CRAWL_REMAINING;
  }

  /** The steps still to go to the end time at the last step's size (none without an end: the page). */
  private stepsToEnd(): number {
    return Number.isFinite(this.tEnd) ? (this.tEnd - this.stepper.t) / this.stepper.hLast : 0;
  }

  /**
   * `auto`'s switch to its implicit method, once, as the event `stiff` at the switch (the start of
   * the step just taken, so before any event inside it), with the explicit step's h·|λ| and limit.
   */
  private reportSwitch(): void {
    const switched = this.stepper.switched ?? null;
    if (switched === null || this.switchReported) return;
    this.switchReported = true;
    this.pending.push({
      name: STIFF_EVENT,
      t: switched.t,
      values: { h_lambda: switched.hLambda, limit: switched.limit },
    });
  }

  /** An explicit method held at its stability limit: the run goes on, but the implicit method is the one to use. */
  get advice(): string | null {
    const since = this.stepper.stiffAt ?? null;
    if (since === null || this.status !== 'running') return null;
    return `the problem is stiff for ${this.method}: from t = ${Number(since.toPrecision(6))} s its step has been held at the method's stability limit; ${STIFF_REMEDY}`;
  }

  /** The length of the sample interval being filled: from the last sample sent to the next due. */
  private fillingInterval(): number {
    const next = Math.max(1, this.sampleIndex);
    return sampleTime(next, this.sampling) - sampleTime(next - 1, this.sampling);
  }

  /** Why a crawling stiff run stops, with the method to use instead. */
  private stiffness(): string {
    const from = Number(this.stepper.stiffAt!.toPrecision(6));
    const cost =
      this.stepsToEnd() > CRAWL_REMAINING
        ? `reaching t = ${formatTime(this.tEnd)} s would take about ${Number(this.stepsToEnd().toPrecision(2))} more steps`
        : `one sample interval (${formatTime(this.fillingInterval())} s) took more than ${CRAWL_STEPS} steps`;
    return `the problem is stiff for ${this.method}: from t = ${from} s its step has been held at the method's stability limit, and ${cost}; ${STIFF_REMEDY}`;
  }

  /** Events reported since the last call, in time order. */
  drainEvents(): EventRecord[] {
    return this.pending.splice(0, this.pending.length);
  }

  get stats(): StepperStats {
    return stepperStats(this.stepper);
  }

  /** The modes at a reported time: those after the pending switch when it happens right then. */
  private modesAt(time: number): Modes {
    return this.jumpPending && time === this.segmentEnd ? this.jumpModes : this.stepperModes;
  }

  /** Brings the reported state, modes, observables and drift to `time`, or fails where they stop being finite. */
  private report(time: number): void {
    if (time === this.stepper.t && !this.jumpPending) this.state.set(this.stepper.y);
    else this.stepper.denseAt(time, this.state);
    this.modes.set(this.modesAt(time));
    this.system.observe(time, this.state, this.modelObservables, this.modes);
    this.observables[this.stepSizeIndex] = this.stepSize;
    if (!this.finiteAt(time, this.state, this.observables)) return;
    this.t = time;
    this.invariants.update(this.observables);
    this.lastFinite.keep(time, this.observables, this.state, this.modes);
  }

  /**
   * Sends the samples due up to `limit`; none with a non-finite value: the run fails there instead.
   * None before the first step, whose size the sample at the start reports. With a `deadline`, it
   * looks at the clock every few samples and returns false, with at least one sample sent, when
   * time is up before the last.
   */
  private emitSamples(limit: number, sink: SampleSink | undefined, deadline: number | undefined): boolean {
    if (this.stepSize === 0) return true;
    for (let sent = 1; ; sent++) {
      const time = sampleTime(this.sampleIndex, this.sampling);
      if (time > limit) return true;
      this.stepper.denseAt(time, this.probe);
      const modes = this.modesAt(time);
      this.system.observe(time, this.probe, this.modelObservables, modes);
      this.observables[this.stepSizeIndex] = this.stepSize;
      if (!this.finiteAt(time, this.probe, this.observables)) return true;
      this.invariants.update(this.observables);
      this.lastFinite.keep(time, this.observables, this.probe, modes);
      sink?.(time, this.sampleState, this.observables);
      this.sampleIndex++;
      if (deadline !== undefined && sent % SAMPLES_BETWEEN_CLOCKS === 0 && performance.now() > deadline) return false;
    }
  }

  /**
   * Whether the state and observables at `time` are all finite. If not, the run fails, naming the
   * first bad value, and goes back to its last finite values: its end is a state it really had.
   */
  private finiteAt(time: number, state: Float64Array, observables: Float64Array): boolean {
    if (allFinite(state) && allFinite(observables)) return true;
    const reason = `${this.nonFiniteName(state, observables)} became non-finite at t = ${formatTime(time)} s`;
    const last = this.lastFinite;
    this.t = last.t;
    this.state.set(last.state);
    this.observables.set(last.observables);
    this.modes.set(last.modes);
    this.fail(`${reason}: ${stoppedAt(last.t)}`);
    return false;
  }

  /** The name of the first non-finite value: a state variable, else an observable. */
  private nonFiniteName(state: Float64Array, observables: Float64Array): string {
    const index = firstNonFinite(state);
    if (index >= 0) return stateNamesOf(this.model, this.params)[index] ?? `y[${index}]`;
    return observableNamesOf(this.model, this.params)[firstNonFinite(observables)] ?? 'an observable';
  }

  private evaluateEvents(t: number, y: Float64Array, out: Float64Array): void {
    for (let e = 0; e < this.events.length; e++) out[e] = this.events[e]!.value(t, y, this.stepperModes);
  }

  /**
   * Finds the crossings inside the accepted step and handles them in time order. Each event
   * function is modelled over the step by its cubic Hermite (its values and slopes at both ends,
   * the slopes by a directional difference along f), which shows a dip below zero and back even
   * when both ends have the same sign. The cubic is monotonic between its critical points, so
   * those pieces bracket every sign change it has; each is confirmed and located on the method's
   * own dense output (for DOP853 that costs three evaluations, paid only on such steps).
   */
  private detectEvents(): void {
    const { stepper, events, eventBefore, eventAfter } = this;
    const start = stepper.tOld;
    const h = stepper.t - start;
    let count = 0;
    for (let e = 0; e < events.length; e++) {
      const event = events[e]!;
      const g0 = eventBefore[e]!;
      const g1 = event.value(stepper.t, stepper.y, this.stepperModes);
      eventAfter[e] = g1;
      eventBefore[e] = g1;
      const d0 = this.scaledSlope(event, start, stepper.yOld, stepper.slopeAtStart, g0, h);
      const d1 = this.scaledSlope(event, stepper.t, stepper.y, stepper.slopeAtEnd, g1, h);
      const pieces = cubicCriticalPoints(g0, d0, g1, d1, this.critical);
      let xa = 0;
      let pa = g0;
      for (let piece = 0; piece <= pieces; piece++) {
        const xb = piece < pieces ? this.critical[piece]! : 1;
        const pb = piece < pieces ? cubicAt(g0, d0, g1, d1, xb) : g1;
        if (crosses(pa, pb, event.direction)) {
          const ga = xa === 0 ? g0 : this.accurateValue(event, xa * h);
          const gb = xb === 1 ? g1 : this.accurateValue(event, xb * h);
          if (crosses(ga, gb, event.direction)) {
            // Offsets carry ~16 digits of the step: locate to a few ulps of h, far below 1e-12 s.
            const tolerance = 4 * Number.EPSILON * h;
            this.candidateOffsets[count] = locateRoot(
              (tau) => this.accurateValue(event, tau),
              xa * h,
              ga,
              xb * h,
              gb,
              tolerance,
            );
            this.candidateEvents[count] = e;
            count++;
          }
        }
        xa = xb;
        pa = pb;
      }
    }
    if (count === 0) return;
    // Insertion sort by time: there are only a few candidates.
    for (let i = 1; i < count; i++) {
      const offset = this.candidateOffsets[i]!;
      const event = this.candidateEvents[i]!;
      let j = i - 1;
      for (; j >= 0 && this.candidateOffsets[j]! > offset; j--) {
        this.candidateOffsets[j + 1] = this.candidateOffsets[j]!;
        this.candidateEvents[j + 1] = this.candidateEvents[j]!;
      }
      this.candidateOffsets[j + 1] = offset;
      this.candidateEvents[j + 1] = event;
    }
    for (let i = 0; i < count; i++) {
      const offset = this.candidateOffsets[i]!;
      const time = start + offset;
      const event = events[this.candidateEvents[i]!]!;
      stepper.denseAtOffset(offset, this.jumpState);
      if (event.action === 'record') {
        this.pending.push(this.record(event, time, this.jumpState, this.stepperModes));
        continue;
      }
      this.segmentEnd = time;
      if (event.action === 'stop') {
        this.pending.push(this.record(event, time, this.jumpState, this.stepperModes));
        this.haltPending = `stopped at the ${event.name} event, t = ${time}`;
        return;
      }
      this.jumpModes.set(this.stepperModes);
      const reason = event.apply ? event.apply(time, this.jumpState, this.jumpModes) : null;
      this.pending.push(this.record(event, time, this.jumpState, this.jumpModes));
      this.jumpStreak = time - this.lastJumpTime < ZENO_SPACING * Math.max(1, Math.abs(time)) ? this.jumpStreak + 1 : 0;
      this.lastJumpTime = time;
      if (reason !== null) this.haltPending = reason;
      else if (this.jumpStreak >= ZENO_STREAK)
        this.haltPending = `${event.name} events accumulate at t = ${Number(time.toPrecision(12))} s (Zeno behaviour): the run stops there`;
      this.jumpPending = true;
      return;
    }
  }

  /** h·dg/dt at (t, y) by a forward difference along the slope f. */
  private scaledSlope(event: CrossingEvent, t: number, y: Float64Array, f: Float64Array, g: number, h: number): number {
    const delta = 1e-7 * h;
    const probe = this.probe;
    for (let i = 0; i < probe.length; i++) probe[i] = y[i]! + delta * f[i]!;
    return ((event.value(t + delta, probe, this.stepperModes) - g) / delta) * h;
  }

  /** The event function on the method's own dense output, at an offset from the step start. */
  private accurateValue(event: CrossingEvent, offset: number): number {
    this.stepper.denseAtOffset(offset, this.probe);
    return event.value(this.stepper.tOld + offset, this.probe, this.stepperModes);
  }

  private record(event: ReportedEvent, t: number, y: Float64Array, modes: Modes): EventRecord {
    const out = new Float64Array(event.valueNames.length);
    event.values(t, y, out, modes);
    const values: Record<string, number> = {};
    event.valueNames.forEach((name, i) => (values[name] = out[i]!));
    return { name: event.name, t, values };
  }

  private fail(message: string): void {
    this.status = 'failed';
    this.message = message;
  }
}
