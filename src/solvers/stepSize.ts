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
