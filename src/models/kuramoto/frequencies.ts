import { log, tan } from '../../core/libm';
import { normalVariate, seededRandom } from '../../core/random';
/**
 * Natural frequencies and initial phases of the Kuramoto oscillators: three symmetric unimodal
 * distributions of spread γ, drawn at random from a seed or put at evenly spaced quantiles (the
 * same set every time), and the critical coupling Kc = 2/(π g(0)) of each.
 */

export type Distribution = 'uniform' | 'normal' | 'lorentzian';
export type Sampling = 'random' | 'quantile';

/** g(0), the density at the centre: uniform on [−γ, γ], normal of deviation γ, Cauchy of half-width γ. */
function densityAtCentre(distribution: Distribution, gamma: number): number {
  switch (distribution) {
    case 'uniform':
      return 1 / (2 * gamma);
    case 'normal':
      return 1 / (gamma * Math.sqrt(2 * Math.PI));
    case 'lorentzian':
      return 1 / (Math.PI * gamma);
  }
}

/** Kuramoto's critical coupling 2/(π g(0)); 0 for identical oscillators (γ = 0). */
export function criticalCoupling(distribution: Distribution, gamma: number): number {
  return gamma === 0 ? 0 : 2 / (Math.PI * densityAtCentre(distribution, gamma));
}

/** The distribution's quantile function (inverse cumulative distribution), 0 < p < 1. */
export function quantile(distribution: Distribution, gamma: number, p: number): number {
  switch (distribution) {
    case 'uniform':
      return gamma * (2 * p - 1);
    case 'normal':
      return gamma * standardNormalQuantile(p);
    case 'lorentzian':
      return gamma * tan(Math.PI * (p - 0.5));
  }
}

/**
 * Acklam's rational approximation of the standard normal quantile (relative error below 1.2e-9):
 * a central rational function in p − ½ and one in √(−2 ln p) for each tail.
 */
const CENTRAL_NUMERATOR = [
  -3.969683028665376e1, 2.209460984245205e2, -2.759285104469687e2, 1.38357751867269e2, -3.066479806614716e1,
  2.506628277459239,
];
const CENTRAL_DENOMINATOR = [
  -5.447609879822406e1, 1.615858368580409e2, -1.556989798598866e2, 6.680131188771972e1, -1.328068155288572e1, 1,
];
const TAIL_NUMERATOR = [
  -7.784894002430293e-3, -3.223964580411365e-1, -2.400758277161838, -2.549732539343734, 4.374664141464968,
  2.938163982698783,
];
const TAIL_DENOMINATOR = [7.784695709041462e-3, 3.224671290700398e-1, 2.445134137142996, 3.754408661907416, 1];
const TAIL_START = 0.02425;

function polynomial(coefficients: readonly number[], x: number): number {
  let value = 0;
  for (const c of coefficients) value = value * x + c;
  return value;
}

export function standardNormalQuantile(p: number): number {
  if (p < TAIL_START) {
    const q = Math.sqrt(-2 * log(p));
    return polynomial(TAIL_NUMERATOR, q) / polynomial(TAIL_DENOMINATOR, q);
  }
  if (p > 1 - TAIL_START) return -standardNormalQuantile(1 - p);
  const q = p - 0.5;
  const r = q * q;
  return (q * polynomial(CENTRAL_NUMERATOR, r)) / polynomial(CENTRAL_DENOMINATOR, r);
}

/** Half the generator's resolution: shifts its [0, 1) onto (0, 1), where every quantile is finite. */
const HALF_STEP = 0.5 / 4294967296;

export interface Oscillators {
  readonly omega: Float64Array;
  readonly theta0: Float64Array;
}

/**
 * N natural frequencies and initial phases. Random sampling draws both from `seed`; quantile
 * sampling puts ωi at the quantiles (i − ½)/N and shuffles them around the ring with the seed, so
 * the set is exact while neighbours on a ring are not sorted by frequency.
 */
export function oscillators(
  n: number,
  distribution: Distribution,
  gamma: number,
  sampling: Sampling,
  seed: number,
): Oscillators {
  const random = seededRandom(seed);
  const omega = new Float64Array(n);
  const theta0 = new Float64Array(n);
  if (sampling === 'quantile') {
    for (let i = 0; i < n; i++) omega[i] = quantile(distribution, gamma, (i + 0.5) / n);
    for (let i = n - 1; i > 0; i--) {
      const j = Math.floor(random() * (i + 1));
      const swap = omega[i]!;
      omega[i] = omega[j]!;
      omega[j] = swap;
    }
  } else {
    for (let i = 0; i < n; i++) {
      omega[i] =
        distribution === 'normal'
          ? gamma * normalVariate(random)
          : distribution === 'uniform'
            ? gamma * (2 * random() - 1)
            : quantile('lorentzian', gamma, random() + HALF_STEP);
    }
  }
  for (let i = 0; i < n; i++) theta0[i] = 2 * Math.PI * random();
  return { omega, theta0 };
}
