import {
  type EventRecord,
  type FieldModel,
  type FieldSystem,
  type Interaction,
  type InvariantDrift,
  type ParamValues,
  type RunStatus,
  STEP_ABORTED,
  type SampleSink,
  type SimulationRun,
  timeUnitOf,
} from '../core/model';
import { LastFinite, allFinite, formatTime, stoppedAt } from './finite';
import { InvariantTracker } from './invariantTracker';
import { type Sampling, sampleTime } from './sampling';

export interface FieldSimulationOptions {
  /** Output sampling interval; samples fall on exact multiples of it. 0 = no samples. */
  readonly every: number;
  /** Log-spaced samples instead, this many a decade from `every` on (see sampling.ts); 0 or none: linear. */
  readonly perDecade?: number;
  /** The last step is shortened to end exactly here. */
  readonly tEnd?: number;
}

/** Field runs tabulate t and the observables; the state is what the view draws. */
const NO_STATE = new Float64Array(0);

/** Step ends and sample times within this relative distance count as the same time. */
const TIME_SLACK = 1e-12;
/** A remainder before tEnd shorter than this fraction of a step is not worth a step. */
const NEGLIGIBLE_STEP = 1e-9;

/**
 * The fixed-step driver of field models. The model steps its state; the driver decides the
 * steps, samples the observables at exact multiples of `every` (interpolated linearly between
 * the two step ends around each sample, since a field step has no dense output), tracks the
 * invariants' drift, keeps to the caller's deadline and lands the last step on tEnd. The state is
 * checked after every step and the observables wherever they are computed: a run whose numbers
 * stop being finite ends as failed, never reports them as a sample, and reports as its end the
 * last observables that were finite (the state, stepped in place, cannot go back).
 * Observables may cost a sweep of the field, so they are computed only around sample times and
 * where the run reports.
 */
export class FieldSimulation implements SimulationRun {
  readonly columns: readonly string[];
  readonly observables: Float64Array;
  readonly drift: readonly InvariantDrift[];
  t = 0;
  status: RunStatus = 'running';
  message: string | null = null;
  readonly dt: number;

  private readonly invariants: InvariantTracker;
  private readonly lastFinite: LastFinite;
  /** 1 where a sample interpolates the observable, 0 where it takes the step's value. */
  private readonly interpolated: Uint8Array;
  /** The observables at the start of a step that crosses a sample time. */
  private readonly before: Float64Array;
  private readonly sampleRow: Float64Array;
  private readonly every: number;
  private readonly sampling: Sampling;
  private readonly tEnd: number;
  private steps = 0;
  private sampleIndex = 0;
  private observed = false;

  constructor(
    readonly model: FieldModel,
    params: ParamValues,
    readonly system: FieldSystem,
    options: FieldSimulationOptions,
  ) {
    const names = model.observableNames;
    this.columns = ['t', ...names];
    this.dt = system.dt;
    if (!(this.dt > 0 && Number.isFinite(this.dt)))
      throw new Error(`${model.id}: the time step ${this.dt} is not a positive number`);
    this.every = options.every;
    this.sampling = { every: options.every, perDecade: options.perDecade ?? 0 };
    this.tEnd = options.tEnd ?? Number.POSITIVE_INFINITY;
    this.observables = new Float64Array(names.length);
    this.before = new Float64Array(names.length);
    this.sampleRow = new Float64Array(names.length);
    const stepwise = system.stepObservables ?? [];
    for (const name of stepwise)
      if (!names.includes(name)) throw new Error(`${model.id}: step observable ${name} is not an observable`);
    this.interpolated = Uint8Array.from(names.map((name) => (stepwise.includes(name) ? 0 : 1)));
    this.invariants = new InvariantTracker(model, params);
    this.drift = this.invariants.entries;
    this.lastFinite = new LastFinite(0, names.length, 0);
    if (!allFinite(system.state)) {
      this.fail('the initial state is not finite, at t = 0 s');
      return;
    }
    this.observe();
    this.invariants.rebase(this.observables);
  }

  get state(): Float64Array {
    return this.system.state;
  }

  get stats(): Readonly<Record<string, number>> {
    return { steps: this.steps, ...this.system.counters?.() };
  }

  /**
   * Steps while the next step ends by `target` (the reported time is the last step's end, or tEnd).
   * Returns false when the deadline (a performance.now() value) cut the advance short.
   */
  advanceTo(target: number, sink?: SampleSink, deadline?: number, abortAt?: number): boolean {
    if (this.status !== 'running') return true;
    const goal = Math.min(target, this.tEnd);
    if (this.every > 0 && this.sampleIndex === 0) {
      this.observe();
      if (this.status !== 'running') return true;
      sink?.(0, NO_STATE, this.observables);
      this.sampleIndex = 1;
    }
    let complete = true;
    for (;;) {
      const dt = this.nextStep(goal);
      if (dt === 0) break;
      // A field step costs far more than reading the clock.
      if (deadline !== undefined && performance.now() > deadline) {
        complete = false;
        break;
      }
      const start = this.t;
      const end = dt === this.dt ? (this.steps + 1) * this.dt : this.tEnd;
      const sampleDue = this.every > 0 && sampleTime(this.sampleIndex, this.sampling) <= end * (1 + TIME_SLACK);
      if (sampleDue) {
        this.observe();
        if (this.status !== 'running') break;
        this.before.set(this.observables);
      }
      const failure = this.system.step(start, dt, abortAt);
      if (failure === STEP_ABORTED) {
        complete = false;
        break;
      }
      this.steps++;
      // Whole steps end on exact multiples of dt, not on a sum that gathers round-off.
      this.t = end;
      this.observed = false;
      if (failure !== null) {
        // The model stops while its numbers are finite: the run ends at this step, with its reason.
        this.observe();
        if (this.status === 'running') this.fail(failure);
        else this.fail(`${failure}: ${stoppedAt(this.t, timeUnitOf(this.model))}`);
        break;
      }
      if (!allFinite(this.system.state)) {
        this.breakDown(
          `the state became non-finite at t = ${formatTime(end)} ${timeUnitOf(this.model)} (step ${this.steps}, Δt = ${format(dt)} ${timeUnitOf(this.model)})`,
        );
        break;
      }
      if (sampleDue) this.emitSamples(start, sink);
      if (this.status !== 'running') break;
    }
    this.observe();
    return complete;
  }

  drainEvents(): EventRecord[] {
    return [];
  }

  interact(action: Interaction): void {
    if (!this.system.interact?.(action)) return;
    this.observed = false;
    this.observe();
    // The change was made on purpose (painting heat): measure drift from here on.
    this.invariants.rebase(this.observables);
  }

  extras(options: ReadonlySet<string>): Record<string, unknown> {
    return this.system.extras?.(options) ?? {};
  }

  /** The next step toward `goal`: a whole step, the shorter one onto tEnd, or 0 for none. */
  private nextStep(goal: number): number {
    if ((this.steps + 1) * this.dt <= goal * (1 + TIME_SLACK)) return this.dt;
    const remaining = this.tEnd - this.t;
    if (goal < this.tEnd || remaining <= NEGLIGIBLE_STEP * this.dt) return 0;
    return remaining;
  }

  /** Samples due in the step that just ended at `this.t`, which began at `start`. */
  private emitSamples(start: number, sink: SampleSink | undefined): void {
    this.observe();
    if (this.status !== 'running') return;
    const { before, observables, interpolated, sampleRow: row } = this;
    for (;;) {
      const time = sampleTime(this.sampleIndex, this.sampling);
      if (time > this.t * (1 + TIME_SLACK)) return;
      const fraction = (time - start) / (this.t - start);
      for (let k = 0; k < row.length; k++)
        row[k] = interpolated[k] ? before[k]! + fraction * (observables[k]! - before[k]!) : observables[k]!;
      if (!allFinite(row)) {
        this.breakDown(
          `the interpolated observables became non-finite at t = ${formatTime(time)} ${timeUnitOf(this.model)}`,
        );
        return;
      }
      sink?.(time, NO_STATE, row);
      this.sampleIndex++;
    }
  }

  /**
   * Brings the observables and the drift up to the current state, once per state. Observables
   * that are not finite fail the run (once it has failed, nothing is observed again).
   */
  private observe(): void {
    if (this.observed || this.status !== 'running') return;
    this.observed = true;
    this.system.observe(this.t, this.observables);
    for (let k = 0; k < this.observables.length; k++) {
      if (Number.isFinite(this.observables[k]!)) continue;
      this.breakDown(
        `${this.model.observableNames[k]} became non-finite at t = ${formatTime(this.t)} ${timeUnitOf(this.model)}`,
      );
      return;
    }
    this.invariants.update(this.observables);
    this.lastFinite.keep(this.t, this.observables);
  }

  /** Fails for `reason` and reports the last observables that were finite, and their time. */
  private breakDown(reason: string): void {
    this.t = this.lastFinite.t;
    this.observables.set(this.lastFinite.observables);
    this.observed = true;
    this.fail(`${reason}: ${stoppedAt(this.t, timeUnitOf(this.model))}`);
  }

  private fail(message: string): void {
    this.status = 'failed';
    this.message = message;
  }
}

function format(value: number): string {
  return Number(value.toPrecision(4)).toString();
}
