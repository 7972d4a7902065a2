import { LuFactorization } from '../solvers/linalg';
import { sin, cos, log2, atan2, hypot, pow } from './libm';

/**
 * Linear analysis of M ẍ + B ẋ + K x = F(t), the structural models' common form: natural
 * frequencies and mass-normalised mode shapes from the generalised eigenproblem (K − ω²M) v = 0,
 * modal damping, the complex frequency response X/F at a drive frequency Ω, and the exact free
 * response. M must be symmetric positive definite (a mass matrix), K symmetric positive
 * semidefinite (a stiffness matrix; zero springs leave rigid-body modes with ω = 0).
 *
 * Matrices come in as rows of numbers (built once per parameter set); what runs per sample or per
 * plotted frequency works on preallocated Float64Arrays.
 */

export type Matrix = readonly (readonly number[])[];

export interface LinearSystem {
  readonly M: Matrix;
  readonly B: Matrix;
  readonly K: Matrix;
}

export interface NaturalModes {
  /** Natural angular frequencies (rad/s), ascending. */
  readonly omega: number[];
  /** modes[k] is the shape of mode k, mass-normalised (vᵀMv = 1), its first clearly nonzero entry positive. */
  readonly modes: number[][];
}

/** An entry of a mode shape below this share of its largest is round-off, not the sign to fix. */
const SIGN_THRESHOLD = 1e-8;

/**
 * The lower Cholesky factor L of a symmetric positive definite A = L Lᵀ. Throws when A is not
 * positive definite: a mass matrix that is not has no physical meaning.
 */
export function cholesky(A: Matrix): number[][] {
  const n = A.length;
  const L = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let j = 0; j < n; j++) {
    let diagonal = A[j]![j]!;
    for (let k = 0; k < j; k++) diagonal -= L[j]![k]! * L[j]![k]!;
    if (!(diagonal > 0))
      throw new RangeError(`cholesky: the matrix is not positive definite (pivot ${j + 1} is ${diagonal})`);
    const root = Math.sqrt(diagonal);
    L[j]![j] = root;
    for (let i = j + 1; i < n; i++) {
      let value = A[i]![j]!;
      for (let k = 0; k < j; k++) value -= L[i]![k]! * L[j]![k]!;
      L[i]![j] = value / root;
    }
  }
  return L;
}

/** Solves L y = b for y (L lower triangular), or Lᵀ y = b when `transposed`. */
function triangularSolve(L: Matrix, b: readonly number[], transposed: boolean): number[] {
  const n = L.length;
  const y = new Array<number>(n).fill(0);
  const entry = (i: number, k: number) => (transposed ? L[k]![i]! : L[i]![k]!);
  const order = Array.from({ length: n }, (_, i) => (transposed ? n - 1 - i : i));
  for (const i of order) {
    let value = b[i]!;
    for (const k of order) {
      if (k === i) break;
      value -= entry(i, k) * y[k]!;
    }
    y[i] = value / entry(i, i);
  }
  return y;
}

/** Sweeps of the Jacobi method before it is taken as not converging (it needs about 6–10). */
const MAX_SWEEPS = 60;
/** Sweeps after which an off-diagonal entry below round-off of both its diagonal entries is dropped. */
const SWEEPS_BEFORE_DROPPING = 4;

/**
 * Eigenvalues and orthonormal eigenvectors (columns of `vectors`) of a symmetric matrix, by cyclic
 * Jacobi rotations. Each rotation's cosine and sine come from Rutishauser's formulas, with square
 * roots only: the same bits in every engine. (mathjs's `eigs` takes its angles from Math.atan,
 * cos and sin, which round differently in each engine, and the modes feed the building's damping
 * matrix and the two carts' free response, so the exported runs would differ.)
 */
export function symmetricEigen(A: Matrix): { values: number[]; vectors: number[][] } {
  const n = A.length;
  const a = A.map((row) => [...row]);
  const vectors = Array.from({ length: n }, (_, i) => Array.from({ length: n }, (_, j) => (i === j ? 1 : 0)));
  const rotate = (m: number[][], i: number, j: number, k: number, l: number, s: number, tau: number) => {
    const g = m[i]![j]!;
    const h = m[k]![l]!;
    m[i]![j] = g - s * (h + g * tau);
    m[k]![l] = h + s * (g - h * tau);
  };
  for (let sweep = 0; ; sweep++) {
    let off = 0;
    for (let p = 0; p < n; p++) for (let q = p + 1; q < n; q++) off += Math.abs(a[p]![q]!);
    if (off === 0) break;
    if (sweep === MAX_SWEEPS) throw new RangeError(`symmetricEigen: no convergence in ${MAX_SWEEPS} sweeps`);
    for (let p = 0; p < n; p++)
      for (let q = p + 1; q < n; q++) {
        const apq = a[p]![q]!;
        const app = a[p]![p]!;
        const aqq = a[q]![q]!;
        if (sweep >= SWEEPS_BEFORE_DROPPING && app + 100 * apq === app && aqq + 100 * apq === aqq) {
          a[p]![q] = a[q]![p] = 0;
          continue;
        }
        if (apq === 0) continue;
        // tan of the rotation angle, the smaller root of t² + 2θt − 1 = 0 (θ² would overflow past 1e154)
        const theta = (aqq - app) / (2 * apq);
        const t =
          Math.abs(theta) > 1e150
            ? 0.5 / theta
            : (theta < 0 ? -1 : 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        const tau = s / (1 + c);
        a[p]![p] = app - t * apq;
        a[q]![q] = aqq + t * apq;
        a[p]![q] = a[q]![p] = 0;
        for (let r = 0; r < n; r++) {
          if (r !== p && r !== q) {
            rotate(a, r, p, r, q, s, tau);
            a[p]![r] = a[r]![p]!;
            a[q]![r] = a[r]![q]!;
          }
          rotate(vectors, r, p, r, q, s, tau);
        }
      }
  }
  return { values: a.map((row, i) => row[i]!), vectors };
}

/**
 * ω and the mass-normalised modes of (K − ω²M) v = 0. With M = L Lᵀ (Cholesky) the problem is the
 * symmetric standard one A y = ω² y, A = L⁻¹ K L⁻ᵀ, v = L⁻ᵀ y; then vᵀMv = yᵀy = 1, and the
 * symmetric eigensolver's orthonormal y give VᵀMV = I and VᵀKV = diag(ω²), also for repeated
 * frequencies. A is symmetrised against round-off.
 */
export function naturalModes(M: Matrix, K: Matrix): NaturalModes {
  const n = M.length;
  const L = cholesky(M);
  // Columns of L⁻¹K, then rows of L⁻¹ (L⁻¹K)ᵀ = L⁻¹ K L⁻ᵀ (K symmetric).
  const inverseLK = Array.from({ length: n }, (_, j) =>
    triangularSolve(
      L,
      K.map((row) => row[j]!),
      false,
    ),
  );
  const A = Array.from({ length: n }, (_, j) =>
    triangularSolve(
      L,
      inverseLK.map((column) => column[j]!),
      false,
    ),
  );
  const symmetric = A.map((row, i) => row.map((value, j) => 0.5 * (value + A[j]![i]!)));
  const { values, vectors } = symmetricEigen(symmetric);
  const pairs = values
    .map((value, k) => ({
      value,
      shape: triangularSolve(
        L,
        vectors.map((row) => row[k]!),
        true,
      ),
    }))
    .sort((a, b) => a.value - b.value);
  return {
    // A stiffness matrix is semidefinite: a negative ω² is round-off around a rigid-body mode.
    omega: pairs.map(({ value }) => Math.sqrt(Math.max(0, value))),
    modes: pairs.map(({ shape }) => normaliseSign(massNormalise(M, shape))),
  };
}

/** v scaled to vᵀMv = 1 (already so up to round-off; done again so the figure is exact to it). */
function massNormalise(M: Matrix, v: number[]): number[] {
  const norm = Math.sqrt(quadraticForm(M, v, v));
  return v.map((value) => value / norm);
}

function normaliseSign(v: number[]): number[] {
  const largest = Math.max(...v.map(Math.abs));
  const first = v.find((value) => Math.abs(value) > SIGN_THRESHOLD * largest) ?? 1;
  return first < 0 ? v.map((value) => -value) : v;
}

/** uᵀ A w. */
export function quadraticForm(A: Matrix, u: readonly number[], w: readonly number[]): number {
  let sum = 0;
  for (let i = 0; i < A.length; i++) for (let j = 0; j < A.length; j++) sum += u[i]! * A[i]![j]! * w[j]!;
  return sum;
}

/**
 * The damping matrix that gives mode k the damping ratio ζ and leaves the modes uncoupled:
 * B = M Φ diag(2ζω) Φᵀ M, so ΦᵀBΦ = diag(2ζω) (Rayleigh-free modal damping). Φ's columns are the
 * mass-normalised modes.
 */
export function modalDamping(M: Matrix, { omega, modes }: NaturalModes, zeta: number): number[][] {
  const n = M.length;
  // Column k of MΦ.
  const massModes = modes.map((shape) => M.map((row) => row.reduce((sum, value, j) => sum + value * shape[j]!, 0)));
  return Array.from({ length: n }, (_, i) =>
    Array.from({ length: n }, (_, j) =>
      massModes.reduce((sum, column, k) => sum + 2 * zeta * omega[k]! * column[i]! * column[j]!, 0),
    ),
  );
}

/**
 * The steady response to F e^{iΩt}: X e^{iΩt} with (K − Ω²M + iΩB) X = F. The complex n×n system is
 * solved as the real 2n×2n one [[A, −C], [C, A]] [Xr; Xi] = [F; 0] with A = K − Ω²M, C = ΩB; all
 * storage is made here, so a plot's few hundred frequencies allocate nothing.
 */
export class FrequencyResponse {
  readonly n: number;
  /** Real and imaginary parts of X after a successful `solve`. */
  readonly re: Float64Array;
  readonly im: Float64Array;
  private readonly mass: Float64Array;
  private readonly damping: Float64Array;
  private readonly stiffness: Float64Array;
  private readonly system: Float64Array;
  private readonly rightHandSide: Float64Array;
  private readonly lu: LuFactorization;

  constructor({ M, B, K }: LinearSystem) {
    const n = M.length;
    this.n = n;
    this.mass = Float64Array.from(M.flat());
    this.damping = Float64Array.from(B.flat());
    this.stiffness = Float64Array.from(K.flat());
    this.system = new Float64Array(4 * n * n);
    this.rightHandSide = new Float64Array(2 * n);
    this.lu = new LuFactorization(2 * n);
    this.re = new Float64Array(n);
    this.im = new Float64Array(n);
  }

  /**
   * Solves for X at Ω under the real force amplitudes `force`. Returns false when the system is
   * singular there (an undamped system driven at a natural frequency: no steady state).
   */
  solve(Omega: number, force: ArrayLike<number>): boolean {
    const { n, system, rightHandSide } = this;
    const size = 2 * n;
    for (let i = 0; i < n; i++)
      for (let j = 0; j < n; j++) {
        const dynamic = this.stiffness[i * n + j]! - Omega * Omega * this.mass[i * n + j]!;
        const coupling = Omega * this.damping[i * n + j]!;
        system[i * size + j] = dynamic;
        system[i * size + n + j] = -coupling;
        system[(n + i) * size + j] = coupling;
        system[(n + i) * size + n + j] = dynamic;
      }
    if (!this.lu.factor(system)) return false;
    for (let i = 0; i < n; i++) {
      rightHandSide[i] = force[i]!;
      rightHandSide[n + i] = 0;
    }
    this.lu.solve(rightHandSide);
    this.re.set(rightHandSide.subarray(0, n));
    this.im.set(rightHandSide.subarray(n, size));
    return true;
  }

  /** |X_j| at Ω: Infinity where there is no steady state (undamped resonance). */
  amplitude(Omega: number, force: ArrayLike<number>, j: number): number {
    return this.solve(Omega, force) ? hypot(this.re[j]!, this.im[j]!) : Number.POSITIVE_INFINITY;
  }

  /** The phase of X_j against the force (rad, in (−π, π]): lag is negative. NaN without a steady state. */
  phase(Omega: number, force: ArrayLike<number>, j: number): number {
    return this.solve(Omega, force) ? atan2(this.im[j]!, this.re[j]!) : Number.NaN;
  }
}

/** ‖A t/2^s‖₁ is brought below this before the Taylor series is summed. */
const SCALED_NORM = 0.25;
/** Taylor degree: at ‖X‖ ≤ 1/4 the remainder ‖X‖¹³/13! is about 2e-18, below round-off. */
const TAYLOR_DEGREE = 12;

/**
 * The exact free motion of M ẍ + B ẋ + K x = 0 from x(0) = x0, ẋ(0) = v0, for any t, without
 * allocating once built (it is evaluated at every sample of a run).
 * - Undamped (B = 0): modal superposition, x(t) = Σ φ_k (φ_kᵀMx0 cos ω_k t + φ_kᵀMv0 sin(ω_k t)/ω_k),
 *   with t in place of sin(ω_k t)/ω_k for a rigid-body mode (ω_k = 0).
 * - Damped: z(t) = e^{At} z0 for the state z = (x, ẋ), A = [[0, I], [−M⁻¹K, −M⁻¹B]], by scaling
 *   and squaring a Taylor series. That holds for any damping, proportional or not, critical
 *   included, where an eigen-decomposition of A would be defective.
 */
export class FreeResponse {
  readonly n: number;
  private readonly damped: boolean;
  private readonly omega: Float64Array;
  /** Mode k's shape at [k·n, (k+1)·n). */
  private readonly shapes: Float64Array;
  /** φ_kᵀMx0 and φ_kᵀMv0. */
  private readonly positionWeights: Float64Array;
  private readonly velocityWeights: Float64Array;
  private readonly stateMatrix: Float64Array;
  private readonly initial: Float64Array;
  private readonly sum: Float64Array;
  private readonly product: Float64Array;

  constructor(system: LinearSystem, x0: readonly number[], v0: readonly number[]) {
    const { M, B, K } = system;
    const n = M.length;
    this.n = n;
    this.damped = B.some((row) => row.some((value) => value !== 0));
    const modes = naturalModes(M, K);
    this.omega = Float64Array.from(modes.omega);
    this.shapes = Float64Array.from(modes.modes.flat());
    this.positionWeights = Float64Array.from(modes.modes.map((shape) => quadraticForm(M, shape, x0)));
    this.velocityWeights = Float64Array.from(modes.modes.map((shape) => quadraticForm(M, shape, v0)));
    const size = 2 * n;
    this.initial = Float64Array.from([...x0, ...v0]);
    this.stateMatrix = new Float64Array(size * size);
    // −M⁻¹K and −M⁻¹B, a column at a time, through M's Cholesky factor.
    const L = cholesky(M);
    const inverseMass = (column: number[]) => triangularSolve(L, triangularSolve(L, column, false), true);
    for (let j = 0; j < n; j++) {
      this.stateMatrix[j * size + n + j] = 1;
      const stiffnessColumn = inverseMass(K.map((row) => row[j]!));
      const dampingColumn = inverseMass(B.map((row) => row[j]!));
      for (let i = 0; i < n; i++) {
        this.stateMatrix[(n + i) * size + j] = -stiffnessColumn[i]!;
        this.stateMatrix[(n + i) * size + n + j] = -dampingColumn[i]!;
      }
    }
    this.sum = new Float64Array(size * size);
    this.product = new Float64Array(size * size);
  }

  /** Writes x(t) into out[0..n) and ẋ(t) into out[n..2n). */
  stateAt(t: number, out: Float64Array): void {
    if (this.damped) this.transition(t, out);
    else this.superpose(t, out);
  }

  private superpose(t: number, out: Float64Array): void {
    const { n, omega, shapes, positionWeights, velocityWeights } = this;
    out.fill(0, 0, 2 * n);
    for (let k = 0; k < n; k++) {
      const w = omega[k]!;
      const c = cos(w * t);
      const s = sin(w * t);
      const a = positionWeights[k]!;
      const b = velocityWeights[k]!;
      const position = w > 0 ? a * c + (b * s) / w : a + b * t;
      const velocity = w > 0 ? -a * w * s + b * c : b;
      for (let i = 0; i < n; i++) {
        out[i]! += shapes[k * n + i]! * position;
        out[n + i]! += shapes[k * n + i]! * velocity;
      }
    }
  }

  private transition(t: number, out: Float64Array): void {
    const size = 2 * this.n;
    const { stateMatrix, sum, product, initial } = this;
    let norm = 0;
    for (let j = 0; j < size; j++) {
      let column = 0;
      for (let i = 0; i < size; i++) column += Math.abs(stateMatrix[i * size + j]!);
      norm = Math.max(norm, column * Math.abs(t));
    }
    const squarings = norm > SCALED_NORM ? Math.ceil(log2(norm / SCALED_NORM)) : 0;
    const scale = t / pow(2, squarings);
    // Horner: e^X ≈ I + X(I + X/2 (I + X/3 (… (I + X/12)))), X = A·scale.
    sum.fill(0);
    for (let i = 0; i < size; i++) sum[i * size + i] = 1;
    for (let degree = TAYLOR_DEGREE; degree >= 1; degree--) {
      multiply(stateMatrix, sum, product, size);
      const factor = scale / degree;
      for (let i = 0; i < size * size; i++) sum[i] = product[i]! * factor;
      for (let i = 0; i < size; i++) sum[i * size + i]! += 1;
    }
    for (let s = 0; s < squarings; s++) {
      multiply(sum, sum, product, size);
      sum.set(product);
    }
    for (let i = 0; i < size; i++) {
      let value = 0;
      for (let j = 0; j < size; j++) value += sum[i * size + j]! * initial[j]!;
      out[i] = value;
    }
  }
}

/** out = a·b for row-major size×size matrices (out distinct from both). */
function multiply(a: Float64Array, b: Float64Array, out: Float64Array, size: number): void {
  for (let i = 0; i < size; i++)
    for (let j = 0; j < size; j++) {
      let value = 0;
      for (let k = 0; k < size; k++) value += a[i * size + k]! * b[k * size + j]!;
      out[i * size + j] = value;
    }
}
