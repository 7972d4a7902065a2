import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { MatrixExponential2 } from '../../core/exponentialDifferences';
import { motorScript } from './script';

/**
 * A permanent-magnet DC motor: the armature circuit (resistance R, inductance L, back-emf kv ω)
 * driven by a constant voltage V, and the rotor (inertia I, viscous friction B, torque kt i):
 *   L di/dt = V − R i − kv ω,   I dω/dt = kt i − B ω,
 * that is d/dt [ω, i] = A [ω, i] + [0, 1/L] V with A = [[−B/I, kt/I], [−kv/L, −R/L]].
 *
 * Linear with a constant input, so the whole motion is x(t) = x_ss + e^{At}(x0 − x_ss), with the
 * steady state x_ss = (kt V, B V)/(B R + kt kv). `omega_exact` and `i_exact` are that formula,
 * evaluated per sample. Not with mathjs's expm: it allocates matrices on every call (observe must not
 * allocate), and a table of e^{Aτ} on a fixed grid would not serve the arbitrary times of the dense
 * output. Instead e^{At} = C(t) I + S(t)(A − μI) on the spectrum (exponentialDifferences.ts), from
 * the eigenvalues found once in create(): exact at every t, continuous where the eigenvalues merge,
 * and held to mathjs's expm by the tests.
 */

export const motorParams = defineParams({
  R: num({ label: 'armature resistance R', unit: 'Ω', min: 0.1, max: 10, default: 1, scale: 'log', group: 'physical' }),
  L: num({
    label: 'armature inductance L',
    unit: 'H',
    min: 0.01,
    max: 5,
    default: 0.5,
    scale: 'log',
    group: 'physical',
  }),
  kv: num({
    label: 'back-emf constant kv',
    unit: 'V·s/rad',
    min: 0.001,
    max: 1,
    default: 0.01,
    scale: 'log',
    group: 'physical',
  }),
  kt: num({
    label: 'torque constant kt',
    unit: 'N·m/A',
    min: 0.001,
    max: 1,
    default: 0.01,
    scale: 'log',
    group: 'physical',
  }),
  I: num({
    label: 'rotor inertia I',
    unit: 'kg·m²',
    min: 0.001,
    max: 1,
    default: 0.01,
    scale: 'log',
    group: 'physical',
  }),
  B: num({ label: 'viscous friction B', unit: 'N·m·s', min: 0, max: 1, default: 0.1, group: 'physical' }),
  V: num({ label: 'supply voltage V', unit: 'V', min: 0, max: 24, default: 1, group: 'physical' }),
  omega0: num({ label: 'ω(0)', unit: 'rad/s', min: -100, max: 100, default: 0, group: 'initial' }),
  i0: num({ label: 'i(0)', unit: 'A', min: -20, max: 20, default: 0, group: 'initial' }),
});
export type MotorParams = ParamsOf<typeof motorParams>;

const STATE = ['omega', 'i'] as const;
export const motorState = stateLayout(STATE);
const { omega: OMEGA, i: CURRENT } = motorState;

const OBSERVABLES = ['torque', 'back_emf', 'angle', 'omega_exact', 'i_exact'] as const;
export const motorObservables = stateLayout(OBSERVABLES);

/** The state matrix A of d/dt [ω, i] = A [ω, i] + [0, V/L], row by row. */
export function stateMatrix(p: MotorParams): [number, number, number, number] {
  return [-p.B / p.I, p.kt / p.I, -p.kv / p.L, -p.R / p.L];
}

/** The steady speed and current under V: B ω = kt i and V = R i + kv ω. */
export function steadyState(p: MotorParams): { omega: number; i: number } {
  const denominator = p.B * p.R + p.kt * p.kv;
  return { omega: (p.kt * p.V) / denominator, i: (p.B * p.V) / denominator };
}

export function motorAnalysis(p: MotorParams) {
  const exponential = new MatrixExponential2(...stateMatrix(p));
  const [r1, i1, r2, i2] = exponential.roots;
  const steady = steadyState(p);
  // I/B: none without friction, and none where a subnormal B would make it overflow.
  const mechanical = p.I / p.B;
  return {
    /** The eigenvalues of A (1/s), as {re, im}: real ones in descending order. */
    eigenvalues: [
      { re: r1!, im: i1! },
      { re: r2!, im: i2! },
    ],
    /** The time constants −1/Re λ of the two modes (s), slowest first. Both are finite: Re λ < 0 for every allowed value. */
    time_constants: [-1 / r1!, -1 / r2!],
    /** Whether the approach to the steady state oscillates (complex eigenvalues). */
    oscillates: i1 !== 0,
    /** The steady speed kt V/(B R + kt kv) (rad/s) and current B V/(B R + kt kv) (A). */
    omega_ss: steady.omega,
    i_ss: steady.i,
    /** The steady torque kt i_ss (N·m), all of it spent on friction. */
    torque_ss: p.kt * steady.i,
    /** The electrical time constant L/R and, with friction, the mechanical I/B (s; left out where it overflows): the eigenvalues without the coupling kt kv. */
    tau_electrical: p.L / p.R,
    ...(Number.isFinite(mechanical) ? { tau_mechanical: mechanical } : {}),
    /** Held still (ω = 0): the stall current V/R and torque kt V/R. */
    stall_current: p.V / p.R,
    stall_torque: (p.kt * p.V) / p.R,
    /** Without friction the motor would run at V/kv, where the back-emf meets the supply. */
    no_load_speed: p.V / p.kv,
  };
}
export type MotorAnalysis = ReturnType<typeof motorAnalysis>;

export const dcMotor: OdeModel<MotorParams, MotorAnalysis> = {
  kind: 'ode',
  id: 'dc-motor',
  title: 'DC motor: armature circuit and rotor',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Start-up at 24 V”, then “Switched off” to watch the speed coast down.',
  summary:
    'A permanent-magnet DC motor switched onto a voltage: the current surges, the back-emf builds up and the rotor settles to kt V/(BR + kt kv). A linear system of two states, solved exactly by its matrix exponential.',
  params: motorParams.specs,
  presets: [
    { name: 'start-up', label: 'Start-up from rest at 1 V (the defaults)', values: {} },
    { name: 'full-voltage', label: 'Start-up at 24 V', values: { V: 24 } },
    { name: 'coast-down', label: 'Switched off: spinning at 10 rad/s, V = 0', values: { V: 0, omega0: 10 } },
    {
      name: 'fast-electrics',
      label: 'Fast electrics: L = 0.01 H, the current leads the speed',
      values: { L: 0.01 },
    },
    {
      name: 'oscillating',
      label: 'Strong coupling, little friction: the speed overshoots by half (complex eigenvalues)',
      values: { kv: 0.1, kt: 0.1, B: 0.001, R: 0.2 },
    },
  ],
  stateNames: STATE,
  observableNames: OBSERVABLES,
  observableInfo: {
    torque: { label: 'motor torque kt·i', symbol: 'τ', unit: 'N·m' },
    back_emf: { label: 'back emf kv·ω', symbol: 'e', unit: 'V' },
    angle: { label: 'rotor angle φ', symbol: 'φ', unit: 'rad' },
    omega_exact: { label: 'speed ω, exact', symbol: 'ω_exact', unit: 'rad/s' },
    i_exact: { label: 'current i, exact', symbol: 'i_exact', unit: 'A' },
  },
  invariants: [],
  eventNames: [],
  defaults: { tEnd: 5, every: 0.01 },
  // Verner 9(8), not DOP853: where the fast mode is stiff (λ = −26 1/s beside −0.8) DOP853's error estimate lets its
  // step ride the stability boundary (|hλ| ≈ 12) and misses errors of 1e-6 at rtol 1e-11; Verner 9(8) holds 5e-12.
  solverDefaults: { method: 'vern9', rtol: 1e-11, atol: 1e-12, dt: 0.0001 },
  create(p) {
    const { R, L, kv, kt, I, B, V } = p;
    const exponential = new MatrixExponential2(...stateMatrix(p));
    const steady = steadyState(p);
    const offsetOmega = p.omega0 - steady.omega;
    const offsetCurrent = p.i0 - steady.i;
    const exact = new Float64Array(2);
    return {
      initialState: () => Float64Array.of(p.omega0, p.i0),
      derivative(_t, y, dydt) {
        const omega = y[OMEGA]!;
        const current = y[CURRENT]!;
        dydt[OMEGA] = (kt * current - B * omega) / I;
        dydt[CURRENT] = (V - R * current - kv * omega) / L;
      },
      jacobian(_t, _y, jacobian) {
        jacobian[0] = -B / I;
        jacobian[1] = kt / I;
        jacobian[2] = -kv / L;
        jacobian[3] = -R / L;
      },
      observe(t, y, out) {
        out[0] = kt * y[CURRENT]!;
        out[1] = kv * y[OMEGA]!;
        // The rotor's angle from 0 at t = 0: ∫ω = ω_ss t + ∫₀ᵗ e^{As} ds (x0 − x_ss), of the exact motion.
        exponential.integral(t, offsetOmega, offsetCurrent, exact);
        out[2] = steady.omega * t + exact[0]!;
        exponential.apply(t, offsetOmega, offsetCurrent, exact);
        out[3] = steady.omega + exact[0]!;
        out[4] = steady.i + exact[1]!;
      },
      events: [],
    };
  },
  analysis: motorAnalysis,
  script: motorScript,
};
