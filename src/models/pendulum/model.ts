import { type LinearOscillator, linearOscillator } from '../../core/linearOscillator';
import type { OdeModel } from '../../core/model';
import { wrapAngle } from '../../core/angles';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { pendulumScript } from './script';
import { sin, cos, asin, hypot } from '../../core/libm';

/**
 * A point mass on a massless rod of length L, swinging about a fixed pivot under gravity, with
 * viscous damping and a sinusoidal driving torque (A = M_ext/(mL²)):
 *   θ̈ + α θ̇ + (g/L) sin θ = A cos(Ω t).
 * Per unit mass, E = ½L²ω² + gL(1 − cos θ) is conserved when α = 0 and A = 0; its value fixes the
 * free motion: a swing (libration) below the separatrix energy 2gL, a full rotation above it.
 */

export const pendulumParams = defineParams({
  g: num({ label: 'g', unit: 'm/s²', min: 0, max: 20, default: 9.81, group: 'physical' }),
  L: num({ label: 'L', unit: 'm', min: 0.1, max: 5, default: 1, group: 'physical' }),
  alpha: num({ label: 'α (damping)', unit: '1/s', min: 0, max: 5, default: 0, group: 'physical' }),
  A: num({ label: 'A (drive)', unit: 'rad/s²', min: 0, max: 20, default: 0, group: 'physical' }),
  Omega: num({ label: 'Ω (drive)', unit: 'rad/s', min: 0, max: 10, default: 2, group: 'physical' }),
  theta0: num({ label: 'θ(0)', unit: 'rad', min: -Math.PI, max: Math.PI, default: 1, group: 'initial' }),
  omega0: num({ label: 'ω(0)', unit: 'rad/s', min: -10, max: 10, default: 0, group: 'initial' }),
});
export type PendulumParams = ParamsOf<typeof pendulumParams>;

const STATE = ['theta', 'omega'] as const;
export const pendulumState = stateLayout(STATE);
const { theta: THETA, omega: OMEGA } = pendulumState;

/**
 * The complete elliptic integral of the first kind K(m) = ∫₀^{π/2} dφ/√(1 − m sin²φ), parameter
 * m < 1, by the arithmetic–geometric mean: K = π/(2·AGM(1, √(1 − m))). The mean converges
 * quadratically, so a handful of iterations reach round-off even close to m = 1.
 */
export function ellipticK(m: number): number {
  if (!(m <= 1)) throw new RangeError(`ellipticK: the parameter m = ${m} must be at most 1`);
  if (m === 1) return Number.POSITIVE_INFINITY;
  let a = 1;
  let b = Math.sqrt(1 - m);
  for (let iteration = 0; iteration < 64 && Math.abs(a - b) > 2 * Number.EPSILON * a; iteration++) {
    const mean = 0.5 * (a + b);
    b = Math.sqrt(a * b);
    a = mean;
  }
  return Math.PI / (a + b);
}

/** Energy per unit mass. 1 − cos θ is written 2 sin²(θ/2), which keeps its digits at small angles. */
export function pendulumEnergy(g: number, L: number, theta: number, omega: number): number {
  const s = sin(0.5 * theta);
  return 0.5 * L * L * omega * omega + 2 * g * L * s * s;
}

/**
 * The separatrix, E = 2gL: the angular velocity 2√(g/L)·|cos(θ/2)| (and its negative) with which
 * the free pendulum creeps up to the top. Inside it the pendulum swings, outside it rotates.
 */
export function separatrixRate(g: number, L: number, theta: number): number {
  return 2 * Math.sqrt(g / L) * Math.abs(cos(0.5 * theta));
}

/**
 * The free, undamped motion from the initial values, set by the initial energy E0 against the
 * separatrix's 2gL: at rest, a swing (libration) with its exact period and amplitude, the separatrix
 * (it takes for ever to reach the top), or a rotation with the time of one revolution. A figure
 * that does not exist is left out rather than given as null or infinity: every number reported is finite.
 */
export type FreeMotion =
  | { readonly motion: 'libration'; readonly T_exact: number; readonly theta_max: number; readonly T_small: number }
  | { readonly motion: 'rotation'; readonly T_exact: number; readonly T_small?: number }
  | { readonly motion: 'rest' | 'separatrix'; readonly T_small?: number };

export function freeMotion(gravity: number, L: number, theta0: number, omega0: number): FreeMotion {
  // The small-angle period 2π√(L/g), where there is gravity to swing in. A subnormal g swings in
  // none either (L/g overflows): its motion is that of g = 0.
  const period = 2 * Math.PI * Math.sqrt(L / gravity);
  const g = Number.isFinite(period) ? gravity : 0;
  const small = g > 0 ? { T_small: period } : {};
  const E0 = pendulumEnergy(g, L, theta0, omega0);
  const separatrix = 2 * g * L;
  if (E0 === 0 || E0 === separatrix) return { motion: E0 === 0 ? 'rest' : 'separatrix', ...small };
  if (E0 < separatrix) {
    // m = E0/(2gL) = sin²(θmax/2); from rest m = sin²(θ0/2). The swing takes 4√(L/g)·K(m).
    const m = E0 / separatrix;
    return {
      motion: 'libration',
      T_exact: 4 * Math.sqrt(L / g) * ellipticK(m),
      theta_max: 2 * asin(Math.sqrt(m)),
      T_small: period,
    };
  }
  // One revolution, ∫₀^{2π} dθ/|θ̇| = 2L√(2/E0)·K(2gL/E0): 2π/|ω0| without gravity. With
  // √(2E0) = hypot(Lω0, 2 sin(θ0/2)√(gL)), that is 4L/√(2E0)·K(4gL/(2E0)), which a tiny E0 does
  // not underflow; a revolution that still takes longer than any double is no motion at all.
  const rootTwiceEnergy = hypot(L * omega0, 2 * sin(0.5 * theta0) * Math.sqrt(g * L));
  const modulus = (2 * Math.sqrt(g * L)) / rootTwiceEnergy;
  const revolution = ((4 * L) / rootTwiceEnergy) * ellipticK(modulus * modulus);
  if (!Number.isFinite(revolution)) return { motion: 'rest', ...small };
  return { motion: 'rotation', T_exact: revolution, ...small };
}

/**
 * The small-angle pendulum θ̈ + αθ̇ + (g/L)θ = A cos(Ωt) from the same start: sin θ ≈ θ. Its motion
 * is the observable theta_exact, which the page draws dashed beside θ; the two part as the
 * amplitude grows, by O(θ³).
 */
export function smallAngleOscillator(p: PendulumParams): LinearOscillator {
  return {
    sigma: 0.5 * p.alpha,
    omega0: Math.sqrt(p.g / p.L),
    f: 0,
    a: p.A,
    b: 0,
    Omega: p.Omega,
    z0: p.theta0,
    v0: p.omega0,
  };
}

/** How the linearised free motion θ̈ + αθ̇ + ω_n²θ = 0 decays: oscillating while α < 2ω_n. */
export type Damping = 'none' | 'underdamped' | 'critical' | 'overdamped';

export function pendulumAnalysis(p: PendulumParams) {
  const { g, L, alpha, A, Omega } = p;
  const omega_n = Math.sqrt(g / L);
  const damping: Damping =
    alpha === 0
      ? 'none'
      : Math.abs(alpha - 2 * omega_n) <= 1e-12 * alpha
        ? 'critical'
        : alpha < 2 * omega_n
          ? 'underdamped'
          : 'overdamped';
  const response = hypot(omega_n * omega_n - Omega * Omega, alpha * Omega);
  // Figures that do not exist (no gravity, resonance without damping) or overflow are left out.
  const zeta = alpha / (2 * omega_n);
  const steadyAmplitude = A / response;
  return {
    /** Natural angular frequency √(g/L) of small swings (rad/s). */
    omega_n,
    /** Initial energy per unit mass (J/kg). */
    E0: pendulumEnergy(g, L, p.theta0, p.omega0),
    ...freeMotion(g, L, p.theta0, p.omega0),
    damping,
    /** ζ = α/(2ω_n), where there is gravity. */
    ...(g > 0 && Number.isFinite(zeta) ? { zeta } : {}),
    /** Steady amplitude of the linearised driven pendulum, A/√((ω_n² − Ω²)² + (αΩ)²) (rad): when driven, and not undamped at resonance. */
    ...(A > 0 && Number.isFinite(steadyAmplitude) ? { steady_amplitude: steadyAmplitude } : {}),
  };
}
export type PendulumAnalysis = ReturnType<typeof pendulumAnalysis>;

export const pendulum: OdeModel<PendulumParams, PendulumAnalysis> = {
  kind: 'ode',
  id: 'pendulum',
  title: 'Simple, damped and driven pendulum',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Large swing near the separatrix”: the period grows far beyond the small-angle one. Drag the bob.',
  summary:
    'A rigid pendulum at any amplitude: the exact period from the elliptic integral, damping, resonance and a chaotic drive with its stroboscopic map.',
  params: pendulumParams.specs,
  presets: [
    { name: 'small-swing', label: 'Small swing (θ₀ = 0.1): the small-angle period holds', values: { theta0: 0.1 } },
    { name: 'large-swing', label: 'Large swing near the separatrix (θ₀ = 3)', values: { theta0: 3 } },
    { name: 'over-the-top', label: 'Over the top: a full rotation (ω₀ = 7)', values: { theta0: 0, omega0: 7 } },
    { name: 'damped', label: 'Damped, underdamped (α = 0.5)', values: { alpha: 0.5 } },
    {
      name: 'resonance',
      label: 'Driven near resonance (Ω ≈ ω_n)',
      values: { alpha: 0.2, A: 0.2, Omega: 3.1, theta0: 0 },
    },
    {
      name: 'chaotic-drive',
      label: 'Chaotic drive (g = L = 1, α = 0.5, A = 1.5, Ω = 2/3)',
      values: { g: 1, L: 1, alpha: 0.5, A: 1.5, Omega: 2 / 3 },
    },
  ],
  stateNames: STATE,
  observableNames: ['E', 'theta_exact'],
  observableInfo: {
    E: { label: 'energy per unit mass E', symbol: 'E', unit: 'J/kg' },
    theta_exact: { label: 'small-angle θ, exact', symbol: 'θ_lin', unit: 'rad' },
  },
  invariants: [{ observable: 'E', conservedWhen: (p) => p.alpha === 0 && p.A === 0 }],
  eventNames: ['turn', 'strobe'],
  defaults: { tEnd: 60, every: 0.02 },
  solverDefaults: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const { g, L, alpha, A, Omega } = p;
    const gOverL = g / L;
    const smallAngle = linearOscillator(smallAngleOscillator(p));
    return {
      initialState: () => {
        const y = new Float64Array(STATE.length);
        y[THETA] = p.theta0;
        y[OMEGA] = p.omega0;
        return y;
      },
      derivative(t, y, dydt) {
        const theta = y[THETA]!;
        const omega = y[OMEGA]!;
        dydt[THETA] = omega;
        dydt[OMEGA] = A * cos(Omega * t) - alpha * omega - gOverL * sin(theta);
      },
      jacobian(_t, y, jacobian) {
        jacobian[0] = 0;
        jacobian[1] = 1;
        jacobian[2] = -gOverL * cos(y[THETA]!);
        jacobian[3] = -alpha;
      },
      observe(t, y, out) {
        out[0] = pendulumEnergy(g, L, y[THETA]!, y[OMEGA]!);
        out[1] = smallAngle(t);
      },
      events: [
        {
          // ω = 0: the bob turns back; θ there is the swing's amplitude (signed).
          name: 'turn',
          direction: 0,
          action: 'record',
          valueNames: ['theta'],
          value: (_t, y) => y[OMEGA]!,
          values(_t, y, out) {
            out[0] = y[THETA]!;
          },
        },
        {
          // sin(Ωt/2) changes sign exactly at t = 2πn/Ω, once per drive period: the stroboscope.
          name: 'strobe',
          direction: 0,
          action: 'record',
          valueNames: ['theta_wrapped', 'omega'],
          value: (t) => sin(0.5 * Omega * t),
          values(_t, y, out) {
            out[0] = wrapAngle(y[THETA]!);
            out[1] = y[OMEGA]!;
          },
        },
      ],
      // At most one stroboscope crossing per step, so the step's cubic cannot hide a pair of them.
      ...(Omega > 0 ? { maxStep: Math.PI / (2 * Omega) } : {}),
    };
  },
  analysis: pendulumAnalysis,
  script: pendulumScript,
};
