import { PredictiveController, firstStep } from './stepSize';
import type { Derivative, StepperProblem } from './stepper';

export interface ImplicitOptions {
  readonly rtol: number;
  readonly atol: number;
  readonly maxStep?: number;
  /** Steps of exactly this size, whatever the error estimate (order tests only). */
  readonly fixedStep?: number;
}

/**
 * What the implicit steppers (Rosenbrock, Radau IIA) share: the state and counters the engine
 * reads, f at both ends of the last step, Gustafsson's step-size controller, and how a run starts
 * (a first step estimated from f, or the fixed step of an order test) and goes on after a jump of
 * the state. A subclass forgets its own history of the solution (a Jacobian, a polynomial) in
 * `forgetHistory`, and takes steps of `hNext`.
 */
export abstract class ImplicitStepper {
  readonly n: number;
  t = 0;
  tOld = 0;
  readonly y: Float64Array;
  readonly yOld: Float64Array;
  hLast = 0;
  steps = 0;
  rejected = 0;
  evaluations = 0;
  jacobians = 0;
  factorizations = 0;
  failure: string | null = null;

  protected readonly derivative: Derivative;
  /** f(tOld, yOld) and f(t, y): the engine's event models use both. */
  protected readonly fStart: Float64Array;
  protected readonly fEnd: Float64Array;
  /** Scratch of n values for the subclass's own use between calls (first step, stage arguments). */
  protected readonly argument: Float64Array;
  private readonly firstStepSlope: Float64Array;
  protected readonly controller: PredictiveController;
  protected hNext = 0;

  constructor(
    problem: StepperProblem,
    protected readonly options: ImplicitOptions,
    /** The order of the error estimate: the controller's exponent, and the first step's. */
    private readonly errorOrder: number,
    stepFactors: { readonly min: number; readonly max: number },
  ) {
    const n = problem.n;
    this.n = n;
    this.derivative = problem.derivative;
    this.y = new Float64Array(n);
    this.yOld = new Float64Array(n);
    this.fStart = new Float64Array(n);
    this.fEnd = new Float64Array(n);
    this.argument = new Float64Array(n);
    this.firstStepSlope = new Float64Array(n);
    this.controller = new PredictiveController(errorOrder, stepFactors.min, stepFactors.max);
  }

  reset(t0: number, y0: Float64Array): void {
    this.steps = 0;
    this.rejected = 0;
    this.evaluations = 0;
    this.jacobians = 0;
    this.factorizations = 0;
    this.failure = null;
    this.controller.reset();
    this.restart(t0, y0);
    const { rtol, atol, maxStep, fixedStep } = this.options;
    if (fixedStep !== undefined) {
      this.hNext = fixedStep;
      return;
    }
    this.hNext = firstStep({
      derivative: this.derivative,
      n: this.n,
      t: t0,
      y: this.y,
      f0: this.fEnd,
      scratch: this.argument,
      slope: this.firstStepSlope,
      rtol,
      atol,
      errorOrder: this.errorOrder,
      ...(maxStep !== undefined ? { maxStep } : {}),
    });
    this.evaluations++;
  }

  restart(t: number, y: Float64Array): void {
    this.t = t;
    this.tOld = t;
    this.hLast = 0;
    this.y.set(y);
    this.yOld.set(y);
    this.derivative(t, this.y, this.fEnd);
    this.fStart.set(this.fEnd);
    this.evaluations++;
    this.forgetHistory();
  }

  get slopeAtStart(): Float64Array {
    return this.fStart;
  }

  get slopeAtEnd(): Float64Array {
    return this.fEnd;
  }

  denseAt(time: number, out: Float64Array): void {
    this.denseAtOffset(time - this.tOld, out);
  }

  abstract denseAtOffset(offset: number, out: Float64Array): void;

  /** The state jumped (or a run starts): what was learnt of the solution before no longer holds. */
  protected abstract forgetHistory(): void;
}
