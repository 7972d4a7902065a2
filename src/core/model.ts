/**
 * The contract between a model and everything that runs it (engine, worker, page, command line).
 * A model is data (parameters, presets, names) plus a factory that turns validated parameter
 * values into an OdeSystem whose functions capture those values, so the hot derivative reads
 * plain numbers from its closure instead of looking them up in a dictionary every call.
 */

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
  readonly scale?: 'linear' | 'log';
  /** The page groups controls: physical parameters, initial conditions, numerics, boundaries. */
  readonly group?: ParamGroup;
  /** Whether the control matters for these values (a Robin coefficient on a Dirichlet edge does not). */
  relevantWhen?(params: ParamValues): boolean;
}

export type ParamGroup = 'physical' | 'initial' | 'numerics' | 'boundary';

export interface Preset {
  readonly name: string;
  readonly label: string;
  /** Values that differ from the defaults; everything else is reset to its default. */
  readonly values: ParamValues;
}

/** An observable that should stay constant, possibly only for some parameter values. */
export interface Invariant {
  readonly observable: string;
  conservedWhen?(params: ParamValues): boolean;
}

/**
 * A function of the state whose zero crossings matter. The engine locates each crossing on the
 * dense output of the step in which it happens.
 * - record: store the crossing (a Poincaré point) and go on;
 * - stop: end the integration at the crossing;
 * - jump: `apply` changes the state in place (an impact) and the integration restarts there.
 */
export interface CrossingEvent {
  readonly name: string;
  /** +1: only upward crossings (negative to positive), -1: only downward, 0: both. */
  readonly direction: -1 | 0 | 1;
  readonly action: 'record' | 'stop' | 'jump';
  /** Names of the values written by `values`, as reported in the event record. */
  readonly valueNames: readonly string[];
  value(t: number, y: Float64Array): number;
  /** Writes the event's reported values (for a jump: after the jump). */
  values(t: number, y: Float64Array, out: Float64Array): void;
  /** For jump events: changes y in place. Returns a reason to halt, or null to go on. */
  apply?(t: number, y: Float64Array): string | null;
}

export interface OdeSystem {
  initialState(): Float64Array;
  /** Must not allocate: it runs in the innermost loop. */
  derivative(t: number, y: Float64Array, dydt: Float64Array): void;
  /** Writes the observables, in `observableNames` order. */
  observe(t: number, y: Float64Array, out: Float64Array): void;
  readonly events: readonly CrossingEvent[];
  /** Largest step the adaptive solver may take (e.g. to keep a plot smooth); default unlimited. */
  readonly maxStep?: number;
}

export type MethodName = 'rk4' | 'dopri5' | 'dop853' | 'vern7' | 'vern9';

export interface SolverSettings {
  method: MethodName;
  rtol: number;
  atol: number;
  /** Step of the fixed-step method (rk4). */
  dt: number;
}

export interface RunDefaults {
  /** Default end time of a command-line run (s). */
  readonly tEnd: number;
  /** Default output sampling interval (s). */
  readonly every: number;
  /** The page's starting playback speed (simulated seconds per second), when 1 is too slow to see. */
  readonly speed?: number;
}

/** What every model declares, whatever advances it. */
export interface ModelInfo {
  readonly id: string;
  readonly title: string;
  /** Chapter label as in the catalogue, e.g. 'A' or '2'. */
  readonly chapter: string;
  readonly chapterTitle: string;
  readonly summary: string;
  readonly params: readonly ParamSpec[];
  readonly presets: readonly Preset[];
  /** The state's names; when its size depends on the parameters, `stateNamesFor` gives them instead. */
  readonly stateNames: readonly string[];
  /** The state's names for these parameter values (N oscillators: theta_1 … theta_N). */
  stateNamesFor?(params: ParamValues): readonly string[];
  /**
   * The state is too large to print every sample (100,000 phases): output rows hold t and the
   * observables only, unless the whole state is asked for (the command line's --state).
   */
  readonly compactColumns?: boolean;
  readonly observableNames: readonly string[];
  readonly invariants: readonly Invariant[];
  readonly eventNames: readonly string[];
  readonly defaults: RunDefaults;
  analysis?(params: ParamValues): Record<string, unknown>;
  /**
   * Checks that hold between parameters (a ball must start above the floor). Returns a message
   * naming the parameters and values, or null. Runs after each value passed its own range check.
   */
  checkParams?(params: ParamValues): string | null;
  /** The page's sampling interval when it depends on the parameters (a fine grid takes small steps). */
  displayEvery?(params: ParamValues): number;
  /** Values that are allowed but ask for trouble (an explicit step above its limit): shown before the run. */
  warnings?(params: ParamValues, solver?: SolverSettings | null): string[];
}

/** A system of ODEs, advanced by the shared Runge–Kutta engine. */
export interface OdeModel extends ModelInfo {
  readonly kind: 'ode';
  readonly solverDefaults: SolverSettings;
  create(params: ParamValues): OdeSystem;
  /** A second, simpler simulation run beside the model for comparison (the naive method). */
  readonly companion?: Companion;
}

/**
 * A model with its own stepper (a PDE on a grid, particles): it implements the simulation surface
 * directly. `state` is then what the view draws (the temperature field, the particles).
 */
export interface FieldModel extends ModelInfo {
  readonly kind: 'field';
  createRun(params: ParamValues, options: { readonly every: number; readonly tEnd?: number }): SimulationRun;
}

export type Model = OdeModel | FieldModel;

export type RunStatus = 'running' | 'halted' | 'failed';

export interface EventRecord {
  readonly name: string;
  readonly t: number;
  readonly values: Record<string, number>;
}

export interface InvariantDrift {
  readonly name: string;
  readonly initial: number;
  /** Relative drift (I − I0)/|I0| at the reported time (absolute when I0 = 0). */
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
  /** Output columns: t, the state names, the observables. */
  readonly columns: readonly string[];
  readonly state: Float64Array;
  readonly observables: Float64Array;
  readonly drift: readonly InvariantDrift[];
  readonly t: number;
  readonly status: RunStatus;
  readonly message: string | null;
  readonly stats: Readonly<Record<string, number>>;
  /** Returns false when the deadline cut the advance short (the caller's clock should slow). */
  advanceTo(target: number, sink?: SampleSink, deadline?: number): boolean;
  drainEvents(): EventRecord[];
  interact?(action: Interaction): void;
  /** Extra data for the command line's JSON (e.g. the final field), by option name. */
  extras?(options: ReadonlySet<string>): Record<string, unknown>;
}

export interface Companion {
  readonly title: string;
  readonly columns: readonly string[];
  create(params: ParamValues): CompanionRun;
}

export interface CompanionRun {
  advanceTo(t: number): void;
  values(out: Float64Array): void;
}

/** Reads a numeric parameter that validation has already checked. */
export function numberParam(params: ParamValues, name: string): number {
  const value = params[name];
  if (typeof value !== 'number') throw new Error(`parameter ${name} is not a number`);
  return value;
}
