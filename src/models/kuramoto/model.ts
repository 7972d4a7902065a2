import { type OdeModel, type ParamValues, numberParam } from '../../core/model';
import { Coupling, type CouplingKind, orderParameter } from './coupling';
import { type Distribution, type Sampling, criticalCoupling, oscillators } from './frequencies';

/**
 * N phase oscillators θ̇i = ωi + (K/N) Σj sin(θj − θi), all-to-all through the order parameter
 * (O(N)) or on a ring of k neighbours a side; with inertia M > 0 the reader's mechanical analog
 * M θ̈i + θ̇i = ωi + coupling (damping D = 1), the bridge to the swing equation.
 */

function choice<T extends string>(p: ParamValues, name: string): T {
  return p[name] as T;
}

/** Natural frequencies and initial phases for these parameters (the view colours dots by ω). */
export function oscillatorsOf(p: ParamValues) {
  return oscillators(numberParam(p, 'N'), choice<Distribution>(p, 'dist'), numberParam(p, 'gamma'), choice<Sampling>(p, 'sampling'), numberParam(p, 'seed'));
}

export function criticalCouplingOf(p: ParamValues): number {
  return criticalCoupling(choice<Distribution>(p, 'dist'), numberParam(p, 'gamma'));
}

const isRing = (p: ParamValues) => p.coupling === 'ring';
/** Where RK4's stability region meets the negative real axis: h·λ ≥ −2.785. */
const RK4_REAL_STABILITY = 2.785;

export const kuramoto: OdeModel = {
  kind: 'ode',
  id: 'kuramoto',
  title: 'Kuramoto oscillators: synchronisation',
  chapter: '3',
  chapterTitle: 'Kuramoto oscillators and power networks',
  summary: 'Thousands of phase oscillators with spread natural frequencies lock together once the coupling passes Kc.',
  params: [
    { name: 'N', label: 'oscillators N', unit: '', kind: 'integer', min: 2, max: 100000, default: 200, scale: 'log', group: 'physical' },
    { name: 'K', label: 'coupling K', unit: 'rad/s', kind: 'number', min: 0, max: 10, default: 1, group: 'physical' },
    { name: 'dist', label: 'frequency distribution', unit: '', kind: 'choice', choices: ['uniform', 'normal', 'lorentzian'], default: 'lorentzian', group: 'physical' },
    { name: 'gamma', label: 'spread γ', unit: 'rad/s', kind: 'number', min: 0, max: 5, default: 0.5, group: 'physical' },
    { name: 'coupling', label: 'coupling', unit: '', kind: 'choice', choices: ['all', 'ring'], default: 'all', group: 'physical' },
    { name: 'k_neighbors', label: 'neighbours each side k', unit: '', kind: 'integer', min: 1, max: 1000, default: 10, scale: 'log', group: 'physical', relevantWhen: isRing },
    { name: 'M', label: 'inertia M', unit: 's', kind: 'number', min: 0, max: 10, default: 0, group: 'physical' },
    { name: 'sampling', label: 'frequency sampling', unit: '', kind: 'choice', choices: ['random', 'quantile'], default: 'random', group: 'initial' },
    { name: 'seed', label: 'random seed', unit: '', kind: 'integer', min: 1, max: 2147483647, default: 1, group: 'initial' },
  ],
  presets: [
    { name: 'incoherent', label: 'Below Kc: incoherent (K = 0.5)', values: { K: 0.5, N: 2000 } },
    { name: 'locking', label: 'Above Kc: a locked cluster (K = 2, N = 2000)', values: { K: 2, N: 2000 } },
    { name: 'thermodynamic', label: 'N = 20,000, quantile frequencies (K = 1.5)', values: { K: 1.5, N: 20000, sampling: 'quantile' } },
    { name: 'uniform-onset', label: 'Uniform frequencies just above 4γ/π (K = 0.66)', values: { dist: 'uniform', K: 0.66, N: 5000, sampling: 'quantile' } },
    { name: 'ring-waves', label: 'Ring, identical oscillators: twisted waves', values: { coupling: 'ring', gamma: 0, K: 2, N: 400, k_neighbors: 5 } },
    { name: 'inertia', label: 'With inertia (M = 2): the swing-equation analog', values: { M: 2, K: 3, N: 2000 } },
  ],
  stateNames: [],
  stateNamesFor(p) {
    const n = numberParam(p, 'N');
    const names = Array.from({ length: n }, (_, i) => `theta_${i + 1}`);
    return numberParam(p, 'M') > 0 ? [...names, ...names.map((_, i) => `dtheta_${i + 1}`)] : names;
  },
  compactColumns: true,
  observableNames: ['r', 'psi'],
  invariants: [],
  eventNames: [],
  defaults: { tEnd: 100, every: 0.1, speed: 5 },
  solverDefaults: { method: 'rk4', rtol: 1e-6, atol: 1e-8, dt: 0.05 },
  checkParams(p) {
    const n = numberParam(p, 'N');
    const k = numberParam(p, 'k_neighbors');
    if (isRing(p) && 2 * k >= n) return `k_neighbors = ${k} is not allowed with N = ${n}: a ring of N oscillators has at most (N − 1)/2 neighbours a side, so N must exceed 2·k_neighbors`;
    return null;
  },
  warnings(p, solver) {
    const inertia = numberParam(p, 'M');
    // RK4's stability interval on the negative real axis ends at −2.785: the velocities relax at rate 1/M.
    if (inertia > 0 && solver?.method === 'rk4' && solver.dt > RK4_REAL_STABILITY * inertia)
      return [`M = ${inertia} s with an RK4 step of ${solver.dt} s: the velocities relax at rate 1/M, which RK4 follows only for dt < 2.785·M = ${Number((RK4_REAL_STABILITY * inertia).toPrecision(3))} s. Expect this run to blow up; lower the step or raise M.`];
    return [];
  },
  create(p) {
    const n = numberParam(p, 'N');
    const inertia = numberParam(p, 'M');
    const { omega, theta0 } = oscillatorsOf(p);
    const coupling = new Coupling(n, choice<CouplingKind>(p, 'coupling'), numberParam(p, 'K'), numberParam(p, 'k_neighbors'));
    const term = new Float64Array(n);
    return {
      initialState() {
        if (inertia === 0) return theta0.slice();
        // Each oscillator starts at its own natural frequency.
        const y = new Float64Array(2 * n);
        y.set(theta0);
        y.set(omega, n);
        return y;
      },
      derivative:
        inertia === 0
          ? (_t, y, dydt) => {
              coupling.evaluate(y, term);
              for (let i = 0; i < n; i++) dydt[i] = omega[i]! + term[i]!;
            }
          : (_t, y, dydt) => {
              coupling.evaluate(y, term);
              const rate = 1 / inertia;
              for (let i = 0; i < n; i++) {
                const velocity = y[n + i]!;
                dydt[i] = velocity;
                dydt[n + i] = rate * (omega[i]! + term[i]! - velocity);
              }
            },
      observe(_t, y, out) {
        orderParameter(y, n, out);
      },
      events: [],
    };
  },
  analysis(p) {
    const Kc = criticalCouplingOf(p);
    const K = numberParam(p, 'K');
    return {
      Kc,
      // Kuramoto's self-consistency, exact for the Lorentzian as N → ∞ (all-to-all, M = 0).
      ...(p.dist === 'lorentzian' && p.coupling === 'all' && numberParam(p, 'M') === 0 ? { rTheory: K > Kc ? Math.sqrt(1 - Kc / K) : 0 } : {}),
    };
  },
};
