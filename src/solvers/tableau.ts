import type { MethodName } from '../core/model';

/**
 * An explicit Runge–Kutta method as data (scipy's shape). Stage `stages` (one past the last) is
 * always f(t + h, y_new): the error estimate and the dense output may use it, and it becomes the
 * next step's first stage, so every method costs `stages` evaluations per accepted step.
 */
export interface Tableau {
  readonly name: MethodName;
  readonly title: string;
  readonly order: number;
  readonly stages: number;
  readonly c: readonly number[];
  /** Strictly lower-triangular rows: a[i][j] for j < i. */
  readonly a: readonly (readonly number[])[];
  readonly b: readonly number[];
  readonly error?: EmbeddedError | Dop853Error;
  readonly dense: HermiteDense | PolynomialDense | Dop853Dense;
  readonly controller?: ControllerConstants;
}

/** Error = h Σ e_i k_i over stages 0..stages (the last weight belongs to f(t+h, y_new)). */
export interface EmbeddedError {
  readonly kind: 'embedded';
  readonly errorOrder: number;
  readonly e: readonly number[];
}

/** DOP853's blend of a 5th- and a 3rd-order estimate (Hairer, Nørsett & Wanner). */
export interface Dop853Error {
  readonly kind: 'dop853';
  readonly errorOrder: number;
  readonly e5: readonly number[];
  readonly e3: readonly number[];
}

/** Cubic Hermite through (y0, f0) and (y1, f1): third order, continuous in y and y'. */
export interface HermiteDense {
  readonly kind: 'hermite';
}

/**
 * Stages that only the dense output needs. They follow stage `stages` (f(t + h, y_new)) and are
 * evaluated lazily, on the steps where an interpolated value is asked for.
 */
export interface ExtraStages {
  readonly extraC: readonly number[];
  /** Rows of the extra stages, over all previous stages (0..stages and earlier extras). */
  readonly extraA: readonly (readonly number[])[];
}

/**
 * y(t0 + x h) = y0 + h Σ_j (Σ_i k_i p[i][j]) x^(j+1), over stages 0..stages and then the extra
 * stages, if any (Verner's interpolants are of this form).
 */
export interface PolynomialDense {
  readonly kind: 'polynomial';
  readonly order: number;
  readonly p: readonly (readonly number[])[];
  readonly extra?: ExtraStages;
}

/** DOP853's 7th-order interpolant: three extra stages and the d matrix (rows for x^3..x^6 terms). */
export interface Dop853Dense extends ExtraStages {
  readonly kind: 'dop853';
  readonly order: number;
  readonly d: readonly (readonly number[])[];
}

/** The extra stages of a dense output, if it has any. */
export function extraStagesOf(dense: Tableau['dense']): ExtraStages | undefined {
  return dense.kind === 'dop853' ? dense : dense.kind === 'polynomial' ? dense.extra : undefined;
}

export interface ControllerConstants {
  readonly safety: number;
  readonly minFactor: number;
  readonly maxFactor: number;
  /** PI controller's β (Gustafsson); 0 gives the classic I controller. */
  readonly beta: number;
}
