import { ParamError } from '../core/params';
import type { MethodName } from '../core/model';
import { type JacobianSource, jacobianOf } from './jacobian';
import { LuFactorization } from './linalg';
import { type ImplicitOptions, ImplicitStepper } from './implicitStepper';
import { stepFloor, stepTowards } from './stepSize';
import type { Stepper, StepperProblem } from './stepper';

/**
 * A stiffly accurate Rosenbrock method in Hairer & Wanner's transformed form (Solving ODEs II,
 * IV.7): with W = I/(hγ) − J, stage i solves
 *   W k_i = f(t + c_i h, y + Σ_{j<i} a_ij k_j) + Σ_{j<i} (C_ij / h) k_j + h d_i ∂f/∂t,
 * the last stage's argument plus k_s is y_new, and k_s alone is the error estimate (the argument
 * of the last stage is the embedded solution). The dense output is
 *   (1 − θ) y0 + θ (y1 + (1 − θ)(K_1 + θ (K_2 + θ (K_3 + …)))), K_r = Σ_j H[r][j] k_j.
 */
export interface RosenbrockTableau {
  readonly name: MethodName;
  readonly title: string;
  readonly order: number;
  /** Order of the embedded solution: the step-size controller's exponent is 1 / (errorOrder + 1). */
  readonly errorOrder: number;
  readonly stages: number;
  readonly gamma: number;
  /** Strictly lower-triangular rows. */
  readonly a: readonly (readonly number[])[];
  readonly C: readonly (readonly number[])[];
  readonly c: readonly number[];
  readonly d: readonly number[];
  readonly H: readonly (readonly number[])[];
}

/** Bounds on one step's change of size (Hairer's RODAS uses 1/5 and 6). */
const MIN_FACTOR = 0.2;
const MAX_FACTOR = 6;
/**
 * The most states the dense Jacobian and LU are made for: at 500, a step's LU is about 4·10⁷
 * flops (tens of ms) and a finite-difference Jacobian 500 evaluations of f. Stiff systems of the
 * course (reaction networks, circuits) have a handful of states.
 */
export const ROSENBROCK_MAX_STATES = 500;
/** A singular iteration matrix halves the step this many times before the step is given up. */
const SINGULAR_RETRIES = 8;

/**
 * The engine's implicit stepper. A Jacobian (the problem's own, or finite differences) and one LU
 * factorisation of W per step: a Rosenbrock method keeps its order only with the Jacobian at the
 * step's start. After a rejected step the Jacobian is kept and only W is factored again for the
 * smaller step. ∂f/∂t is taken by a forward difference with each Jacobian (one evaluation of f),
 * so non-autonomous problems (a driven system) keep the method's order. All storage is allocated
 * in the constructor; a step allocates nothing.
 */
export class Rosenbrock extends ImplicitStepper implements Stepper {
  private readonly source: JacobianSource;
  private readonly jacobian: Float64Array;
  private readonly iteration: Float64Array;
  private readonly lu: LuFactorization;
  /** Stage increments k_i, stage i at i·n. */
  private readonly stageData: Float64Array;
  /** Views of stageData, one a stage, made once: a step allocates nothing. */
  private readonly stages: Float64Array[];
  private readonly stageSlope: Float64Array;
  private readonly yNew: Float64Array;
  private readonly timeDerivative: Float64Array;
  /** K_r of the dense output, one row a term. */
  private readonly denseRows: Float64Array[];
  private denseReady = false;
  /** The Jacobian (and ∂f/∂t) belong to the current (t, y): kept across a rejected step. */
  private jacobianCurrent = false;
  private readonly a: Float64Array[];
  private readonly C: Float64Array[];

  constructor(
    readonly tableau: RosenbrockTableau,
    problem: StepperProblem,
    options: ImplicitOptions,
  ) {
    super(problem, options, tableau.errorOrder, { min: MIN_FACTOR, max: MAX_FACTOR });
    const n = problem.n;
    if (n > ROSENBROCK_MAX_STATES)
      throw new ParamError(
        'method',
        tableau.name,
        `an explicit method for ${n} states: ${tableau.name}'s dense Jacobian allows at most ${ROSENBROCK_MAX_STATES}`,
      );
    // Increments on the scale of atol (but not below the smallest normal numbers' reach).
    this.source = jacobianOf(problem, Math.max(options.atol, 1e-200));
    this.jacobian = new Float64Array(n * n);
    this.iteration = new Float64Array(n * n);
    this.lu = new LuFactorization(n, 0);
    this.stageData = new Float64Array(tableau.stages * n);
    this.stages = Array.from({ length: tableau.stages }, (_, i) => this.stageData.subarray(i * n, (i + 1) * n));
    this.stageSlope = new Float64Array(n);
    this.yNew = new Float64Array(n);
    this.timeDerivative = new Float64Array(n);
    this.denseRows = tableau.H.map(() => new Float64Array(n));
    this.a = tableau.a.map((row) => Float64Array.from(row));
    this.C = tableau.C.map((row) => Float64Array.from(row));
  }

  protected forgetHistory(): void {
    this.jacobianCurrent = false;
    this.denseReady = false;
  }

  step(tBound: number): boolean {
    if (this.failure) return false;
    const { n } = this;
    this.yOld.set(this.y);
    this.fStart.set(this.fEnd);
    this.tOld = this.t;
    if (!this.jacobianCurrent) this.formJacobian();
    let rejectedBefore = false;
    let singular = 0;
    for (;;) {
      const h = stepTowards(this.hNext, this.t, tBound, this.options.maxStep);
      const landing = h === tBound - this.t;
      if (!(h > stepFloor(this.t))) {
        this.failure = `the step size fell to ${h.toExponential(2)} s at t = ${Number(this.t.toPrecision(10))} s: the solution is blowing up or is not smooth there`;
        return false;
      }
      if (!this.factor(h)) {
        if (++singular > SINGULAR_RETRIES) {
          this.failure = `the iteration matrix I/(hγ) − J stayed singular at t = ${Number(this.t.toPrecision(10))} s, down to h = ${h.toExponential(2)} s`;
          return false;
        }
        this.hNext = h / 2;
        continue;
      }
      const error = this.attempt(h);
      const fixed = this.options.fixedStep !== undefined;
      if (error <= 1 || (fixed && Number.isFinite(error))) {
        if (!fixed) this.hNext = h * this.controller.accepted(h, error, rejectedBefore);
        this.t = landing ? tBound : this.t + h;
        this.hLast = h;
        for (let i = 0; i < n; i++) this.y[i] = this.yNew[i]!;
        this.derivative(this.t, this.y, this.fEnd);
        this.evaluations++;
        this.steps++;
        this.jacobianCurrent = false;
        this.denseReady = false;
        return true;
      }
      this.rejected++;
      rejectedBefore = true;
      this.hNext = h * this.controller.factorFor(error);
    }
  }

  denseAtOffset(offset: number, out: Float64Array): void {
    const { n, yOld, y } = this;
    const h = this.hLast;
    if (h === 0) {
      out.set(y);
      return;
    }
    if (!this.denseReady) this.prepareDense();
    const theta = offset / h;
    const rest = 1 - theta;
    const rows = this.denseRows;
    const last = rows.length - 1;
    for (let i = 0; i < n; i++) {
      let accumulator = rows[last]![i]!;
      for (let r = last - 1; r >= 0; r--) accumulator = rows[r]![i]! + theta * accumulator;
      out[i] = rest * yOld[i]! + theta * (y[i]! + rest * accumulator);
    }
  }

  /** J and ∂f/∂t at (t, y), with f(t, y) known. */
  private formJacobian(): void {
    const { n, t, y, fStart, timeDerivative, argument } = this;
    const before = this.source.evaluations;
    this.source.evaluate(t, y, this.jacobian, fStart);
    this.evaluations += this.source.evaluations - before;
    this.jacobians++;
    // ∂f/∂t by a forward difference, the increment of Hairer's RODAS for a non-autonomous problem,
    // but at least 16 ulps of t: past t ≈ 1.8e13 s RODAS's increment is below t's last digit,
    // t + δ rounds to t, and the difference quotient is 0/0 (Robertson on the page at 6e16 s).
    const delta = Math.max(Math.sqrt(Number.EPSILON * Math.max(1e-5, Math.abs(t))), 16 * Number.EPSILON * Math.abs(t));
    const shifted = t + delta;
    argument.set(y);
    this.derivative(shifted, argument, timeDerivative);
    this.evaluations++;
    const step = shifted - t;
    for (let i = 0; i < n; i++) timeDerivative[i] = (timeDerivative[i]! - fStart[i]!) / step;
    this.jacobianCurrent = true;
  }

  /** Factors W = I/(hγ) − J; false when it is singular. */
  private factor(h: number): boolean {
    const { n, jacobian, iteration } = this;
    const diagonal = 1 / (h * this.tableau.gamma);
    for (let i = 0; i < n * n; i++) iteration[i] = -jacobian[i]!;
    for (let i = 0; i < n; i++) iteration[i * n + i]! += diagonal;
    this.factorizations++;
    return this.lu.factor(iteration);
  }

  /** The stages of a step of size h; returns its scaled error norm (∞ when anything is not finite). */
  private attempt(h: number): number {
    const { n, y, stageData, argument, stageSlope, yNew, timeDerivative, fStart, a, C, lu } = this;
    const { c, d, stages } = this.tableau;
    for (let s = 0; s < stages; s++) {
      const k = this.stages[s]!;
      if (s === 0) stageSlope.set(fStart);
      else {
        argument.set(y);
        const row = a[s]!;
        for (let j = 0; j < s; j++) {
          const weight = row[j]!;
          if (weight === 0) continue;
          const offset = j * n;
          for (let i = 0; i < n; i++) argument[i]! += weight * stageData[offset + i]!;
        }
        this.derivative(this.t + c[s]! * h, argument, stageSlope);
        this.evaluations++;
      }
      const hd = h * d[s]!;
      for (let i = 0; i < n; i++) k[i] = stageSlope[i]! + hd * timeDerivative[i]!;
      const coupling = C[s]!;
      for (let j = 0; j < s; j++) {
        const weight = coupling[j]! / h;
        if (weight === 0) continue;
        const offset = j * n;
        for (let i = 0; i < n; i++) k[i]! += weight * stageData[offset + i]!;
      }
      lu.solve(k);
    }
    // Stiffly accurate: the last stage's argument is the embedded solution, and y_new = it + k_s.
    const last = (stages - 1) * n;
    const { rtol, atol } = this.options;
    let sum = 0;
    for (let i = 0; i < n; i++) {
      const estimate = stageData[last + i]!;
      yNew[i] = argument[i]! + estimate;
      const scale = atol + rtol * Math.max(Math.abs(y[i]!), Math.abs(yNew[i]!));
      const ratio = estimate / scale;
      sum += ratio * ratio;
    }
    const norm = Math.sqrt(sum / n);
    return Number.isFinite(norm) ? norm : Number.POSITIVE_INFINITY;
  }

  private prepareDense(): void {
    const { n, stageData } = this;
    const H = this.tableau.H;
    for (let r = 0; r < H.length; r++) {
      const row = this.denseRows[r]!;
      row.fill(0);
      const weights = H[r]!;
      for (let j = 0; j < weights.length; j++) {
        const weight = weights[j]!;
        if (weight === 0) continue;
        const offset = j * n;
        for (let i = 0; i < n; i++) row[i]! += weight * stageData[offset + i]!;
      }
    }
    this.denseReady = true;
  }
}
