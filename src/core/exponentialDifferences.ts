import { sin, cos, exp, expm1, hypot } from './libm';
/**
 * Closed forms of linear second-order motion, written so that they stay accurate where the
 * textbook formulas cancel: at critical damping (two roots merge), at resonance (the drive's
 * frequency meets a root) and for strong overdamping (e^{−λt} times cosh(μt), both huge or tiny).
 *
 * Everything is built from divided differences of the exponential at complex nodes,
 *   E[a, b] = (e^a − e^b)/(a − b),   E[a, b, c] = (E[a, b] − E[b, c])/(a − c),
 * which are entire, symmetric functions of their nodes: merged nodes are their limits (E[a, a] = e^a),
 * so one formula covers every damping regime. For the 2×2 system ẋ = A x with eigenvalues r₁, r₂ and
 * μ = (r₁ + r₂)/2 (Cayley–Hamilton, Newton's form of e^{At} on the spectrum):
 *   e^{At} = C(t)·I + S(t)·(A − μI),   C = ½(e^{r₁t} + e^{r₂t}),   S = t·E[r₁t, r₂t],
 * and the response of ẍ − (r₁ + r₂)ẋ + r₁r₂x = e^{qt} from rest is t²·E[qt, r₁t, r₂t].
 *
 * The functions write their complex results as (re, im) pairs into a caller's array: they run per
 * sample in `observe`, which must not allocate.
 */

/** Below this |z|, φ₁(z) = (e^z − 1)/z is its Taylor series (four terms reach round-off). */
const PHI1_SERIES = 1e-5;
/** Nodes closer together than this are summed as a Taylor series about their centroid. */
const CLUSTER = 1;
/** Terms of that series: with every |node − centroid| ≤ 2/3, term k is below 3^{-k}(k+2)²/(k+2)!, < 1e-19 at 20. */
const CLUSTER_TERMS = 22;

/** Scratch for the two first-order differences inside expDifference2 (module-level: no allocation per call). */
const pair = new Float64Array(4);

/**
 * out[at], out[at + 1] = φ₁(z) = (e^z − 1)/z. e^z − 1 is taken as expm1(x)cos y − 2sin²(y/2) + i eˣ sin y,
 * so no digits are lost when z is small; the division is Smith's, which neither overflows nor underflows.
 */
function phi1(x: number, y: number, out: Float64Array, at: number): void {
  if (hypot(x, y) < PHI1_SERIES) {
    // 1 + z/2 + z²/6 + z³/24
    const x2 = x * x - y * y;
    const y2 = 2 * x * y;
    const x3 = x2 * x - y2 * y;
    const y3 = x2 * y + y2 * x;
    out[at] = 1 + x / 2 + x2 / 6 + x3 / 24;
    out[at + 1] = y / 2 + y2 / 6 + y3 / 24;
    return;
  }
  const half = sin(0.5 * y);
  const re = expm1(x) * cos(y) - 2 * half * half;
  const im = exp(x) * sin(y);
  divide(re, im, x, y, out, at);
}

/** out[at], out[at + 1] = (a + ib)/(c + id), by Smith's algorithm. */
function divide(a: number, b: number, c: number, d: number, out: Float64Array, at: number): void {
  if (Math.abs(c) >= Math.abs(d)) {
    const ratio = d / c;
    const denominator = c + d * ratio;
    out[at] = (a + b * ratio) / denominator;
    out[at + 1] = (b - a * ratio) / denominator;
  } else {
    const ratio = c / d;
    const denominator = c * ratio + d;
    out[at] = (a * ratio + b) / denominator;
    out[at + 1] = (b * ratio - a) / denominator;
  }
}

/**
 * out[at], out[at + 1] = E[a, b] = (e^a − e^b)/(a − b) = e^h·φ₁(l − h), where h is the node with the
 * larger real part: e^h is the size of the result and φ₁ of a number with Re ≤ 0 is at most 1 in
 * modulus, so nothing overflows, however far apart the nodes are (strong overdamping at late times).
 */
export function expDifference1(ar: number, ai: number, br: number, bi: number, out: Float64Array, at = 0): void {
  const aHigher = ar >= br;
  const hr = aHigher ? ar : br;
  const hi = aHigher ? ai : bi;
  phi1((aHigher ? br : ar) - hr, (aHigher ? bi : ai) - hi, out, at);
  const scale = exp(hr);
  const cr = scale * cos(hi);
  const ci = scale * sin(hi);
  const pr = out[at]!;
  const pi = out[at + 1]!;
  out[at] = cr * pr - ci * pi;
  out[at + 1] = cr * pi + ci * pr;
}

/**
 * out[at], out[at + 1] = E[a, b, c]. Nodes within CLUSTER of each other are summed as
 * e^m Σ_k h_k(a − m, b − m, c − m)/(k + 2)! about their centroid m (h_k the complete homogeneous
 * symmetric polynomial of degree k), which has no differences to cancel. Otherwise the two nodes
 * farthest apart are the outer ones of (E[a, b] − E[b, c])/(a − c): its divisor is then the largest
 * distance there is, and the numerator's two terms are as different as the nodes allow.
 */
export function expDifference2(
  ar: number,
  ai: number,
  br: number,
  bi: number,
  cr: number,
  ci: number,
  out: Float64Array,
  at = 0,
): void {
  const ab = hypot(ar - br, ai - bi);
  const bc = hypot(br - cr, bi - ci);
  const ac = hypot(ar - cr, ai - ci);
  if (Math.max(ab, bc, ac) <= CLUSTER) {
    clusterSeries(ar, ai, br, bi, cr, ci, out, at);
    return;
  }
  // Relabel so that (first, last) is the farthest pair and middle the third node.
  if (ab >= bc && ab >= ac) outerDifference(ar, ai, cr, ci, br, bi, out, at);
  else if (bc >= ac) outerDifference(br, bi, ar, ai, cr, ci, out, at);
  else outerDifference(ar, ai, br, bi, cr, ci, out, at);
}

/** (E[first, middle] − E[middle, last])/(first − last). */
function outerDifference(
  fr: number,
  fi: number,
  mr: number,
  mi: number,
  lr: number,
  li: number,
  out: Float64Array,
  at: number,
): void {
  expDifference1(fr, fi, mr, mi, pair, 0);
  expDifference1(mr, mi, lr, li, pair, 2);
  divide(pair[0]! - pair[2]!, pair[1]! - pair[3]!, fr - lr, fi - li, out, at);
}

function clusterSeries(
  ar: number,
  ai: number,
  br: number,
  bi: number,
  cr: number,
  ci: number,
  out: Float64Array,
  at: number,
): void {
  const mr = (ar + br + cr) / 3;
  const mi = (ai + bi + ci) / 3;
  const ur = ar - mr;
  const ui = ai - mi;
  const vr = br - mr;
  const vi = bi - mi;
  const wr = cr - mr;
  const wi = ci - mi;
  // power = u^k, single = h_k(u, v) = v·h_{k−1}(u, v) + u^k, triple = h_k(u, v, w) = w·h_{k−1}(u, v, w) + h_k(u, v).
  let powerR = 1;
  let powerI = 0;
  let singleR = 1;
  let singleI = 0;
  let tripleR = 1;
  let tripleI = 0;
  let factorial = 2;
  let sumR = 0.5;
  let sumI = 0;
  for (let k = 1; k <= CLUSTER_TERMS; k++) {
    const nextPowerR = powerR * ur - powerI * ui;
    powerI = powerR * ui + powerI * ur;
    powerR = nextPowerR;
    const nextSingleR = vr * singleR - vi * singleI + powerR;
    singleI = vr * singleI + vi * singleR + powerI;
    singleR = nextSingleR;
    const nextTripleR = wr * tripleR - wi * tripleI + singleR;
    tripleI = wr * tripleI + wi * tripleR + singleI;
    tripleR = nextTripleR;
    factorial *= k + 2;
    sumR += tripleR / factorial;
    sumI += tripleI / factorial;
  }
  const scale = exp(mr);
  const er = scale * cos(mi);
  const ei = scale * sin(mi);
  out[at] = er * sumR - ei * sumI;
  out[at + 1] = er * sumI + ei * sumR;
}

/**
 * The eigenvalues of the real 2×2 matrix [[a, b], [c, d]], as (re, im) pairs r₁ = (out[0], out[1]),
 * r₂ = (out[2], out[3]); real ones in descending order, complex ones with Im r₁ > 0. The root of
 * larger modulus is μ ∓ √δ (μ = (a + d)/2, δ = ((a − d)/2)² + bc), the other det/that: the small,
 * slow root of a strongly overdamped system keeps its digits instead of cancelling in μ + √δ.
 */
export function eigenvalues2(a: number, b: number, c: number, d: number, out: Float64Array): void {
  const mu = 0.5 * (a + d);
  const half = 0.5 * (a - d);
  const delta = half * half + b * c;
  if (delta < 0) {
    const frequency = Math.sqrt(-delta);
    out[0] = mu;
    out[1] = frequency;
    out[2] = mu;
    out[3] = -frequency;
    return;
  }
  const root = Math.sqrt(delta);
  const large = mu >= 0 ? mu + root : mu - root;
  const small = large === 0 ? 0 : (a * d - b * c) / large;
  out[0] = Math.max(large, small);
  out[1] = 0;
  out[2] = Math.min(large, small);
  out[3] = 0;
}

/**
 * e^{At} for a fixed real 2×2 A, at any t, as C(t)·I + S(t)·(A − μI) (see the module comment).
 * The eigenvalues are found once; `at` allocates nothing, so it may run per sample.
 */
export class MatrixExponential2 {
  /** r₁ and r₂ as (re, im) pairs. */
  readonly roots = new Float64Array(4);
  private readonly mu: number;
  /** E[r₁t, r₂t] inside `coefficients`, and C, S inside `apply`: two buffers, since apply calls coefficients. */
  private readonly difference = new Float64Array(2);
  private readonly cs = new Float64Array(2);
  /** E[0, r₁t], E[0, r₂t] and E[0, r₁t, r₂t], inside `integral`. */
  private readonly phi = new Float64Array(6);

  constructor(
    private readonly a: number,
    private readonly b: number,
    private readonly c: number,
    private readonly d: number,
  ) {
    eigenvalues2(a, b, c, d, this.roots);
    this.mu = 0.5 * (a + d);
  }

  /** out[0] = C(t) = ½(e^{r₁t} + e^{r₂t}), out[1] = S(t) = t·E[r₁t, r₂t] (both real). */
  coefficients(t: number, out: Float64Array): void {
    const r1 = this.roots[0]!;
    const i1 = this.roots[1]!;
    const r2 = this.roots[2]!;
    const i2 = this.roots[3]!;
    // For a complex pair ½(e^{r₁t} + e^{r₂t}) = Re e^{r₁t}; for real roots it is the mean of two exponentials.
    const cosine = i1 === 0 ? 0.5 * (exp(r1 * t) + exp(r2 * t)) : exp(r1 * t) * cos(i1 * t);
    expDifference1(r1 * t, i1 * t, r2 * t, i2 * t, this.difference);
    out[0] = cosine;
    out[1] = t * this.difference[0]!;
  }

  /** out[0], out[1] = e^{At}·(x0, x1). */
  apply(t: number, x0: number, x1: number, out: Float64Array): void {
    this.coefficients(t, this.cs);
    this.combine(this.cs[0]!, this.cs[1]!, x0, x1, out);
  }

  /**
   * out[0], out[1] = ∫₀ᵗ e^{As} ds·(x0, x1) = t φ₁(At)(x0, x1), φ₁(z) = (e^z − 1)/z, which is also
   * A⁻¹(e^{At} − I) but without its cancellation at small t (and defined when A is singular). On the
   * spectrum φ₁(r t) = E[0, rt], so as for e^{At}: t φ₁(At) = t[½(E[0, r₁t] + E[0, r₂t]) I + t E[0, r₁t, r₂t](A − μI)].
   */
  integral(t: number, x0: number, x1: number, out: Float64Array): void {
    const r1 = this.roots[0]!;
    const i1 = this.roots[1]!;
    const r2 = this.roots[2]!;
    const i2 = this.roots[3]!;
    const phi = this.phi;
    expDifference1(0, 0, r1 * t, i1 * t, phi, 0);
    expDifference1(0, 0, r2 * t, i2 * t, phi, 2);
    expDifference2(0, 0, r1 * t, i1 * t, r2 * t, i2 * t, phi, 4);
    // Both sums are real: for a complex pair the two first differences are conjugates.
    this.combine(0.5 * t * (phi[0]! + phi[2]!), t * t * phi[4]!, x0, x1, out);
  }

  /** out = (C·I + S·(A − μI))·(x0, x1): a function of A from its two coefficients on the spectrum. */
  private combine(C: number, S: number, x0: number, x1: number, out: Float64Array): void {
    out[0] = C * x0 + S * ((this.a - this.mu) * x0 + this.b * x1);
    out[1] = C * x1 + S * (this.c * x0 + (this.d - this.mu) * x1);
  }
}
