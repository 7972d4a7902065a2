import type { OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, int, num } from '../../core/paramBuilders';
import { stateBlocks } from '../../core/stateLayout';
import { Coupling, orderParameter } from './coupling';
import { criticalCoupling, oscillators } from './frequencies';
import { kuramotoScript } from './script';

/**
 * N phase oscillators θ̇i = ωi + (K/N) Σj sin(θj − θi), all-to-all through the order parameter
 * (O(N)) or on a ring of k neighbours a side; with inertia M > 0 the reader's mechanical analog
 * M θ̈i + θ̇i = ωi + coupling (damping D = 1), the bridge to the swing equation.
 */

const isRing = (p: { readonly coupling: string }) => p.coupling === 'ring';

export const kuramotoParams = defineParams(
  {
    N: int({ label: 'oscillators N', min: 2, max: 100000, default: 200, scale: 'log', group: 'physical' }),
    K: num({ label: 'coupling K', unit: 'rad/s', min: 0, max: 10, default: 1, group: 'physical' }),
    dist: choice(['uniform', 'normal', 'lorentzian'] as const, {
      label: 'frequency distribution',
      default: 'lorentzian',
      group: 'physical',
    }),
    gamma: num({ label: 'spread γ', unit: 'rad/s', min: 0, max: 5, default: 0.5, group: 'physical' }),
    coupling: choice(['all', 'ring'] as const, { label: 'coupling', default: 'all', group: 'physical' }),
    k_neighbors: int({
      label: 'neighbours each side k',
      min: 1,
      max: 1000,
      default: 10,
      scale: 'log',
      group: 'physical',
    }),
    M: num({ label: 'inertia M', unit: 's', min: 0, max: 10, default: 0, group: 'physical' }),
    sampling: choice(['random', 'quantile'] as const, {
      label: 'frequency sampling',
      default: 'random',
      group: 'initial',
    }),
    // A seed names a sequence; a slider over 2³¹ of them means nothing: a number field alone.
    seed: int({ label: 'random seed', min: 1, max: 2147483647, default: 1, slider: false, group: 'initial' }),
  },
  { k_neighbors: isRing },
);
export type KuramotoParams = ParamsOf<typeof kuramotoParams>;

/** The state: the N phases θ, then with inertia (M > 0) their N rates θ̇. */
const firstOrderState = (n: number) => stateBlocks(['theta'], n);
const inertialState = (n: number) => stateBlocks(['theta', 'dtheta'], n);
export const kuramotoState = (p: KuramotoParams) => (p.M > 0 ? inertialState(p.N) : firstOrderState(p.N));

/** Natural frequencies and initial phases for these parameters (the view colours dots by ω). */
export function oscillatorsOf(p: KuramotoParams) {
  return oscillators(p.N, p.dist, p.gamma, p.sampling, p.seed);
}

export function criticalCouplingOf(p: KuramotoParams): number {
  return criticalCoupling(p.dist, p.gamma);
}

/** θ̇ = ω + coupling(θ) into `out`: the first-order model's derivative. Reads the first N entries of θ. */
function firstOrderRates(
  p: KuramotoParams,
  omega: Float64Array,
): (t: number, theta: Float64Array, out: Float64Array) => void {
  const n = p.N;
  const coupling = new Coupling(n, p.coupling, p.K, p.k_neighbors);
  const term = new Float64Array(n);
  return (_t, theta, out) => {
    coupling.evaluate(theta, term);
    for (let i = 0; i < n; i++) out[i] = omega[i]! + term[i]!;
  };
}

/**
 * θ̇ of every oscillator in a state, for the page to colour by: the rate block with inertia, and
 * without it ω + coupling(θ). The evaluator is made once per parameter set; the array it returns is
 * reused by the next call.
 */
export function phaseVelocities(
  p: KuramotoParams,
  omega: Float64Array = oscillatorsOf(p).omega,
): (state: Float64Array) => Float64Array {
  if (p.M > 0) {
    const layout = inertialState(p.N);
    return (state) => layout.block(state, 'dtheta');
  }
  const rates = firstOrderRates(p, omega);
  const out = new Float64Array(p.N);
  return (state) => {
    rates(0, state, out);
    return out;
  };
}

/** Kuramoto's r∞ = √(1 − Kc/K) holds for the Lorentzian, all-to-all, first order, as N → ∞. */
export const meanFieldTheoryHolds = (p: KuramotoParams) => p.dist === 'lorentzian' && p.coupling === 'all' && p.M === 0;

export function kuramotoAnalysis(p: KuramotoParams): { readonly Kc: number; readonly rTheory?: number } {
  const Kc = criticalCouplingOf(p);
  const { K } = p;
  return { Kc, ...(meanFieldTheoryHolds(p) ? { rTheory: K > Kc ? Math.sqrt(1 - Kc / K) : 0 } : {}) };
}
export type KuramotoAnalysis = ReturnType<typeof kuramotoAnalysis>;
/** Where RK4's stability region meets the negative real axis: h·λ ≥ −2.785. */
const RK4_REAL_STABILITY = 2.785;

export const kuramoto: OdeModel<KuramotoParams, KuramotoAnalysis> = {
  kind: 'ode',
  id: 'kuramoto',
  title: 'Kuramoto oscillators: synchronisation',
  chapter: '3',
  chapterTitle: 'Kuramoto oscillators and power networks',
  tryThis: 'Slide K past Kc and watch the cluster lock; then run the sweep of r∞ against K.',
  summary: 'Thousands of phase oscillators with spread natural frequencies lock together once the coupling passes Kc.',
  params: kuramotoParams.specs,
  presets: [
    { name: 'incoherent', label: 'Below Kc: incoherent (K = 0.5)', values: { K: 0.5, N: 2000 } },
    { name: 'locking', label: 'Above Kc: a locked cluster (K = 2, N = 2000)', values: { K: 2, N: 2000 } },
    {
      name: 'thermodynamic',
      label: 'N = 20,000, quantile frequencies (K = 1.5)',
      values: { K: 1.5, N: 20000, sampling: 'quantile' },
    },
    {
      name: 'uniform-onset',
      label: 'Uniform frequencies just above 4γ/π (K = 0.66)',
      values: { dist: 'uniform', K: 0.66, N: 5000, sampling: 'quantile' },
    },
    {
      name: 'ring-waves',
      label: 'Ring, identical oscillators: twisted waves',
      values: { coupling: 'ring', gamma: 0, K: 2, N: 400, k_neighbors: 5 },
    },
    { name: 'inertia', label: 'With inertia (M = 2): the swing-equation analog', values: { M: 2, K: 3, N: 2000 } },
  ],
  stateNames: [],
  stateNamesFor: (p) => kuramotoState(p).names,
  compactColumns: true,
  observableNames: ['r', 'psi'],
  observableInfo: {
    r: { label: 'order parameter r', symbol: 'r', unit: '1' },
    psi: { label: 'mean phase ψ', symbol: 'ψ', unit: 'rad' },
  },
  invariants: [],
  eventNames: [],
  // The defaults sit at Kc, where r only fluctuates: the page opens above it, where a cluster locks.
  defaults: { tEnd: 100, every: 0.1, speed: 5, opening: 'locking' },
  solverDefaults: { method: 'rk4', rtol: 1e-6, atol: 1e-8, dt: 0.05 },
  checkParams(p) {
    const { N: n, k_neighbors: k } = p;
    if (isRing(p) && 2 * k >= n)
      return `k_neighbors = ${k} is not allowed with N = ${n}: a ring of N oscillators has at most (N − 1)/2 neighbours a side, so N must exceed 2·k_neighbors`;
    return null;
  },
  warnings(p, solver) {
    const inertia = p.M;
    // RK4's stability interval on the negative real axis ends at −2.785: the velocities relax at rate 1/M.
    if (inertia > 0 && solver?.method === 'rk4' && solver.dt > RK4_REAL_STABILITY * inertia)
      return [
        `M = ${inertia} s with an RK4 step of ${solver.dt} s: the velocities relax at rate 1/M, which RK4 follows only for dt < 2.785·M = ${Number((RK4_REAL_STABILITY * inertia).toPrecision(3))} s. Expect this run to blow up; lower the step or raise M.`,
      ];
    return [];
  },
  create(p) {
    const { N: n, M: inertia } = p;
    const { omega, theta0 } = oscillatorsOf(p);
    const observe = (_t: number, y: Float64Array, out: Float64Array) => orderParameter(y, n, out);
    if (inertia === 0) {
      return { initialState: () => theta0.slice(), derivative: firstOrderRates(p, omega), observe, events: [] };
    }
    const { theta: THETA, dtheta: DTHETA } = inertialState(n).offset;
    const coupling = new Coupling(n, p.coupling, p.K, p.k_neighbors);
    const term = new Float64Array(n);
    const rate = 1 / inertia;
    return {
      initialState() {
        // Each oscillator starts at its own natural frequency.
        const y = new Float64Array(2 * n);
        y.set(theta0, THETA);
        y.set(omega, DTHETA);
        return y;
      },
      derivative(_t, y, dydt) {
        coupling.evaluate(y, term);
        for (let i = 0; i < n; i++) {
          const velocity = y[DTHETA + i]!;
          dydt[THETA + i] = velocity;
          dydt[DTHETA + i] = rate * (omega[i]! + term[i]! - velocity);
        }
      },
      observe,
      events: [],
    };
  },
  analysis: kuramotoAnalysis,
  script: kuramotoScript,
};
