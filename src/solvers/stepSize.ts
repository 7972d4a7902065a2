import { pow } from '../core/libm';
import type { Derivative } from './stepper';

/** The smallest step taken at time t: below it t + h barely differs from t, and the run has failed. */
export function stepFloor(t: number): number {
  return 16 * Number.EPSILON * Math.max(1, Math.abs(t));
}

/** What the first step's guess needs: the state, its slope, two scratch vectors and the settings. */
export interface FirstStepInput {
  readonly derivative: Derivative;
  readonly n: number;
  readonly t: number;
  readonly y: Float64Array;
  /** f(t, y). */
  readonly f0: Float64Array;
  readonly scratch: Float64Array;
  readonly slope: Float64Array;
  readonly rtol: number;
  readonly atol: number;
  /** The order of the error estimate: the guess makes its local error about 0.01 of the tolerance. */
  readonly errorOrder: number;
  readonly maxStep?: number;
}

/**
 * The first step of an adaptive method, as Hairer, Nørsett & Wanner choose it (Solving ODEs I,
 * II.4): from the sizes of y, f and f' against the tolerance. Costs one evaluation of f.
 */
export function firstStep(input: FirstStepInput): number {
  const { derivative, n, t, y, f0, scratch, slope, rtol, atol, errorOrder, maxStep } = input;
  let d0 = 0;
  let d1 = 0;
  for (let i = 0; i < n; i++) {
    const scale = atol + Math.abs(y[i]!) * rtol;
    const scaledY = y[i]! / scale;
    const scaledF = f0[i]! / scale;
    d0 += scaledY * scaledY;
    d1 += scaledF * scaledF;
  }
  d0 = Math.sqrt(d0 / n);
  d1 = Math.sqrt(d1 / n);
  const h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : (0.01 * d0) / d1;
  for (let i = 0; i < n; i++) scratch[i] = y[i]! + h0 * f0[i]!;
  derivative(t + h0, scratch, slope);
  let d2 = 0;
  for (let i = 0; i < n; i++) {
    const scale = atol + Math.abs(y[i]!) * rtol;
    const scaledChange = (slope[i]! - f0[i]!) / scale;
    d2 += scaledChange * scaledChange;
  }
  d2 = Math.sqrt(d2 / n) / h0;
  const largest = Math.max(d1, d2);
  const h1 = largest <= 1e-15 ? Math.max(1e-6, h0 * 1e-3) : pow(0.01 / largest, 1 / (errorOrder + 1));
  // The guess 0.01·|y|/|f| is tiny for a state far below the tolerance with a slope far above it:
  // at least a thousand times the floor, which the error test then shrinks from if it must.
  const h = Math.max(Math.min(100 * h0, h1), 1000 * stepFloor(t));
  return maxStep !== undefined ? Math.min(h, maxStep) : h;
}

/**
 * The step to try from t towards tBound: h, capped by maxStep, or the rest of the way when h
 * would reach tBound or leave a sliver of round-off size after it. The step lands on tBound
 * exactly when the result equals tBound − t.
 */
export function stepTowards(h: number, t: number, tBound: number, maxStep?: number): number {
  const capped = maxStep !== undefined && h > maxStep ? maxStep : h;
  const remaining = tBound - t;
  return capped >= remaining || remaining - capped < 1e-8 * capped ? remaining : capped;
}

/**
 * Step-size control for the implicit methods: the usual factor safety · error^(−1/(q+1)), and
 * after an accepted step the smaller of it and Gustafsson's predictive factor, which also looks at
 * how the error changed since the last accepted step (Hairer's RODAS and RADAU5 do the same). It
 * keeps a stiff run from growing its step into rejection after rejection. No growth straight
 * after a rejection.
 */
export class PredictiveController {
  private previousAccepted = 0;
  private previousError = 1;

  constructor(
    /** The order q of the error estimate. */
    private readonly errorOrder: number,
    private readonly minFactor: number,
    private readonly maxFactor: number,
    private readonly safety = 0.9,
  ) {}

  reset(): void {
    this.previousAccepted = 0;
    this.previousError = 1;
  }

  /** The factor the error asks for, within the bounds of one step's change; a lower safety where the step was hard. */
  factorFor(error: number, safety = this.safety): number {
    if (!Number.isFinite(error)) return this.minFactor;
    const factor = error === 0 ? this.maxFactor : safety * pow(error, -1 / (this.errorOrder + 1));
    return Math.min(this.maxFactor, Math.max(this.minFactor, factor));
  }

  accepted(h: number, error: number, rejectedBefore: boolean, safety = this.safety): number {
    let factor = this.factorFor(error, safety);
    if (this.previousAccepted > 0 && error > 0) {
      const exponent = 1 / (this.errorOrder + 1);
      const predicted = this.safety * (h / this.previousAccepted) * pow(this.previousError / (error * error), exponent);
      factor = Math.min(factor, Math.min(this.maxFactor, Math.max(this.minFactor, predicted)));
    }
    this.previousAccepted = h;
    this.previousError = Math.max(1e-2, error);
    return rejectedBefore ? Math.min(1, factor) : factor;
  }
}
