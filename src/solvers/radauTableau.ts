import { LuFactorization } from './linalg';

/**
 * The s-stage Radau IIA method (Hairer & Wanner, Solving ODEs II, IV.5 and IV.8), built from its
 * definition: collocation at the right Radau points. Order 2s − 1, stage order s, L-stable and
 * stiffly accurate (c_s = 1 and b is the last row of A, so y1 is the last stage).
 *
 * Everything is derived here in + − × ÷ alone, so every engine gets the same bits:
 * - c: the zeros of P_s(2x − 1) − P_{s−1}(2x − 1) (Legendre polynomials), by bisection;
 * - A: a_ij = ∫₀^{c_i} ℓ_j, with ℓ_j the Lagrange basis on c (the simplifying assumption C(s));
 * - the error estimate of Hairer's RADAU5, generalised: the embedded quadrature on the nodes
 *   {0, c_1 … c_s} of order s whose weight at 0 is γ0, the real eigenvalue of A. Its difference
 *   from y1 is γ0 h (f(t0, y0) − u′(t0)), u the collocation polynomial, and u′(t0) = Σ_j ℓ_j(0) f(Y_j)
 *   = Σ_j (ℓ(0)ᵀ A⁻¹)_j Z_j / h, since h F = A⁻¹ Z. So `errorWeights` = −γ0 ℓ(0)ᵀ A⁻¹.
 * - the dense output: u(t0 + θh) = y0 + Σ_k θ^k Σ_i P[i][k] Z_i, the collocation polynomial
 *   through (0, y0) and (c_i, y0 + Z_i), written in powers of θ.
 */
export interface RadauTableau {
  readonly stages: number;
  readonly order: number;
  readonly c: Float64Array;
  /** Row-major s×s. */
  readonly A: Float64Array;
  /** A⁻¹, row-major: the Newton iteration works on A⁻¹ Z / h = F(Z). */
  readonly inverseA: Float64Array;
  /** The real eigenvalue of A: the error estimate's weight at t0 and its filter (I − hγ0 J)⁻¹. */
  readonly gamma0: number;
  readonly errorWeights: Float64Array;
  /** P[i·s + k − 1]: the coefficient of θ^k in the Lagrange polynomial of node c_i on {0, c}. */
  readonly dense: Float64Array;
}

/** Coefficients, lowest power first. */
type Polynomial = number[];

function multiplyByLinear(p: Polynomial, root: number, scale: number): Polynomial {
  // p(x) · (x − root) · scale
  const out = new Array<number>(p.length + 1).fill(0);
  p.forEach((coefficient, k) => {
    out[k + 1]! += coefficient * scale;
    out[k]! -= coefficient * root * scale;
  });
  return out;
}

/** The Lagrange polynomial of nodes[j] on `nodes`. */
function lagrange(nodes: readonly number[], j: number): Polynomial {
  let p: Polynomial = [1];
  nodes.forEach((node, m) => {
    if (m !== j) p = multiplyByLinear(p, node, 1 / (nodes[j]! - node));
  });
  return p;
}

function evaluate(p: Polynomial, x: number): number {
  let value = 0;
  for (let k = p.length - 1; k >= 0; k--) value = value * x + p[k]!;
  return value;
}

function integralFromZero(p: Polynomial, x: number): number {
  return evaluate([0, ...p.map((coefficient, k) => coefficient / (k + 1))], x);
}

/** P_s(2x − 1) − P_{s−1}(2x − 1), by the three-term recurrence. */
function radauPolynomial(s: number, x: number): number {
  const u = 2 * x - 1;
  let previous = 1;
  let current = u;
  for (let k = 1; k < s; k++) {
    const next = ((2 * k + 1) * u * current - k * previous) / (k + 1);
    previous = current;
    current = next;
  }
  return current - previous;
}

/** The root of f in [low, high], where f changes sign, to the last bit. */
function bisect(f: (x: number) => number, low: number, high: number): number {
  let fLow = f(low);
  for (;;) {
    const middle = 0.5 * (low + high);
    if (middle <= low || middle >= high) return fLow === 0 ? low : middle;
    const fMiddle = f(middle);
    if (fMiddle === 0) return middle;
    if (fMiddle < 0 === fLow < 0) {
      low = middle;
      fLow = fMiddle;
    } else high = middle;
  }
}

/** The s − 1 zeros inside (0, 1), each in its own cell of a grid far finer than their spacing, then 1. */
function radauNodes(s: number): number[] {
  const cells = 200 * s * s;
  const nodes: number[] = [];
  for (let cell = 0; cell < cells - 1; cell++) {
    const low = cell / cells;
    const high = (cell + 1) / cells;
    if (radauPolynomial(s, low) < 0 !== radauPolynomial(s, high) < 0)
      nodes.push(bisect((x) => radauPolynomial(s, x), low, high));
  }
  if (nodes.length !== s - 1) throw new Error(`Radau IIA with ${s} stages: found ${nodes.length} interior nodes`);
  return [...nodes, 1];
}

function determinant(matrix: Float64Array, n: number): number {
  // Gaussian elimination with partial pivoting on a copy.
  const a = Float64Array.from(matrix);
  let det = 1;
  for (let col = 0; col < n; col++) {
    let pivot = col;
    for (let row = col + 1; row < n; row++)
      if (Math.abs(a[row * n + col]!) > Math.abs(a[pivot * n + col]!)) pivot = row;
    if (a[pivot * n + col] === 0) return 0;
    if (pivot !== col) {
      det = -det;
      for (let k = 0; k < n; k++) [a[col * n + k], a[pivot * n + k]] = [a[pivot * n + k]!, a[col * n + k]!];
    }
    det *= a[col * n + col]!;
    for (let row = col + 1; row < n; row++) {
      const m = a[row * n + col]! / a[col * n + col]!;
      for (let k = col; k < n; k++) a[row * n + k]! -= m * a[col * n + k]!;
    }
  }
  return det;
}

const built = new Map<number, RadauTableau>();

/** The tableau of `stages` stages, built once per stage count. */
export function radauTableau(stages: number): RadauTableau {
  let tableau = built.get(stages);
  if (!tableau) {
    tableau = buildTableau(stages);
    built.set(stages, tableau);
  }
  return tableau;
}

function buildTableau(stages: number): RadauTableau {
  // Odd, so that A has one real eigenvalue; at least 3, so that the dense output's quotient q exists.
  if (stages % 2 === 0 || stages < 3)
    throw new Error(`Radau IIA here needs an odd number of stages from 3: not ${stages}`);
  const s = stages;
  const nodes = radauNodes(s);
  const basis = nodes.map((_, j) => lagrange(nodes, j));
  const A = new Float64Array(s * s);
  for (let i = 0; i < s; i++) for (let j = 0; j < s; j++) A[i * s + j] = integralFromZero(basis[j]!, nodes[i]!);

  const inverseA = new Float64Array(s * s);
  const lu = new LuFactorization(s);
  lu.factor(A);
  const column = new Float64Array(s);
  for (let j = 0; j < s; j++) {
    column.fill(0);
    column[j] = 1;
    lu.solve(column);
    for (let i = 0; i < s; i++) inverseA[i * s + j] = column[i]!;
  }

  // det(A − μI) is of odd degree with one real zero, in (0, ‖A‖∞].
  const shifted = new Float64Array(s * s);
  const characteristic = (mu: number) => {
    shifted.set(A);
    for (let i = 0; i < s; i++) shifted[i * s + i]! -= mu;
    return determinant(shifted, s);
  };
  let bound = 0;
  for (let i = 0; i < s; i++) {
    let row = 0;
    for (let j = 0; j < s; j++) row += Math.abs(A[i * s + j]!);
    bound = Math.max(bound, row);
  }
  const gamma0 = bisect(characteristic, 0, bound);

  const errorWeights = new Float64Array(s);
  for (let j = 0; j < s; j++) {
    let sum = 0;
    for (let i = 0; i < s; i++) sum += evaluate(basis[i]!, 0) * inverseA[i * s + j]!;
    errorWeights[j] = -gamma0 * sum;
  }

  const withZero = [0, ...nodes];
  const dense = new Float64Array(s * s);
  for (let i = 0; i < s; i++) {
    const p = lagrange(withZero, i + 1);
    for (let k = 1; k <= s; k++) dense[i * s + k - 1] = p[k]!;
  }
  return { stages: s, order: 2 * s - 1, c: Float64Array.from(nodes), A, inverseA, gamma0, errorWeights, dense };
}
