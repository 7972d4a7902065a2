/**
 * The contract between a model and everything that runs it (engine, worker, page, command line).
 * A model is data (parameters, presets, names) plus a factory that turns validated parameter
 * values into an OdeSystem whose functions capture those values, so the hot derivative reads
 * plain numbers from its closure instead of looking them up in a dictionary every call.
 */

import type { MethodName } from '../solvers/methods';
import type { ScriptSystem } from '../scripts/spec';

export type ParamValue = number | string;
export type ParamValues = Record<string, ParamValue>;

export interface ParamSpec {
  /** Identifier used in the URL, the slider id, `--set name=value` and the tests. */
  readonly name: string;
  readonly label: string;
  /** Unit as printed next to the control; '' for dimensionless. */
  readonly unit: string;
  readonly kind: 'number' | 'integer' | 'choice' | 'text';
  readonly default: ParamValue;
  /** Inclusive range for number and integer kinds. */
  readonly min?: number;
  readonly max?: number;
  readonly choices?: readonly string[];
  /**
   * How the page's slider spreads the range: 'linear', or 'log' (three significant digits in every
   * decade, each decade the same length of track), for a range that spans decades. A log range that
   * holds 0 (a step whose 0 means "automatic", a flux of either sign) needs `logFloor`.
   */
  readonly scale?: 'linear' | 'log';
  /**
   * For a log slider whose range holds 0: the smallest magnitude it reaches besides 0 itself, which
   * has a position of its own; a range that goes below 0 mirrors the magnitudes there.
   */
  readonly logFloor?: number;
  /** false: a number field alone, where a slider means nothing (a random seed). Default true. */
  readonly slider?: boolean;
  /** The page groups controls: physical parameters, initial conditions, numerics, boundaries. */
  readonly group?: ParamGroup;
  /**
   * Whether the control matters for these values (a Robin coefficient on a Dirichlet edge does not).
   * A function-typed property: a spec is plain data, copied and taken apart, so it must not use `this`.
   */
  readonly relevantWhen?: (params: ParamValues) => boolean;
  /**
   * For text: what is wrong with the text (a reaction list's line and column, what was expected),
   * or null when it reads. Text is parsed, never executed; parseParam refuses what this refuses.
   */
  readonly check?: (text: string) => string | null;
}

export type ParamGroup = 'physical' | 'initial' | 'numerics' | 'boundary';

/**
 * Everything below is generic in the model's parameter record P (from `defineParams`, see
 * paramBuilders.ts) and its analysis A; the defaults are the erased forms that the engine, worker,
 * page and command line hold every model as. Methods are declared as methods, so a typed model is
 * one of the erased ones: the values it receives have passed validation against its own specs.
 */
export interface Preset<P = ParamValues> {
  readonly name: string;
  readonly label: string;
  /** Values that differ from the defaults; everything else is reset to its default. */
  readonly values: Partial<P>;
}

/** How the page names an observable: in the readouts, and where plots name it. */
export interface ObservableInfo {
  /** What it is, in words with its symbol, as the readout shows it ('angle δ₁₂ between machines 1 and 2'). */
  readonly label: string;
  /** Its symbol alone, for the drift readout and legends ('δ₁₂'). */
  readonly symbol: string;
  /**
   * Its unit as printed ('rad', 'J/kg', '°C'); '1' for a dimensionless number (a ratio, a count),
   * declared so, so that a unit is never missing by oversight.
   */
  readonly unit: string;
}

/** The state's names for these values: `stateNamesFor`'s where the model has one. */
export function stateNamesOf(
  model: Pick<ModelInfo, 'stateNames' | 'stateNamesFor'>,
  params: ParamValues,
): readonly string[] {
  return model.stateNamesFor?.(params) ?? model.stateNames;
}

/** The observables' names for these values: `observableNamesFor`'s where the model has one. */
export function observableNamesOf(
  model: Pick<ModelInfo, 'observableNames' | 'observableNamesFor'>,
  params: ParamValues,
): readonly string[] {
  return model.observableNamesFor?.(params) ?? model.observableNames;
}

/** The unit as printed after a number: none for a dimensionless '1'. */
export function shownUnit(unit: string): string {
  return unit === '1' ? '' : unit;
}

/** An observable that should stay constant, possibly only for some parameter values. */
export interface Invariant<P = ParamValues> {
  readonly observable: string;
  /**
   * 'absolute': the page shows its drift as I − I0, with its unit, never divided by I0. A quantity
   * whose zero is a convention (a temperature in °C) has no meaningful relative drift.
   */
  readonly drift?: 'absolute';
  conservedWhen?(params: P): boolean;
}

/**
 * Discrete state the engine keeps beside y (fault on or off, in contact or not, valve open or
 * shut): one integer per declared mode, passed to the derivative, the observables and the events.
 * Only events switch modes, and the engine restarts the integration where they do, so no step
 * straddles a change of the equations.
 */
export interface ModeSpec {
  readonly name: string;
  readonly initial: number;
}

/** The mode values, in the system's `modes` order. Read-only except inside an event's `apply`. */
export type Modes = Int32Array;

/** What an event reports when it happens: its name and values of the state at that moment. */
export interface ReportedEvent {
  readonly name: string;
  /** Names of the values written by `values`, as reported in the event record. */
  readonly valueNames: readonly string[];
  /** Writes the event's reported values (for a jump: after the jump). */
  values(t: number, y: Float64Array, out: Float64Array, modes: Modes): void;
}

/**
 * A function of the state whose zero crossings matter. The engine locates each crossing on the
 * dense output of the step in which it happens.
 * - record: store the crossing (a Poincaré point) and go on;
 * - stop: end the integration at the crossing;
 * - jump: `apply` changes the state and/or the modes in place (an impact, a contact made) and the
 *   integration restarts there.
 */
export interface CrossingEvent extends ReportedEvent {
  /** +1: only upward crossings (negative to positive), -1: only downward, 0: both. */
  readonly direction: -1 | 0 | 1;
  readonly action: 'record' | 'stop' | 'jump';
  value(t: number, y: Float64Array, modes: Modes): number;
  /** For jump events: changes y and modes in place. Returns a reason to halt, or null to go on. */
  apply?(t: number, y: Float64Array, modes: Modes): string | null;
}

/**
 * A time known in advance where the equations change (a fault, a drive switched on, a load
 * removed): the stepper lands on it exactly, `apply` switches modes (or changes y), and the
 * integration restarts there. One at or before the start is applied to the initial state, unrecorded.
 */
export interface TimeEvent extends ReportedEvent {
  readonly time: number;
  /** Changes modes (or y) in place. Returns a reason to halt, or null to go on. */
  apply(t: number, y: Float64Array, modes: Modes): string | null;
}

/**
 * `derivative`, `jacobian` and `observe` are function-typed properties, not methods: the engine
 * hands them to the stepper detached from the system, so they must not rely on `this` (the
 * models' systems are closures over their parameters).
 */
export interface OdeSystem {
  initialState(): Float64Array;
  /** Must not allocate: it runs in the innermost loop. */
  readonly derivative: (t: number, y: Float64Array, dydt: Float64Array, modes?: Modes) => void;
  /**
   * ∂f_i/∂y_j into jacobian[i·n + j] (row-major n×n), for implicit methods; without it the engine
   * uses finite differences. Must not allocate.
   */
  readonly jacobian?: (t: number, y: Float64Array, jacobian: Float64Array, modes?: Modes) => void;
  /** Writes the observables, in `observableNames` order, for the modes at time t. */
  readonly observe: (t: number, y: Float64Array, out: Float64Array, modes?: Modes) => void;
  readonly events: readonly CrossingEvent[];
  readonly timeEvents?: readonly TimeEvent[];
  readonly modes?: readonly ModeSpec[];
  /** Largest step the adaptive solver may take (e.g. to keep a plot smooth); default unlimited. */
  readonly maxStep?: number;
}

export type { MethodName };

export interface SolverSettings {
  method: MethodName;
  rtol: number;
  atol: number;
  /** Step of the fixed-step methods (rk4). */
  dt: number;
}

export interface RunDefaults {
  /** Default end time of a command-line run (s). */
  readonly tEnd: number;
  /** Default output sampling interval (s). */
  readonly every: number;
  /** The page's starting playback speed (simulated seconds per second), when 1 is too slow to see. */
  readonly speed?: number;
  /**
   * The preset a page opens with when its link names no parameter and no preset, where the
   * defaults show little (a building at rest): the first thing a reader sees moves. The command
   * line and "Reset all" keep the defaults.
   */
  readonly opening?: string;
}

/** What a model's analysis may hold: named figures, printed in the command line's JSON. */
export type Analysis = Record<string, unknown>;

/** What every model declares, whatever advances it. */
export interface ModelInfo<P = ParamValues, A extends object = Analysis> {
  readonly id: string;
  readonly title: string;
  /** Chapter label as in the catalogue, e.g. 'A' or '2'. */
  readonly chapter: string;
  readonly chapterTitle: string;
  readonly summary: string;
  /** One short line on what to try first, shown on the gallery card and at the top of the page. */
  readonly tryThis?: string;
  /** From `defineParams(...).specs`: the one list that validation, URL, command line and controls read. */
  readonly params: readonly ParamSpec[];
  /**
   * Every parameter for these values, `params` first, where some exist only for some values of the
   * others (an initial concentration for each species of a typed network). Read through
   * `specsFor`, by the link, the command line, the deck's messages and the controls alike.
   */
  paramsFor?(params: P): readonly ParamSpec[];
  readonly presets: readonly Preset<P>[];
  /** The state's names; when its size depends on the parameters, `stateNamesFor` gives them instead. */
  readonly stateNames: readonly string[];
  /** The state's names for these parameter values (N oscillators: theta_1 … theta_N). */
  stateNamesFor?(params: P): readonly string[];
  /**
   * The state is too large to print every sample (100,000 phases): output rows hold t and the
   * observables only, unless the whole state is asked for (the command line's --state).
   */
  readonly compactColumns?: boolean;
  readonly observableNames: readonly string[];
  /**
   * The observables' names for these parameter values, where they depend on them (a closed form per
   * species): `observableNames` first, which every value has (a sweep may take those).
   */
  observableNamesFor?(params: P): readonly string[];
  /** The label, symbol and unit of every observable, by name (as the model's README gives them). */
  readonly observableInfo: Readonly<Record<string, ObservableInfo>>;
  /** The observables' names for these parameter values, where they change (an analogy renames them). */
  observableInfoFor?(params: P): Readonly<Record<string, ObservableInfo>>;
  readonly invariants: readonly Invariant<P>[];
  readonly eventNames: readonly string[];
  /** The unit of its time, where it is not the second (a molecular-dynamics run counts τ = σ√(m/ε)). */
  readonly timeUnit?: string;
  readonly defaults: RunDefaults;
  /**
   * Loads the code the model needs before anything reads its values (the mathjs parser of typed
   * formulas, too large for the first script of every page). Every runner awaits it: through
   * `loadedModel` the page, the sweep and export workers, the command line and the tests' setup;
   * the simulation worker through `loadWorkerModel`, which fetches the model's folder first.
   */
  load?(): Promise<void>;
  /** Figures computed from the parameters alone (critical values, grid spacing), for the page and the command line. */
  analysis?(params: P): A;
  /**
   * Checks that hold between parameters (a ball must start above the floor). Returns a message
   * naming the parameters and values, or null. Runs after each value passed its own range check.
   */
  checkParams?(params: P): string | null;
  /** The page's sampling interval when it depends on the parameters (a fine grid takes small steps). */
  displayEvery?(params: P): number;
  /**
   * The page samples log-spaced, this many a decade from `displayEvery` on (see
   * engine/sampling.ts): a run whose interest spans decades (Robertson's network, from microseconds
   * to 1e11 s), which linear samples would spend on its last decade. Its export says so
   * (`--per-decade`).
   */
  readonly displayPerDecade?: number;
  /** Values that are allowed but ask for trouble (an explicit step above its limit): shown before the run. */
  warnings?(params: P, solver?: SolverSettings | null): string[];
}

/** A system of ODEs, advanced by the shared Runge–Kutta engine. */
export interface OdeModel<P = ParamValues, A extends object = Analysis> extends ModelInfo<P, A> {
  readonly kind: 'ode';
  readonly solverDefaults: SolverSettings;
  create(params: P): OdeSystem;
  /** Simulations run beside the model for comparison, in this order (the naive method). */
  readonly companions?: readonly Companion<P>[];
  /** Its equations as a script description, from which the code tab and `simlab script` write Python and Octave. */
  script?(this: void, params: P): ScriptSystem;
}

/**
 * A model with its own fixed-step stepper (a PDE on a grid, particles). The engine's field driver
 * runs it: samples at exact multiples of the output interval, invariant drift, the wall-clock
 * deadline, the last step landing on the end time, and a failed status on non-finite numbers.
 */
export interface FieldModel<P = ParamValues, A extends object = Analysis> extends ModelInfo<P, A> {
  readonly kind: 'field';
  create(params: P): FieldSystem;
  /** Simulations run beside the model for comparison, in this order. */
  readonly companions?: readonly Companion<P>[];
  /**
   * What the command line may add to its JSON from the end of the run (FieldSystem.extras): the
   * final field (--field), the particles' positions and velocities (--state).
   */
  readonly extraOutputs?: readonly ('field' | 'state')[];
}

/** What a field step returns when it gave up at its `abortAt` time, its state untouched. */
export const STEP_ABORTED: unique symbol = Symbol('step aborted');

/**
 * What a field model supplies to the driver. `state` is what the view draws (the temperature
 * field, the particles); field runs tabulate t and the observables, never the state.
 */
export interface FieldSystem {
  /** The current state. A stepper may swap buffers, so the driver reads this after every step. */
  readonly state: Float64Array;
  /** The step (s). Whole steps end on exact multiples of it; a shorter last step ends on tEnd. */
  readonly dt: number;
  /**
   * Advances `state` from t to t + dt (dt is `this.dt`, or the shorter last step). Must not
   * allocate. Returns null, or why the run must stop (a solve that did not converge, an
   * instability seen coming): the run then ends as failed at t + dt with that message. A step that
   * is still working at `abortAt` (a performance.now() time: a long linear solve) may give up and
   * return STEP_ABORTED, leaving the state as it was at t.
   */
  step(t: number, dt: number, abortAt?: number): string | null | typeof STEP_ABORTED;
  /** Writes the observables at time t (`observableNames` order). May cost a sweep: called only where reported. */
  observe(t: number, out: Float64Array): void;
  /**
   * Observables that describe the last step rather than the state at an instant (a linear
   * solver's iterations): samples take them from the step across the sample time, uninterpolated.
   */
  readonly stepObservables?: readonly string[];
  /** The model's own counters, reported in `stats` after the driver's `steps`. */
  counters?(): Record<string, number>;
  /**
   * A pointer action on the canvas. Returns true when it changed the state or the forcing on
   * purpose (painting heat): the invariants are then measured from the new values on.
   */
  interact?(action: Interaction): boolean;
  /** Extra data for the command line's JSON (e.g. the final field), by option name. */
  extras?(options: ReadonlySet<string>): Record<string, unknown>;
}

/**
 * A model whose result is a table over a variable other than time (the error of a difference
 * quotient against its step h), computed whole from the parameters: there is no clock to run. Its
 * run is complete from the first advance (see TableRun): the command line prints the rows, the
 * page plots them, and nothing plays. Its `defaults` are 0: no end time, no sampling interval.
 */
export interface TableModel<P = ParamValues, A extends object = Analysis> extends ModelInfo<P, A> {
  readonly kind: 'table';
  /** The name of the variable the rows run over, the table's first column (the observables follow). */
  readonly variable: string;
  /** The rows, each the variable's value then the observables in `observableNames` order. */
  table(params: P): readonly Float64Array[];
  /** A table has no run beside it to compare with. */
  readonly companions?: never;
}

export type Model<P = ParamValues, A extends object = Analysis> = OdeModel<P, A> | FieldModel<P, A> | TableModel<P, A>;

/** The unit of a model's time as its messages, readouts and axes print it: the second unless it says otherwise. */
export function timeUnitOf(model: { readonly timeUnit?: string }): string {
  return model.timeUnit ?? 's';
}

export type RunStatus = 'running' | 'halted' | 'failed';

export interface EventRecord {
  readonly name: string;
  readonly t: number;
  readonly values: Record<string, number>;
}

export interface InvariantDrift {
  readonly name: string;
  readonly initial: number;
  /** Relative drift (I − I0)/|I0| at the reported time (absolute when I0 is 0 or too small to divide by). */
  current: number;
  /** Largest |drift| seen at any sample or reported time. */
  largest: number;
  /** False when the parameters break the conservation law (damping, e < 1, ...). */
  readonly conserved: boolean;
}

export type SampleSink = (t: number, state: Float64Array, observables: Float64Array) => void;

/** A pointer action on the canvas, passed to the running simulation (painting a field). */
export interface Interaction {
  readonly kind: string;
  /** World coordinates. */
  readonly x: number;
  readonly y: number;
  readonly radius: number;
  readonly value: number;
}

/**
 * The surface every running simulation offers to the worker, the command line and the tests:
 * advance with samples at exact multiples of `every`, report observables, events and counters.
 */
export interface SimulationRun {
  /** Output columns: t, the state names, the observables (and last, for an ODE run, h_step: its step size). */
  readonly columns: readonly string[];
  readonly state: Float64Array;
  /** The values after the state in a row: the observables (and, for an ODE run, h_step). */
  readonly observables: Float64Array;
  readonly drift: readonly InvariantDrift[];
  readonly t: number;
  readonly status: RunStatus;
  readonly message: string | null;
  readonly stats: Readonly<Record<string, number>>;
  /**
   * Returns false when the deadline cut the advance short (the caller's clock should slow). The
   * deadline is looked at between steps; a step still working at `abortAt` (both performance.now()
   * times) may give up, leaving the run where it was: a command line's time limit holds even when
   * one step would take minutes.
   */
  advanceTo(target: number, sink?: SampleSink, deadline?: number, abortAt?: number): boolean;
  drainEvents(): EventRecord[];
  /**
   * What the reader should know about a run that goes on but should not be run this way (a stiff
   * problem on an explicit method, its step held at the stability limit), or null. The page shows
   * it where the run cannot keep up with the chosen speed.
   */
  readonly advice?: string | null;
  interact?(action: Interaction): void;
  /** Extra data for the command line's JSON (e.g. the final field), by option name. */
  extras?(options: ReadonlySet<string>): Record<string, unknown>;
}

/**
 * A simulation run side by side with the model (a naive method, a twin started a hair apart, an
 * exact solution). Its values join every sample row after the model's columns, in the order of
 * the model's `companions`.
 */
export interface Companion<P = ParamValues> {
  /** Identifies the companion (e.g. 'naive'); its column names should carry it as a prefix. */
  readonly name: string;
  readonly title: string;
  /** Its own output columns, distinct from the model's and every other companion's. */
  readonly columns: readonly string[];
  create(params: P): CompanionRun;
}

export interface CompanionRun {
  /** Advances to t (never backwards: t grows from sample to sample). */
  advanceTo(t: number): void;
  /** Writes the values at the current time, in `columns` order. */
  values(out: Float64Array): void;
}
