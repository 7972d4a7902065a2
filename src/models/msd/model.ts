import type { ObservableInfo, OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { ANALOGIES, analogies } from './analogies';
import { eigenvalues2 } from '../../core/exponentialDifferences';
import { linearOscillator } from '../../core/linearOscillator';
import { msdScript } from './script';
import { sin, atan2, hypot } from '../../core/libm';

/**
 * The linear oscillator m z̈ + c ż + k z = F(t): free, damped, or driven by a step F0 (switched on
 * at t = 0) or a sine F0 sin(Ωt). With ω0 = √(k/m) and ζ = c/(2√(mk)) it is z̈ + 2ζω0 ż + ω0² z = F/m:
 * underdamped for ζ < 1, critically damped at 1, overdamped above. E = ½mv² + ½kz² is conserved
 * when c = 0 and nothing drives it.
 *
 * The whole motion has a closed form, `z_exact`, in every regime. With r₁, r₂ the roots of
 * m r² + c r + k = 0 and λ = c/(2m):
 *   z(t) = C(t) z0 + S(t)(λ z0 + v0) + (F0/m) t² E[qt, r₁t, r₂t]   (Re for the step, q = 0; Im for the sine, q = iΩ),
 * where C = ½(e^{r₁t} + e^{r₂t}), S = t E[r₁t, r₂t] and E[…] are divided differences of the
 * exponential (src/core/linearOscillator.ts, on src/core/exponentialDifferences.ts). Divided differences are continuous as nodes merge, so
 * the same formula holds through critical damping (r₁ = r₂) and undamped resonance (iΩ = r₁), where
 * the textbook forms divide by zero or cancel.
 */

export const msdParams = defineParams(
  {
    analogy: choice(ANALOGIES, { label: 'analogy', default: 'mechanical', group: 'physical' }),
    m: num({ label: 'mass m', unit: 'kg', min: 0.1, max: 10, default: 1, scale: 'log', group: 'physical' }),
    k: num({ label: 'stiffness k', unit: 'N/m', min: 0.1, max: 100, default: 1, scale: 'log', group: 'physical' }),
    c: num({ label: 'damping c', unit: 'N·s/m', min: 0, max: 20, default: 0.2, group: 'physical' }),
    force: choice(['none', 'step', 'sine'] as const, { label: 'force F(t)', default: 'none', group: 'physical' }),
    F0: num({ label: 'force amplitude F₀', unit: 'N', min: 0, max: 10, default: 1, group: 'physical' }),
    Omega: num({ label: 'drive frequency Ω', unit: 'rad/s', min: 0, max: 10, default: 1, group: 'physical' }),
    z0: num({ label: 'z(0)', unit: 'm', min: -2, max: 2, default: 1, group: 'initial' }),
    v0: num({ label: 'v(0)', unit: 'm/s', min: -5, max: 5, default: 0, group: 'initial' }),
  },
  { F0: (p) => p.force !== 'none', Omega: (p) => p.force === 'sine' },
);
export type MsdParams = ParamsOf<typeof msdParams>;

const STATE = ['z', 'v'] as const;
export const msdState = stateLayout(STATE);
const { z: Z, v: V } = msdState;

const OBSERVABLES = ['E', 'F', 'z_exact'] as const;
export const msdObservables = stateLayout(OBSERVABLES);

/** The observables in the analogy's names and units: the drive is a voltage in a series circuit, z a charge. */
function msdObservableInfo(p: {
  readonly analogy: (typeof ANALOGIES)[number];
}): Record<(typeof OBSERVABLES)[number], ObservableInfo> {
  const { drive, coordinate } = analogies[p.analogy];
  return {
    E: { label: 'energy E', symbol: 'E', unit: 'J' },
    F: { label: `${drive.name} ${drive.symbol}(t)`, symbol: drive.symbol, unit: drive.unit },
    z_exact: {
      label: `${coordinate.name} ${coordinate.symbol}, exact`,
      symbol: `${coordinate.symbol}_exact`,
      unit: coordinate.unit,
    },
  };
}

export type Regime = 'undamped' | 'underdamped' | 'critical' | 'overdamped';

/** ζ this close to 1 (relative) is critical: c = 2√(mk) is rarely a double exactly. */
const CRITICAL_TOLERANCE = 1e-12;

export function regimeOf(zeta: number): Regime {
  if (zeta === 0) return 'undamped';
  if (Math.abs(zeta - 1) <= CRITICAL_TOLERANCE) return 'critical';
  return zeta < 1 ? 'underdamped' : 'overdamped';
}

/** The steady response to F0 sin(Ωt): amplitude F0/√((k − mΩ²)² + (cΩ)²) and the lag φ of z behind F, in [0, π]. */
export function steadyResponse(p: Pick<MsdParams, 'm' | 'k' | 'c' | 'F0' | 'Omega'>) {
  const { m, k, c, F0, Omega } = p;
  const detuning = k - m * Omega * Omega;
  return { amplitude: F0 / hypot(detuning, c * Omega), phase: atan2(c * Omega, detuning) };
}

/** The frequency response |X/F|(Ω) = 1/√((k − mΩ²)² + (cΩ)²) (m/N), infinite at undamped resonance. */
export function receptance(m: number, k: number, c: number, Omega: number): number {
  return 1 / hypot(k - m * Omega * Omega, c * Omega);
}

export function msdAnalysis(p: MsdParams) {
  const { m, k, c, F0, force } = p;
  const omega0 = Math.sqrt(k / m);
  const zeta = c / (2 * Math.sqrt(m * k));
  const regime = regimeOf(zeta);
  const roots = new Float64Array(4);
  eigenvalues2(0, 1, -k / m, -c / m, roots);
  // √(4mk − c²)/(2m) = ω0√(1 − ζ²), where it is real.
  const omega_d = Math.sqrt(4 * m * k - c * c) / (2 * m);
  const oscillates = regime === 'undamped' || regime === 'underdamped';
  // F0 sin(0·t) is no force at all: no steady response to report.
  const steady = force === 'sine' && p.Omega > 0 ? steadyResponse(p) : null;
  // √(mk)/c: a subnormal c has no finite quality factor, and a figure that overflows is left out.
  const Q = Math.sqrt(m * k) / c;
  return {
    /** Natural angular frequency √(k/m) (rad/s). */
    omega0,
    /** Damping ratio c/(2√(mk)). */
    zeta,
    regime,
    /** The decay rate λ = ζω0 = c/(2m) (1/s) of the envelope, or of the slower of the two exponentials' mean. */
    decay_rate: c / (2 * m),
    /** The roots of m r² + c r + k = 0 (1/s), the eigenvalues of the state matrix, as {re, im}. */
    poles: [
      { re: roots[0]!, im: roots[1]! },
      { re: roots[2]!, im: roots[3]! },
    ],
    /** Damped angular frequency ω0√(1 − ζ²) and period, while the free motion oscillates. */
    ...(oscillates ? { omega_d, T_d: (2 * Math.PI) / omega_d } : {}),
    /** Quality factor 1/(2ζ), when damped. */
    ...(Number.isFinite(Q) ? { Q } : {}),
    /** Static deflection under the step, F0/k (m). */
    ...(force === 'step' ? { z_static: F0 / k } : {}),
    /** Steady amplitude (m) and phase lag (rad) under the sine; absent at undamped resonance, where the motion grows as t F0/(2mω0). */
    ...(steady && Number.isFinite(steady.amplitude)
      ? { steady_amplitude: steady.amplitude, steady_phase: steady.phase }
      : {}),
    ...(steady && !Number.isFinite(steady.amplitude) ? { resonant_growth: F0 / (2 * m * omega0) } : {}),
  };
}
export type MsdAnalysis = ReturnType<typeof msdAnalysis>;

/** Energy stored in the spring and the mass, ½mv² + ½kz² (J). */
export function msdEnergy(m: number, k: number, z: number, v: number): number {
  return 0.5 * (m * v * v + k * z * z);
}

/**
 * The closed form z(t) for these parameters (the linear oscillator with σ = c/2m, ω0 = √(k/m) and
 * the force per unit mass), as a function that allocates nothing per call: it runs per sample in observe.
 */
export function exactDisplacement(p: MsdParams): (t: number) => number {
  const { m, k, c, F0, Omega, z0, v0, force } = p;
  return linearOscillator({
    sigma: c / (2 * m),
    omega0: Math.sqrt(k / m),
    f: force === 'step' ? F0 / m : 0,
    a: 0,
    b: force === 'sine' ? F0 / m : 0,
    Omega,
    z0,
    v0,
  });
}

export const msd: OdeModel<MsdParams, MsdAnalysis> = {
  kind: 'ode',
  id: 'msd',
  title: 'Mass, spring and damper',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try the four damping presets in turn, then “Driven at resonance” and “Beats”.',
  summary:
    'The linear oscillator, free, damped or driven: the three damping regimes, the step response, resonance and beats, each with its exact solution; and the same equation as a torsion pendulum and as series and parallel RLC circuits.',
  params: msdParams.specs,
  presets: [
    { name: 'undamped', label: 'Undamped (c = 0): energy is conserved', values: { c: 0 } },
    { name: 'underdamped', label: 'Underdamped (ζ = 0.2)', values: { c: 0.4 } },
    { name: 'critical', label: 'Critically damped (ζ = 1)', values: { c: 2 } },
    { name: 'overdamped', label: 'Overdamped (ζ = 2.5)', values: { c: 5 } },
    { name: 'step', label: 'Step response from rest (ζ = 0.2)', values: { c: 0.4, force: 'step', z0: 0 } },
    {
      name: 'resonance',
      label: 'Driven at resonance, lightly damped (Ω = ω₀, ζ = 0.05)',
      values: { c: 0.1, force: 'sine', F0: 0.1, Omega: 1, z0: 0 },
    },
    {
      name: 'beat',
      label: 'Beats: undamped, driven near resonance (Ω = 0.9 ω₀)',
      values: { c: 0, force: 'sine', F0: 0.1, Omega: 0.9, z0: 0 },
    },
    {
      name: 'undamped-resonance',
      label: 'Undamped resonance: the amplitude grows without bound',
      values: { c: 0, force: 'sine', F0: 0.05, Omega: 1, z0: 0 },
    },
  ],
  stateNames: STATE,
  observableNames: OBSERVABLES,
  observableInfo: msdObservableInfo(msdParams.defaults),
  observableInfoFor: msdObservableInfo,
  invariants: [
    {
      observable: 'E',
      conservedWhen: (p) => p.c === 0 && (p.force === 'none' || p.F0 === 0 || (p.force === 'sine' && p.Omega === 0)),
    },
  ],
  eventNames: ['turn'],
  defaults: { tEnd: 60, every: 0.02 },
  // Verner 9(8), not DOP853: over 60 random sets across the ranges, DOP853 at these tolerances strays up to 1.2e-9 of
  // the motion's size from z_exact (its error estimate misjudges the stiffer, fast-pole sets), Verner 9(8) 2.8e-12, in fewer steps.
  solverDefaults: { method: 'vern9', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const { m, k, c, F0, Omega, force } = p;
    // F(t) = level + swing·sin(Ωt), with no branch on `force` in the hot loop.
    const level = force === 'step' ? F0 : 0;
    const swing = force === 'sine' ? F0 : 0;
    const exact = exactDisplacement(p);
    return {
      initialState: () => Float64Array.of(p.z0, p.v0),
      derivative(t, y, dydt) {
        const force = level + swing * sin(Omega * t);
        dydt[Z] = y[V]!;
        dydt[V] = (force - c * y[V]! - k * y[Z]!) / m;
      },
      jacobian(_t, _y, jacobian) {
        jacobian[0] = 0;
        jacobian[1] = 1;
        jacobian[2] = -k / m;
        jacobian[3] = -c / m;
      },
      observe(t, y, out) {
        out[0] = msdEnergy(m, k, y[Z]!, y[V]!);
        out[1] = level + swing * sin(Omega * t);
        out[2] = exact(t);
      },
      events: [
        {
          // v = 0: the mass turns back; z there is the half swing's amplitude (signed).
          name: 'turn',
          direction: 0,
          action: 'record',
          valueNames: ['z'],
          value: (_t, y) => y[V]!,
          values(_t, y, out) {
            out[0] = y[Z]!;
          },
        },
      ],
    };
  },
  analysis: msdAnalysis,
  script: msdScript,
};
