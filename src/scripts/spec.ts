/**
 * What a model declares so that a script in the course's languages can reproduce its run: the
 * equations as expression strings (mathjs syntax, parsed and printed, never evaluated), written
 * once per model in its own folder. One generator per language (python.ts, octave.ts) turns the
 * description into a script; no model writes Python or Octave itself.
 *
 * Expression syntax is mathjs's: `^` for powers, `a ? b : c`, 1-based indexing `v[1]`, and the
 * functions of FUNCTIONS in expressions.ts. Every symbol must be a constant, a state variable, a
 * mode, an earlier `let`, or `t`; the generator refuses anything else.
 */

/** A number, a vector (a state block's values) or a matrix, as SimLab computed it for these parameters. */
export type ScriptValue = number | readonly number[] | readonly (readonly number[])[];

export interface ScriptConstant {
  readonly name: string;
  /** A value computed here, or an expression of the constants before it. */
  readonly value: ScriptValue | string;
  /** Why the value is what it is, printed beside it (where it comes from when it is computed, not given). */
  readonly note?: string;
}

/** A state variable: a scalar, or a block of `size` values (the Kuramoto phases), in the engine's order. */
export interface ScriptState {
  readonly name: string;
  readonly size?: number;
  /** Its initial value: an expression of the constants. */
  readonly initial: string;
  /** Its derivative: an expression of t, the state, the modes and the lets. */
  readonly rate: string;
}

/** An intermediate quantity of the right-hand side or the observables. */
export interface ScriptLet {
  readonly name: string;
  readonly expr: string;
}

/**
 * Discrete state switched by events (in contact, fault on): an integer the expressions read. It
 * starts where the model's own system starts it, so the script and the run cannot disagree on that.
 */
export interface ScriptMode {
  readonly name: string;
}

/** A mode switch and new state values (expressions of the state just before the jump). */
export interface ScriptJump {
  readonly let?: readonly ScriptLet[];
  readonly state?: Readonly<Record<string, string>>;
  readonly modes?: Readonly<Record<string, number>>;
}

/**
 * A located zero crossing: recorded, or (with a jump) the integration stops there, the jump is
 * applied and the integration restarts, as solve_ivp's terminal events and ode45's Events do.
 */
export interface ScriptEvent {
  readonly name: string;
  /** A scalar expression whose crossing of zero is the event. */
  readonly value: string;
  /** +1: upward crossings only, −1: downward, 0: both. */
  readonly direction: -1 | 0 | 1;
  /** Only while these modes hold (the contact event in flight); the value is parked otherwise. */
  readonly when?: Readonly<Record<string, number>>;
  readonly jump?: ScriptJump;
}

/** A time known in advance at which the modes switch (a fault, a drive switched on). */
export interface ScriptTimeEvent {
  readonly name: string;
  readonly time: number;
  readonly modes: Readonly<Record<string, number>>;
}

/**
 * The exact solution of a linear part, x(t) = expm(A t) x0: the observables a model holds its
 * numerics to (z_exact, the motor's exact speed). `names` name the components of x.
 */
export interface ScriptExact {
  readonly names: readonly string[];
  /** A as rows of expressions of the constants. */
  readonly matrix: readonly (readonly string[])[];
  readonly initial: readonly string[];
}

export interface ScriptSystem {
  readonly constants: readonly ScriptConstant[];
  readonly state: readonly ScriptState[];
  readonly modes?: readonly ScriptMode[];
  readonly let?: readonly ScriptLet[];
  /** One expression per observable of the model, in its `observableNames` order. */
  readonly observables: readonly string[];
  readonly exact?: ScriptExact;
  readonly events?: readonly ScriptEvent[];
  readonly timeEvents?: readonly ScriptTimeEvent[];
  /** The engine's cap on the step (s), when the model sets one. */
  readonly maxStep?: number;
  /** A sentence printed at the top of the script: what it leaves out or approximates, if anything. */
  readonly note?: string;
}

/** A model's script description: its equations for these (validated) parameter values. */
export type ScriptSpec<P> = (params: P) => ScriptSystem;
