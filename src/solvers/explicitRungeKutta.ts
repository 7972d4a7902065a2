import { pow } from '../core/libm';
import { firstStep, stepFloor, stepTowards } from './stepSize';
import { StiffnessWatch, realStabilityLimit } from './stiffness';
import type { Derivative, Stepper } from './stepper';
import { type ExtraStages, type Tableau, extraStagesOf } from './tableau';

export interface StepperOptions {
  rtol: number;
  atol: number;
  /** Step of a method without an error estimate (or of any method when `adaptive` is false). */
  fixedStep: number;
  maxStep?: number;
  /** Defaults to whether the tableau has an error estimate; false forces fixed steps (order tests). */
  adaptive?: boolean;
}

/** Sparse row of a Runge–Kutta matrix: only non-zero coefficients are visited. */
interface SparseRow {
  readonly index: Int32Array;
  readonly value: Float64Array;
}

function sparse(row: readonly number[]): SparseRow {
  const index: number[] = [];
  const value: number[] = [];
  row.forEach((coefficient, j) => {
    if (coefficient !== 0) {
      index.push(j);
      value.push(coefficient);
    }
  });
  return { index: Int32Array.from(index), value: Float64Array.from(value) };
}

/**
 * One stepper for every explicit Runge–Kutta tableau: fixed step when the tableau has no error
 * estimate, otherwise adaptive with the scaled RMS norm (atol + rtol·max(|y|, |y_new|)) and a PI
 * step-size controller. All work arrays are allocated once in the constructor.
 *
 * After `step()` the interval [tOld, t] is the last accepted step and `denseAt` interpolates inside
 * it; the interpolant stays valid until the next call to `step()` or `restart()`.
 */
export class ExplicitRungeKutta implements Stepper {
  readonly n: number;
  t = 0;
  tOld = 0;
  readonly y: Float64Array;
  readonly yOld: Float64Array;
  /** Length of the last accepted step. */
  hLast = 0;
  steps = 0;
  rejected = 0;
  evaluations = 0;
  /** Set when a step cannot be taken (step size underflow, non-finite values). */
  failure: string | null = null;
  /** Scaled error norm of the last accepted step (0 for fixed-step methods). */
  lastError = 0;
  /** Where the problem proved stiff for this method, or null (see `watchStiffness`). */
  stiffAt: number | null = null;

  /** All stages in one array (stage s at s·n), so the hot loops index one buffer. */
  private readonly stageData: Float64Array;
  /** Views of stageData, one a stage, for the derivative to write into. */
  private readonly k: Float64Array[];
  private readonly rows: SparseRow[];
  private readonly bRow: SparseRow;
  private readonly argument: Float64Array;
  private readonly yNew: Float64Array;
  private readonly denseRows: Float64Array[];
  private denseReady = false;
  private hermiteReady = false;
  private readonly hermite: [Float64Array, Float64Array, Float64Array];
  private firstStageStale = false;
  private hNext = 0;
  private errorPrevious = 1e-4;
  private readonly alpha: number;
  private readonly beta: number;
  private readonly safety: number;
  private readonly minFactor: number;
  private readonly maxFactor: number;
  private readonly extraStages: ExtraStages | undefined;
  private readonly extraRows: SparseRow[];
  private readonly errorRow: SparseRow | null;
  private readonly nodes: Float64Array;
  private readonly adaptive: boolean;
  /**
   * The last stage evaluated at t + h (node 1), whose argument is kept: with f(t + h, y_new) it
   * gives the step's h·|λ| for the stiffness test. −1 when the tableau has no such stage.
   */
  private readonly stiffStage: number;
  private readonly stiffArgument: Float64Array;
  private readonly stiffness: StiffnessWatch;

  constructor(
    readonly tableau: Tableau,
    private readonly derivative: Derivative,
    n: number,
    private readonly options: StepperOptions,
  ) {
    this.n = n;
    this.extraStages = extraStagesOf(tableau.dense);
    this.extraRows = this.extraStages?.extraA.map(sparse) ?? [];
    const stageCount = tableau.stages + 1 + this.extraRows.length;
    this.stageData = new Float64Array(stageCount * n);
    this.k = Array.from({ length: stageCount }, (_, s) => this.stageData.subarray(s * n, (s + 1) * n));
    this.rows = tableau.a.map(sparse);
    this.bRow = sparse(tableau.b);
    this.nodes = Float64Array.from(tableau.c);
    this.errorRow = tableau.error?.kind === 'embedded' ? sparse(tableau.error.e) : null;
    this.argument = new Float64Array(n);
    this.yNew = new Float64Array(n);
    this.hermite = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
    this.y = new Float64Array(n);
    this.yOld = new Float64Array(n);
    const denseTerms =
      tableau.dense.kind === 'polynomial' ? tableau.dense.p[0]!.length : tableau.dense.kind === 'dop853' ? 7 : 0;
    this.denseRows = Array.from({ length: denseTerms }, () => new Float64Array(n));
    this.adaptive = options.adaptive ?? tableau.error !== undefined;
    const controller = tableau.controller ?? { safety: 0.9, minFactor: 0.2, maxFactor: 10, beta: 0 };
    this.beta = controller.beta;
    this.alpha = tableau.error ? 1 / (tableau.error.errorOrder + 1) - 0.75 * controller.beta : 0;
    this.safety = controller.safety;
    this.minFactor = controller.minFactor;
    this.maxFactor = controller.maxFactor;
    this.stiffStage = tableau.c.lastIndexOf(1, tableau.stages - 1);
    this.stiffArgument = new Float64Array(this.stiffStage > 0 ? n : 0);
    this.stiffness = new StiffnessWatch(stabilityLimitOf(tableau));
  }

  /** Starts a new integration at (t0, y0), choosing the first step as Hairer et al. do. */
  reset(t0: number, y0: Float64Array): void {
    this.steps = 0;
    this.rejected = 0;
    this.evaluations = 0;
    this.failure = null;
    this.errorPrevious = 1e-4;
    this.stiffAt = null;
    this.stiffness.reset();
    this.restart(t0, y0);
    this.hNext = this.adaptive ? this.initialStep() : this.options.fixedStep;
  }

  /** Continues from a new state (after an impact), keeping the step size and the counters. */
  restart(t: number, y: Float64Array): void {
    this.t = t;
    this.tOld = t;
    this.hLast = 0;
    this.y.set(y);
    this.yOld.set(y);
    this.derivative(t, this.y, this.k[0]!);
    this.evaluations++;
    this.firstStageStale = false;
    this.denseReady = false;
    this.hermiteReady = false;
  }

  /**
   * Takes one accepted step that does not pass tBound. Returns false, with `failure` set, when no
   * step can be taken.
   */
  step(tBound: number): boolean {
    if (this.failure) return false;
    if (this.firstStageStale) {
      // FSAL: the last step's f(t + h, y_new) is this step's first stage.
      copy(this.k[0]!, this.k[this.tableau.stages]!, this.n);
      this.firstStageStale = false;
    }
    copy(this.yOld, this.y, this.n);
    this.tOld = this.t;
    let rejectedBefore = false;
    for (;;) {
      const h = stepTowards(this.hNext, this.t, tBound, this.options.maxStep);
      const landing = h === tBound - this.t;
      if (!(h > stepFloor(this.t))) {
        this.failure = `the step size fell to ${h.toExponential(2)} s at t = ${Number(this.t.toPrecision(10))} s: the solution is blowing up or the problem is too stiff for an explicit method`;
        return false;
      }
      this.attempt(h);
      if (!this.adaptive) {
        this.lastError = this.tableau.error ? this.errorNorm(h) : 0;
        if (!this.finite()) {
          this.failure = `the solution became non-finite at t = ${Number((this.t + h).toPrecision(10))} s`;
          return false;
        }
        this.accept(h, landing ? tBound : this.t + h);
        return true;
      }
      const error = this.errorNorm(h);
      if (error <= 1) {
        this.lastError = error;
        let factor =
          error === 0 ? this.maxFactor : this.safety * pow(error, -this.alpha) * pow(this.errorPrevious, this.beta);
        factor = Math.min(rejectedBefore ? 1 : this.maxFactor, Math.max(this.minFactor, factor));
        this.errorPrevious = Math.max(error, 1e-4);
        this.accept(h, landing ? tBound : this.t + h);
        this.hNext = h * factor;
        return true;
      }
      this.rejected++;
      rejectedBefore = true;
      const factor = Number.isFinite(error)
        ? Math.max(this.minFactor, this.safety * pow(error, -this.alpha))
        : this.minFactor;
      this.hNext = h * factor;
    }
  }

  /** f(tOld, yOld) of the last step. */
  get slopeAtStart(): Float64Array {
    return this.k[0]!;
  }

  /** f(t, y) at the end of the last step. */
  get slopeAtEnd(): Float64Array {
    return this.k[this.tableau.stages]!;
  }

  /** Writes y(t) for t in [tOld, t] from the last step's continuous extension. */
  denseAt(time: number, out: Float64Array): void {
    this.denseAtOffset(time - this.tOld, out);
  }

  /**
   * Writes y(tOld + offset). Root finders work in the offset, which carries far more digits than
   * the absolute time late in a run: the state at an event is then accurate to round-off even
   * where t itself is only known to an ulp of t.
   */
  denseAtOffset(offset: number, out: Float64Array): void {
    const { n, yOld } = this;
    const h = this.hLast;
    if (h === 0) {
      out.set(this.y);
      return;
    }
    if (!this.denseReady) this.prepareDense();
    const x = offset / h;
    const dense = this.tableau.dense;
    if (dense.kind === 'hermite') {
      this.hermiteAtOffset(offset, out);
    } else if (dense.kind === 'polynomial') {
      const rows = this.denseRows;
      const last = rows.length - 1;
      for (let i = 0; i < n; i++) {
        let accumulator = rows[last]![i]!;
        for (let j = last - 1; j >= 0; j--) accumulator = accumulator * x + rows[j]![i]!;
        out[i] = yOld[i]! + h * x * accumulator;
      }
    } else {
      const rows = this.denseRows;
      const oneMinusX = 1 - x;
      for (let i = 0; i < n; i++) {
        let accumulator = 0;
        for (let r = rows.length - 1, even = true; r >= 0; r--, even = !even) {
          accumulator += rows[r]![i]!;
          accumulator *= even ? x : oneMinusX;
        }
        out[i] = yOld[i]! + accumulator;
      }
    }
  }

  /** The cubic Hermite interpolant through the step's ends (RK4's dense output). */
  private hermiteAtOffset(offset: number, out: Float64Array): void {
    const { n, yOld } = this;
    const h = this.hLast;
    if (!this.hermiteReady) this.prepareHermite();
    const x = h === 0 ? 0 : offset / h;
    const c1 = this.hermite[0];
    const c2 = this.hermite[1];
    const c3 = this.hermite[2];
    for (let i = 0; i < n; i++) out[i] = yOld[i]! + x * (c1[i]! + x * (c2[i]! + x * c3[i]!));
  }

  private prepareHermite(): void {
    const { n, yOld, y } = this;
    const h = this.hLast;
    const f0 = this.k[0]!;
    const f1 = this.k[this.tableau.stages]!;
    const c1 = this.hermite[0];
    const c2 = this.hermite[1];
    const c3 = this.hermite[2];
    for (let i = 0; i < n; i++) {
      const dy = y[i]! - yOld[i]!;
      const a = h * f0[i]!;
      const b = h * f1[i]!;
      c1[i] = a;
      c2[i] = 3 * dy - 2 * a - b;
      c3[i] = a + b - 2 * dy;
    }
    this.hermiteReady = true;
  }

  private attempt(h: number): void {
    const { n, k, rows, argument, y, yNew, tableau, stageData, nodes } = this;
    const stages = tableau.stages;
    const t = this.t;
    for (let s = 1; s < stages; s++) {
      combine(argument, y, h, rows[s]!, stageData, n);
      if (s === this.stiffStage) copy(this.stiffArgument, argument, n);
      this.derivative(t + nodes[s]! * h, argument, k[s]!);
    }
    combine(yNew, y, h, this.bRow, stageData, n);
    this.derivative(this.t + h, yNew, k[stages]!);
    this.evaluations += stages;
  }

  /**
   * `tNew` is tOld + h, or tBound itself when the step lands there: tOld + (tBound − tOld) can miss
   * tBound by an ulp, which would leave a step of 1e-18 s to take and fail on (dc-motor, 0.02 s).
   */
  private accept(h: number, tNew: number): void {
    this.watchStiffness(h);
    this.t = tNew;
    this.hLast = h;
    copy(this.y, this.yNew, this.n);
    this.steps++;
    this.denseReady = false;
    this.hermiteReady = false;
    this.firstStageStale = true;
  }

  /**
   * The stiffness test on an accepted step: h·|λ| ≈ h ‖f(t+h, y_new) − f(t+h, g)‖ / ‖y_new − g‖,
   * g the argument of the last stage at t + h (Hairer's estimate for DOPRI5, from any tableau),
   * trusted only where y_new − g is above round-off. The stepper only tells (`stiffAt`): whether a
   * stiff run crawls is the engine's to judge, by how many steps a sample costs and how many are left.
   */
  private watchStiffness(h: number): void {
    const stage = this.stiffStage;
    if (stage < 0 || this.stiffAt !== null) return;
    const { n, yNew, stiffArgument } = this;
    const end = this.k[this.tableau.stages]!;
    const inner = this.k[stage]!;
    let slopes = 0;
    let states = 0;
    let size = 0;
    for (let i = 0; i < n; i++) {
      const df = end[i]! - inner[i]!;
      const dy = yNew[i]! - stiffArgument[i]!;
      slopes += df * df;
      states += dy * dy;
      size += yNew[i]! * yNew[i]!;
    }
    const roundOff = 1e3 * Number.EPSILON;
    if (!(states > roundOff * roundOff * size) || !(states > 0)) return;
    if (this.stiffness.observe(h * Math.sqrt(slopes / states))) this.stiffAt = this.t;
  }

  /** h·|λ| of the last accepted step, as the stiffness test estimated it, and the method's limit. */
  get stabilityUse(): { readonly hLambda: number; readonly limit: number } {
    return { hLambda: this.stiffness.hLambda, limit: this.stiffness.limit };
  }

  /** Whether y_new and f(t + h, y_new) are finite (the interpolant uses both). */
  private finite(): boolean {
    const { yNew, n } = this;
    const slope = this.k[this.tableau.stages]!;
    for (let i = 0; i < n; i++) if (!Number.isFinite(yNew[i]!) || !Number.isFinite(slope[i]!)) return false;
    return true;
  }

  private errorNorm(h: number): number {
    const { n, k, y, yNew, options, stageData } = this;
    const error = this.tableau.error!;
    const { rtol, atol } = options;
    if (error.kind === 'embedded') {
      const { index, value } = this.errorRow!;
      let sum = 0;
      for (let i = 0; i < n; i++) {
        let estimate = 0;
        for (let m = 0; m < index.length; m++) estimate += value[m]! * stageData[index[m]! * n + i]!;
        const scale = atol + rtol * Math.max(Math.abs(y[i]!), Math.abs(yNew[i]!));
        const ratio = (h * estimate) / scale;
        sum += ratio * ratio;
      }
      const norm = Math.sqrt(sum / n);
      return Number.isNaN(norm) ? Number.POSITIVE_INFINITY : norm;
    }
    const { e5, e3 } = error;
    let sum5 = 0;
    let sum3 = 0;
    for (let i = 0; i < n; i++) {
      let estimate5 = 0;
      let estimate3 = 0;
      for (let s = 0; s < e5.length; s++) {
        const ks = k[s]![i]!;
        estimate5 += e5[s]! * ks;
        estimate3 += e3[s]! * ks;
      }
      const scale = atol + rtol * Math.max(Math.abs(y[i]!), Math.abs(yNew[i]!));
      const scaled5 = estimate5 / scale;
      const scaled3 = estimate3 / scale;
      sum5 += scaled5 * scaled5;
      sum3 += scaled3 * scaled3;
    }
    if (sum5 === 0 && sum3 === 0) return 0;
    const norm = (Math.abs(h) * sum5) / Math.sqrt((sum5 + 0.01 * sum3) * n);
    return Number.isNaN(norm) ? Number.POSITIVE_INFINITY : norm;
  }

  private prepareDense(): void {
    const { n, k, yOld, y, tableau } = this;
    const h = this.hLast;
    const dense = tableau.dense;
    this.evaluateExtraStages(h);
    if (dense.kind === 'polynomial') {
      const p = dense.p;
      for (let j = 0; j < this.denseRows.length; j++) {
        const row = this.denseRows[j]!;
        row.fill(0);
        for (let s = 0; s < p.length; s++) {
          const coefficient = p[s]![j]!;
          if (coefficient === 0) continue;
          const ks = k[s]!;
          for (let i = 0; i < n; i++) row[i]! += coefficient * ks[i]!;
        }
      }
    } else if (dense.kind === 'dop853') {
      const [delta, second, third] = this.denseRows as [Float64Array, Float64Array, Float64Array];
      const fOld = k[0]!;
      const fNew = k[tableau.stages]!;
      for (let i = 0; i < n; i++) {
        const dy = y[i]! - yOld[i]!;
        delta[i] = dy;
        second[i] = h * fOld[i]! - dy;
        third[i] = 2 * dy - h * (fNew[i]! + fOld[i]!);
      }
      for (let r = 0; r < dense.d.length; r++) {
        const row = this.denseRows[3 + r]!;
        const d = dense.d[r]!;
        row.fill(0);
        for (let s = 0; s < d.length; s++) {
          const coefficient = h * d[s]!;
          if (coefficient === 0) continue;
          const ks = k[s]!;
          for (let i = 0; i < n; i++) row[i]! += coefficient * ks[i]!;
        }
      }
    }
    this.denseReady = true;
  }

  /** The stages only the dense output needs, from the accepted step's start. */
  private evaluateExtraStages(h: number): void {
    const extraC = this.extraStages?.extraC;
    if (!extraC) return;
    const { n, k, yOld } = this;
    const first = this.tableau.stages + 1;
    for (let e = 0; e < this.extraRows.length; e++) {
      combine(this.argument, yOld, h, this.extraRows[e]!, this.stageData, n);
      this.derivative(this.tOld + extraC[e]! * h, this.argument, k[first + e]!);
    }
    this.evaluations += this.extraRows.length;
  }

  private initialStep(): number {
    const { options } = this;
    const h = firstStep({
      derivative: this.derivative,
      n: this.n,
      t: this.t,
      y: this.y,
      f0: this.k[0]!,
      scratch: this.k[1]!,
      slope: this.k[2]!,
      rtol: options.rtol,
      atol: options.atol,
      errorOrder: this.tableau.error!.errorOrder,
      ...(options.maxStep !== undefined ? { maxStep: options.maxStep } : {}),
    });
    this.evaluations++;
    return h;
  }
}

const stabilityLimits = new WeakMap<Tableau, number>();

/** The tableau's real stability limit, computed once. */
function stabilityLimitOf(tableau: Tableau): number {
  let limit = stabilityLimits.get(tableau);
  if (limit === undefined) stabilityLimits.set(tableau, (limit = realStabilityLimit(tableau)));
  return limit;
}

/**
 * out = base + h Σ_j a_j k_j over the row's non-zero coefficients, reading the stages from one
 * flat buffer. The first term initialises `out`, so there is no separate copy.
 */
function combine(
  out: Float64Array,
  base: Float64Array,
  h: number,
  row: SparseRow,
  stages: Float64Array,
  n: number,
): void {
  const { index, value } = row;
  let offset = index[0]! * n;
  const weight0 = h * value[0]!;
  for (let i = 0; i < n; i++) out[i] = base[i]! + weight0 * stages[offset + i]!;
  for (let m = 1; m < index.length; m++) {
    const weight = h * value[m]!;
    offset = index[m]! * n;
    for (let i = 0; i < n; i++) out[i]! += weight * stages[offset + i]!;
  }
}

function copy(out: Float64Array, from: Float64Array, n: number): void {
  for (let i = 0; i < n; i++) out[i] = from[i]!;
}
