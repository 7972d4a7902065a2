import type { MethodName } from '../core/model';
import { pow } from '../core/libm';
import { ParamError } from '../core/params';
import { type JacobianSource, jacobianOf } from './jacobian';
import { LuFactorization } from './linalg';
import { type RadauTableau, radauTableau } from './radauTableau';
import { type ImplicitOptions, ImplicitStepper } from './implicitStepper';
import { stepFloor, stepTowards } from './stepSize';
import type { Stepper, StepperProblem } from './stepper';

/** Bounds on one step's change of size: RADAU5's 1/5 and 8. */
const MIN_FACTOR = 0.2;
const MAX_FACTOR = 8;
/** After a rejected first step the guess was far off: RADAU5 cuts it tenfold. */
const FIRST_STEP_CUT = 0.1;
/** Newton contracting slower than this is diverging. */
const DIVERGING = 0.99;
/** Newton contracting faster than this keeps its Jacobian for the next step (RADAU5's `thet`). */
const KEEP_JACOBIAN = 0.001;
/** A step-size change inside [1, 1.2] is not worth a new LU: the step keeps its size (RADAU5's `quot1`, `quot2`). */
const KEEP_STEP_RANGE = 1.2;
/** The most unknowns of the coupled Newton system (stages × states) that its dense LU is made for. */
const MAX_SYSTEM_SIZE = 500;

/** The most states Radau IIA with this many stages takes. */
export function radauMaxStates(stages: number): number {
  return Math.floor(MAX_SYSTEM_SIZE / stages);
}
/** A singular iteration matrix halves the step this many times before the step is given up. */
const SINGULAR_RETRIES = 8;

/** What a simplified Newton iteration ended with. */
const enum Newton {
  Converged,
  /** Too slow, diverging, or not finite: retry with `newtonCut` times the step. */
  Failed,
}

/**
 * Radau IIA with s stages as a stepper (Hairer & Wanner, Solving ODEs II, IV.8; their RADAU5 for
 * s = 3, and its successor RADAU for higher orders): the stage increments Z solve
 * Z = h (A ⊗ I) F(y0 + Z) by simplified Newton iterations on A⁻¹Z/h = F(Z), whose matrix
 * (A⁻¹/h ⊗ I − I ⊗ J) is factored whole, as one dense LU of s·n unknowns. RADAU5 instead
 * diagonalises A⁻¹ into one real and (s − 1)/2 complex n×n systems, which is cheaper for large n;
 * for the few states of the course's stiff models the whole system is a matter of microseconds.
 *
 * The step's controls are RADAU5's: Newton's start from the last step's collocation polynomial,
 * its convergence rate θ and stopping test, a Jacobian kept while Newton converges fast, an LU
 * kept while the step size hardly changes, a safety factor that falls with the Newton iterations
 * a step took, and Gustafsson's predictive controller. All storage is allocated in the
 * constructor; a step allocates nothing.
 */
export class RadauIIA extends ImplicitStepper implements Stepper {
  readonly tableau: RadauTableau;
  private readonly stages: number;
  private readonly size: number;
  private readonly source: JacobianSource;
  private readonly jacobian: Float64Array;
  private readonly system: Float64Array;
  private readonly systemLu: LuFactorization;
  private readonly filter: Float64Array;
  private readonly filterLu: LuFactorization;
  /** Stage increments Z_i = Y_i − y0, stage i at i·n. */
  private readonly Z: Float64Array;
  private readonly correction: Float64Array;
  private readonly stageSlopes: Float64Array;
  /** Views of stageSlopes, one a stage, made once: a step allocates nothing. */
  private readonly stageSlopeViews: Float64Array[];
  private readonly slope: Float64Array;
  private readonly errorVector: Float64Array;
  /**
   * The last step's collocation polynomial as u(θ) = y0 + θ (Z_s + (θ − 1) q(θ)), exact at both
   * ends: `increment` is Z_s = y1 − y0, and `quotient` holds q's s − 1 coefficients, power m at m·n.
   */
  private readonly increment: Float64Array;
  private readonly quotient: Float64Array;
  private havePolynomial = false;
  private readonly newtonTolerance: number;
  private readonly maxNewton: number;
  /** A Jacobian to iterate with, and whether it was formed at this step's start. */
  private jacobianValid = false;
  private jacobianFresh = false;
  /** The step size the LUs belong to (NaN: none, or the Jacobian changed since). */
  private factoredFor = Number.NaN;
  /** Newton's last contraction rate, and faccon, RADAU5's running estimate of θ/(1 − θ). */
  private theta = 0;
  private contraction = 1;
  private newtonCut = 0.5;
  private newtonIterations = 0;
  private firstAttempt = true;

  constructor(
    readonly name: MethodName,
    stages: number,
    problem: StepperProblem,
    options: ImplicitOptions,
  ) {
    super(problem, options, stages, { min: MIN_FACTOR, max: MAX_FACTOR });
    const n = problem.n;
    const size = stages * n;
    if (n > radauMaxStates(stages))
      throw new ParamError(
        'method',
        name,
        `an explicit method for ${n} states: ${name}'s Newton system of ${stages} stages × ${n} states allows at most ${MAX_SYSTEM_SIZE} unknowns (${radauMaxStates(stages)} states)`,
      );
    this.tableau = radauTableau(stages);
    this.stages = stages;
    this.size = size;
    this.source = jacobianOf(problem, Math.max(options.atol, 1e-200));
    this.jacobian = new Float64Array(n * n);
    this.system = new Float64Array(size * size);
    this.systemLu = new LuFactorization(size);
    this.filter = new Float64Array(n * n);
    this.filterLu = new LuFactorization(n);
    this.Z = new Float64Array(size);
    this.correction = new Float64Array(size);
    this.stageSlopes = new Float64Array(size);
    this.stageSlopeViews = Array.from({ length: stages }, (_, s) => this.stageSlopes.subarray(s * n, (s + 1) * n));
    this.slope = new Float64Array(n);
    this.errorVector = new Float64Array(n);
    this.increment = new Float64Array(n);
    this.quotient = new Float64Array(size - n);
    // RADAU5's stopping test for Newton, and its iteration limit, longer for more stages.
    this.newtonTolerance = Math.max((10 * Number.EPSILON) / options.rtol, Math.min(0.03, Math.sqrt(options.rtol)));
    this.maxNewton = 7 + Math.floor(2.5 * (stages - 3));
  }

  protected forgetHistory(): void {
    this.havePolynomial = false;
    this.jacobianValid = false;
    // The state jumped: what the controller and Newton learnt before the jump no longer holds.
    this.controller.reset();
    this.contraction = 1;
    this.firstAttempt = true;
  }

  step(tBound: number): boolean {
    if (this.failure) return false;
    this.yOld.set(this.y);
    this.fStart.set(this.fEnd);
    this.tOld = this.t;
    this.jacobianFresh = false;
    const fixed = this.options.fixedStep !== undefined;
    let rejectedBefore = false;
    let singular = 0;
    for (;;) {
      const h = stepTowards(this.hNext, this.t, tBound, this.options.maxStep);
      const landing = h === tBound - this.t;
      if (!(h > stepFloor(this.t))) {
        this.failure = `the step size fell to ${h.toExponential(2)} s at t = ${Number(this.t.toPrecision(10))} s: the solution is blowing up or is not smooth there`;
        return false;
      }
      if (!this.jacobianValid) this.formJacobian();
      if (h !== this.factoredFor && !this.factor(h)) {
        if (++singular > SINGULAR_RETRIES) {
          this.failure = `the Newton matrix A⁻¹/h ⊗ I − I ⊗ J stayed singular at t = ${Number(this.t.toPrecision(10))} s, down to h = ${h.toExponential(2)} s`;
          return false;
        }
        this.hNext = h / 2;
        continue;
      }
      if (this.solveStages(h) === Newton.Failed) {
        this.rejected++;
        rejectedBefore = true;
        this.hNext = h * this.newtonCut;
        // A Jacobian from an earlier step may be why: form one here before trying again.
        if (!this.jacobianFresh) this.jacobianValid = false;
        continue;
      }
      const error = this.estimateError(h, rejectedBefore);
      // Fewer Newton iterations, more trust in the error estimate (RADAU5's `fac`).
      const hardest = 2 * this.maxNewton;
      const safety = Math.min(0.9, (0.9 * (hardest + 1)) / (hardest + this.newtonIterations));
      if (error <= 1 || (fixed && Number.isFinite(error))) {
        this.accept(h, landing ? tBound : this.t + h);
        if (fixed) {
          this.hNext = this.options.fixedStep!;
          return true;
        }
        let hNew = h * this.controller.accepted(h, error, rejectedBefore, safety);
        this.jacobianValid = this.theta <= KEEP_JACOBIAN;
        if (this.jacobianValid && hNew >= h && hNew <= KEEP_STEP_RANGE * h) hNew = h;
        this.hNext = hNew;
        return true;
      }
      this.rejected++;
      rejectedBefore = true;
      this.hNext = h * (this.firstAttempt ? FIRST_STEP_CUT : this.controller.factorFor(error, safety));
      if (!this.jacobianFresh) this.jacobianValid = false;
    }
  }

  denseAtOffset(offset: number, out: Float64Array): void {
    const h = this.hLast;
    if (h === 0) {
      out.set(this.y);
      return;
    }
    this.polynomialAt(offset / h, this.yOld, out);
  }

  /** base + θ (Z_s + (θ − 1) q(θ)): u(θ) with base y0; u(θ) − y0 without one. */
  private polynomialAt(theta: number, base: Float64Array | null, out: Float64Array, outOffset = 0): void {
    const { n, stages, increment, quotient } = this;
    const top = (stages - 2) * n;
    for (let i = 0; i < n; i++) {
      let accumulator = quotient[top + i]!;
      for (let m = top - n; m >= 0; m -= n) accumulator = quotient[m + i]! + theta * accumulator;
      const value = theta * (increment[i]! + (theta - 1) * accumulator);
      out[outOffset + i] = base ? base[i]! + value : value;
    }
  }

  private accept(h: number, tNew: number): void {
    const { n, stages, Z, y, yOld } = this;
    const last = (stages - 1) * n;
    for (let i = 0; i < n; i++) y[i] = yOld[i]! + Z[last + i]!;
    this.t = tNew;
    this.hLast = h;
    this.derivative(this.t, y, this.fEnd);
    this.evaluations++;
    this.steps++;
    this.firstAttempt = false;
    // The collocation polynomial y0 + Σ_k θ^k D_k, D_k = Σ_j P[j][k] Z_j, divided as u(θ) =
    // y0 + θ (Z_s + (θ − 1) q(θ)): q_m = Σ_{k ≥ m+2} D_k (synthetic division by θ − 1).
    const { dense } = this.tableau;
    const { increment, quotient } = this;
    for (let i = 0; i < n; i++) {
      increment[i] = Z[last + i]!;
      let tail = 0;
      for (let k = stages; k >= 2; k--) {
        let coefficient = 0;
        for (let j = 0; j < stages; j++) coefficient += dense[j * stages + k - 1]! * Z[j * n + i]!;
        tail += coefficient;
        quotient[(k - 2) * n + i] = tail;
      }
    }
    this.havePolynomial = true;
  }

  /** J at the step's start, with f(t, y) known; the LUs then belong to an old J. */
  private formJacobian(): void {
    const before = this.source.evaluations;
    this.source.evaluate(this.t, this.y, this.jacobian, this.fStart);
    this.evaluations += this.source.evaluations - before;
    this.jacobians++;
    this.jacobianValid = true;
    this.jacobianFresh = true;
    this.factoredFor = Number.NaN;
  }

  /** Factors the Newton matrix A⁻¹/h ⊗ I − I ⊗ J and the error filter I − hγ0 J; false when singular. */
  private factor(h: number): boolean {
    const { n, stages, size, system, jacobian, filter } = this;
    const { inverseA, gamma0 } = this.tableau;
    system.fill(0);
    for (let i = 0; i < stages; i++)
      for (let j = 0; j < stages; j++) {
        const diagonal = inverseA[i * stages + j]! / h;
        const block = i * n * size + j * n;
        for (let k = 0; k < n; k++) {
          const row = block + k * size;
          if (i === j) for (let l = 0; l < n; l++) system[row + l] = -jacobian[k * n + l]!;
          system[row + k]! += diagonal;
        }
      }
    const hGamma = h * gamma0;
    for (let i = 0; i < n * n; i++) filter[i] = -hGamma * jacobian[i]!;
    for (let i = 0; i < n; i++) filter[i * n + i]! += 1;
    this.factorizations += 2;
    this.factoredFor = Number.NaN;
    if (!this.systemLu.factor(system) || !this.filterLu.factor(filter)) return false;
    this.factoredFor = h;
    return true;
  }

  /** RMS of v / (atol + rtol |y0|) over every entry, stage by stage. */
  private stageNorm(v: Float64Array): number {
    const { n, stages, yOld } = this;
    const { rtol, atol } = this.options;
    let sum = 0;
    for (let s = 0; s < stages; s++)
      for (let i = 0; i < n; i++) {
        const ratio = v[s * n + i]! / (atol + rtol * Math.abs(yOld[i]!));
        sum += ratio * ratio;
      }
    return Math.sqrt(sum / (stages * n));
  }

  /** Simplified Newton on the stage equations, from the last step's collocation polynomial. */
  private solveStages(h: number): Newton {
    const { n, stages, Z, correction, stageSlopes, stageSlopeViews, argument, yOld } = this;
    const { c, inverseA } = this.tableau;
    if (this.havePolynomial) {
      // Z_s = u(1 + c_s·h/hLast) − y1, y1 = y0 + Z_s of the last step.
      const ratio = h / this.hLast;
      for (let s = 0; s < stages; s++) {
        this.polynomialAt(1 + c[s]! * ratio, null, Z, s * n);
        for (let i = 0; i < n; i++) Z[s * n + i]! -= this.increment[i]!;
      }
    } else Z.fill(0);

    const tolerance = this.newtonTolerance;
    const limit = this.maxNewton;
    this.contraction = pow(Math.max(this.contraction, Number.EPSILON), 0.8);
    let previousNorm = 0;
    let previousRatio = 0;
    for (let iteration = 0; ; iteration++) {
      if (iteration >= limit) {
        this.newtonCut = 0.5;
        return Newton.Failed;
      }
      for (let s = 0; s < stages; s++) {
        for (let i = 0; i < n; i++) argument[i] = yOld[i]! + Z[s * n + i]!;
        this.derivative(this.tOld + c[s]! * h, argument, stageSlopeViews[s]!);
      }
      this.evaluations += stages;
      // The residual F(Z) − A⁻¹Z/h, corrected through the factored matrix.
      for (let s = 0; s < stages; s++)
        for (let i = 0; i < n; i++) {
          let value = stageSlopes[s * n + i]!;
          for (let j = 0; j < stages; j++) value -= (inverseA[s * stages + j]! / h) * Z[j * n + i]!;
          correction[s * n + i] = value;
        }
      this.systemLu.solve(correction);
      const norm = this.stageNorm(correction);
      if (!Number.isFinite(norm)) {
        this.newtonCut = 0.5;
        return Newton.Failed;
      }
      // RADAU5 judges the rate from the second iteration to the last but one.
      if (iteration >= 1 && iteration < limit - 1) {
        const ratio = norm / previousNorm;
        this.theta = iteration === 1 ? ratio : Math.sqrt(ratio * previousRatio);
        previousRatio = ratio;
        if (!(this.theta < DIVERGING)) {
          this.newtonCut = 0.5;
          return Newton.Failed;
        }
        this.contraction = this.theta / (1 - this.theta);
        // Where the iterations left would not reach the tolerance, a smaller step will.
        const remaining = limit - 2 - iteration;
        const shortfall = (this.contraction * norm * pow(this.theta, remaining)) / tolerance;
        if (shortfall >= 1) {
          const q = Math.max(1e-4, Math.min(20, shortfall));
          this.newtonCut = 0.8 * pow(q, -1 / (4 + remaining));
          return Newton.Failed;
        }
      }
      previousNorm = Math.max(norm, Number.EPSILON);
      for (let k = 0; k < this.size; k++) Z[k]! += correction[k]!;
      if (this.contraction * norm <= tolerance) {
        if (iteration === 0) this.theta = 0;
        this.newtonIterations = iteration + 1;
        return Newton.Converged;
      }
    }
  }

  /**
   * The filtered error estimate (I − hγ0 J)⁻¹ (γ0 h f(t0, y0) + Σ_j e_j Z_j) of RADAU5, scaled by
   * atol + rtol·max(|y0|, |y1|). Where it rejects the first step or a step already rejected, it
   * is taken again with f at y0 + the estimate, which damps the stiff components that the first
   * filter lets through (Hairer & Wanner IV.8).
   */
  private estimateError(h: number, rejectedBefore: boolean): number {
    const first = this.filtered(h, this.fStart);
    if (first <= 1 || !(this.firstAttempt || rejectedBefore) || !Number.isFinite(first)) return first;
    const { n, argument, yOld, errorVector, slope } = this;
    for (let i = 0; i < n; i++) argument[i] = yOld[i]! + errorVector[i]!;
    this.derivative(this.tOld, argument, slope);
    this.evaluations++;
    return this.filtered(h, slope);
  }

  private filtered(h: number, slope: Float64Array): number {
    const { n, stages, Z, errorVector, yOld } = this;
    const { errorWeights, gamma0 } = this.tableau;
    const { rtol, atol } = this.options;
    const last = (stages - 1) * n;
    for (let i = 0; i < n; i++) {
      let value = gamma0 * h * slope[i]!;
      for (let j = 0; j < stages; j++) value += errorWeights[j]! * Z[j * n + i]!;
      errorVector[i] = value;
    }
    this.filterLu.solve(errorVector);
    let sum = 0;
    for (let i = 0; i < n; i++) {
      const scale = atol + rtol * Math.max(Math.abs(yOld[i]!), Math.abs(yOld[i]! + Z[last + i]!));
      const ratio = errorVector[i]! / scale;
      sum += ratio * ratio;
    }
    const norm = Math.sqrt(sum / n);
    return Number.isFinite(norm) ? norm : Number.POSITIVE_INFINITY;
  }
}
