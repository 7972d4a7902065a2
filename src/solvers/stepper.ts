import type { SolverSettings } from '../core/model';
import type { MethodSwitch } from './autoSwitch';

/** f(t, y) written into dydt; must not allocate. */
export type Derivative = (t: number, y: Float64Array, dydt: Float64Array) => void;

/** ∂f_i/∂y_j written row-major into jacobian[i·n + j]; must not allocate. */
export type JacobianFunction = (t: number, y: Float64Array, jacobian: Float64Array) => void;

/** What a stepper integrates: the size, the right-hand side and, when the system offers it, its Jacobian. */
export interface StepperProblem {
  readonly n: number;
  readonly derivative: Derivative;
  /** The system's own Jacobian; an implicit method falls back on `jacobianOf` (finite differences) without it. */
  readonly jacobian?: JacobianFunction;
  /** Largest step an adaptive method may take. */
  readonly maxStep?: number;
}

/**
 * What `Simulation` drives: any one-step method with a continuous extension. After `step()`,
 * [tOld, t] is the last accepted step and `denseAt` interpolates inside it until the next `step()`
 * or `restart()`. The slopes at both ends let the engine model event functions over the step.
 */
export interface Stepper {
  readonly n: number;
  readonly t: number;
  readonly tOld: number;
  readonly y: Float64Array;
  readonly yOld: Float64Array;
  /** Length of the last accepted step (0 right after a reset or restart). */
  readonly hLast: number;
  /** Set when a step cannot be taken (step size underflow, non-finite values, a failed Newton solve). */
  readonly failure: string | null;
  readonly steps: number;
  readonly rejected: number;
  /** Evaluations of f, including those spent on finite-difference Jacobians. */
  readonly evaluations: number;
  /** Jacobians formed, for the methods that use them (implicit ones). */
  readonly jacobians?: number;
  /** LU factorisations of the iteration matrix, for the methods that make them. */
  readonly factorizations?: number;
  /**
   * For an explicit method: where the problem proved stiff for it (the step held at its stability
   * limit, step after step), else null.
   */
  readonly stiffAt?: number | null;
  /** For a method that switches (`auto`): where it took its implicit method, else null. */
  readonly switched?: MethodSwitch | null;
  /** Starts a new integration at (t0, y0): counters to zero, a fresh first step. */
  reset(t0: number, y0: Float64Array): void;
  /** Continues from a new state (after an impact or a switch of the equations), keeping step size and counters. */
  restart(t: number, y: Float64Array): void;
  /** Takes one accepted step that does not pass tBound; false, with `failure` set, when none can be taken. */
  step(tBound: number): boolean;
  /** Writes y(time) for time in [tOld, t]. */
  denseAt(time: number, out: Float64Array): void;
  /** Writes y(tOld + offset): offsets keep their digits late in a run, where absolute times lose them. */
  denseAtOffset(offset: number, out: Float64Array): void;
  /** f(tOld, yOld). */
  readonly slopeAtStart: Float64Array;
  /** f(t, y). */
  readonly slopeAtEnd: Float64Array;
}

/** A type, not an interface, so that it fits the run's `Record<string, number>` of counters. */
export type StepperStats = {
  readonly steps: number;
  readonly rejected: number;
  readonly evaluations: number;
  readonly jacobians?: number;
  readonly factorizations?: number;
};

/** The counters every stepper reports, and the optional ones only where the method has them. */
export function stepperStats(stepper: Stepper): StepperStats {
  const { steps, rejected, evaluations, jacobians, factorizations } = stepper;
  return {
    steps,
    rejected,
    evaluations,
    ...(jacobians !== undefined ? { jacobians } : {}),
    ...(factorizations !== undefined ? { factorizations } : {}),
  };
}

/** Makes a method's stepper for a problem and the user's settings. */
export type StepperFactory = (problem: StepperProblem, settings: SolverSettings) => Stepper;
