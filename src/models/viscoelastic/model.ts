import { cos, exp, expm1, sin } from '../../core/libm';
import type { OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { viscoelasticScript } from './script';

/**
 * Linear viscoelastic solids of springs and dashpots under the three standard tests:
 * - Maxwell: spring E1 and dashpot η in series, ε̇ = σ̇/E1 + σ/η;
 * - Kelvin–Voigt: spring E1 and dashpot η side by side, σ = E1 ε + η ε̇;
 * - standard linear solid (Zener, Maxwell form): spring E1 beside a Maxwell arm (E2, η).
 * The state is the dashpot's strain ε_v, the one internal variable. Every case is then
 *   ε̇_v = −λ ε_v + κ u(t),
 * u the load (the stress σ0 in creep, the strain in relaxation and the dynamic test), with λ and κ
 * of the solid; σ and ε follow from ε_v and the load. The same linear equation has a closed form
 * for each load, which the run carries as `sigma_exact` and `eps_exact`.
 */

export const viscoelasticParams = defineParams(
  {
    solid: choice(['maxwell', 'kelvin-voigt', 'sls'] as const, {
      label: 'Solid',
      default: 'maxwell',
      group: 'physical',
    }),
    E1: num({ label: 'Spring E₁', unit: 'Pa', min: 1e3, max: 1e10, default: 1e6, scale: 'log', group: 'physical' }),
    E2: num({ label: 'Arm spring E₂', unit: 'Pa', min: 1e3, max: 1e10, default: 1e6, scale: 'log', group: 'physical' }),
    eta: num({
      label: 'Viscosity η',
      unit: 'Pa·s',
      min: 1e3,
      max: 1e12,
      default: 1e6,
      scale: 'log',
      group: 'physical',
    }),
    test: choice(['creep', 'relaxation', 'dynamic'] as const, {
      label: 'Test',
      default: 'relaxation',
      group: 'initial',
    }),
    sigma0: num({
      label: 'Creep stress σ₀',
      unit: 'Pa',
      min: 1,
      max: 1e9,
      default: 1e3,
      scale: 'log',
      group: 'initial',
    }),
    eps0: num({ label: 'Strain ε₀', unit: '', min: 1e-6, max: 1, default: 0.01, scale: 'log', group: 'initial' }),
    omega: num({
      label: 'Frequency ω',
      unit: 'rad/s',
      min: 0.001,
      max: 1000,
      default: 1,
      scale: 'log',
      group: 'initial',
    }),
    t_unload: num({
      label: 'Unloading time (0: never)',
      unit: 's',
      min: 0,
      max: 1e6,
      default: 0,
      scale: 'log',
      logFloor: 0.01,
      group: 'initial',
    }),
  },
  {
    E2: (p) => p.solid === 'sls',
    sigma0: (p) => p.test === 'creep',
    t_unload: (p) => p.test === 'creep',
    eps0: (p) => p.test !== 'creep',
    omega: (p) => p.test === 'dynamic',
  },
);
export type ViscoelasticParams = ParamsOf<typeof viscoelasticParams>;

const STATE = ['eps_v'] as const;
export const viscoelasticState = stateLayout(STATE);

/** The solid's relaxation time τ: η/E1 for Maxwell and Kelvin–Voigt, η/E2 for the arm of the SLS. */
export function relaxationTime(p: ViscoelasticParams): number {
  return p.solid === 'sls' ? p.eta / p.E2 : p.eta / p.E1;
}

/** The dynamic moduli at ω: storage E′, loss E″ and tan δ = E″/E′ (steady sinusoidal strain). */
export function dynamicModuli(p: ViscoelasticParams) {
  const { E1, E2, eta, omega } = p;
  const wt = omega * relaxationTime(p);
  const share = 1 / (1 + wt * wt);
  const [storage, loss] =
    p.solid === 'kelvin-voigt'
      ? [E1, eta * omega]
      : p.solid === 'maxwell'
        ? [E1 * wt * wt * share, E1 * wt * share]
        : [E1 + E2 * wt * wt * share, E2 * wt * share];
  return { E_storage: storage, E_loss: loss, tan_delta: loss / storage };
}

/**
 * The solid as numbers: ε̇_v = −λ ε_v + κ u + μ u̇, σ = a_v ε_v + a_u u + a_du u̇ and
 * ε = b_v ε_v + b_u u, u the load (the stress in creep, the strain otherwise). Kelvin–Voigt under
 * a prescribed strain has its dashpot strain equal to the strain: ε̇_v = u̇ (μ = 1), and
 * σ = E1 ε + η ε̇ takes the load's own rate, never a difference.
 */
export function constitution(p: ViscoelasticParams) {
  const { E1, E2, eta } = p;
  const law = (lambda: number, kappa: number, mu: number, stress: number[], strain: number[]) => ({
    lambda,
    kappa,
    mu,
    stress: { v: stress[0]!, u: stress[1]!, du: stress[2]! },
    strain: { v: strain[0]!, u: strain[1]! },
  });
  if (p.test === 'creep') {
    if (p.solid === 'maxwell') return law(0, 1 / eta, 0, [0, 1, 0], [1, 1 / E1]);
    if (p.solid === 'kelvin-voigt') return law(E1 / eta, 1 / eta, 0, [0, 1, 0], [1, 0]);
    const sum = E1 + E2;
    return law((E1 * E2) / (eta * sum), E2 / (eta * sum), 0, [0, 1, 0], [E2 / sum, 1 / sum]);
  }
  if (p.solid === 'maxwell') return law(E1 / eta, E1 / eta, 0, [-E1, E1, 0], [0, 1]);
  if (p.solid === 'kelvin-voigt') return law(0, 0, 1, [0, E1, eta], [0, 1]);
  return law(E2 / eta, E2 / eta, 0, [-E2, E1 + E2, 0], [0, 1]);
}

/**
 * The load u(t) and its rate: σ0 while `loaded` (the mode the unloading switches off) in creep,
 * ε0 in relaxation, ε0 sin ωt in the dynamic test.
 */
function loading(p: ViscoelasticParams) {
  const { test, sigma0, eps0, omega } = p;
  if (test === 'creep') return { value: (_t: number, loaded: number) => sigma0 * loaded, rate: () => 0 };
  if (test === 'relaxation') return { value: () => eps0, rate: () => 0 };
  return {
    value: (t: number) => eps0 * sin(omega * t),
    rate: (t: number) => eps0 * omega * cos(omega * t),
  };
}

/** ε_v at the start: 0 (the dashpot has not moved), except Kelvin–Voigt's, which is the strain itself. */
export function initialViscousStrain(p: ViscoelasticParams): number {
  return p.solid === 'kelvin-voigt' && p.test === 'relaxation' ? p.eps0 : 0;
}

/**
 * The closed form of ε_v(t) for ε̇_v = −λ ε_v + κ u(t), from ε_v(0): a step load gives
 * ε_v0 e^{−λt} + (κu/λ)(1 − e^{−λt}) (κut when λ = 0), removed at t_unload after which ε_v
 * relaxes as e^{−λ(t − t_u)}; a sine gives the steady κε0 (λ sin ωt − ω cos ωt)/(λ² + ω²) plus
 * the transient that starts it from 0. Kelvin–Voigt under a strain: ε_v is the strain.
 */
export function exactViscousStrain(p: ViscoelasticParams): (t: number) => number {
  const { lambda, kappa } = constitution(p);
  const start = initialViscousStrain(p);
  if (p.solid === 'kelvin-voigt' && p.test !== 'creep') {
    const load = loading(p);
    return (t) => (t === 0 ? start : load.value(t, 1));
  }
  const step = (from: number, u: number, t: number) =>
    lambda === 0 ? from + kappa * u * t : from * exp(-lambda * t) - (kappa * u * expm1(-lambda * t)) / lambda;
  if (p.test === 'dynamic') {
    const { eps0, omega } = p;
    const scale = (kappa * eps0) / (lambda * lambda + omega * omega);
    return (t) => scale * (lambda * sin(omega * t) - omega * cos(omega * t)) + scale * omega * exp(-lambda * t);
  }
  const u = p.test === 'creep' ? p.sigma0 : p.eps0;
  const unload = p.test === 'creep' && p.t_unload > 0 ? p.t_unload : Number.POSITIVE_INFINITY;
  return (t) => (t < unload ? step(start, u, t) : step(step(start, u, unload), 0, t - unload));
}

export function viscoelasticAnalysis(p: ViscoelasticParams) {
  const tau = relaxationTime(p);
  return {
    /** The relaxation time τ (s): η/E1, or η/E2 for the SLS's arm. */
    tau,
    /** SLS creep's retardation time η(E1 + E2)/(E1 E2) (s). */
    ...(p.solid === 'sls' ? { tau_creep: (p.eta * (p.E1 + p.E2)) / (p.E1 * p.E2) } : {}),
    ...dynamicModuli(p),
  };
}
export type ViscoelasticAnalysis = ReturnType<typeof viscoelasticAnalysis>;

/** The page's finest sampling interval (s). */
const MIN_DISPLAY_EVERY = 1e-4;

export const viscoelastic: OdeModel<ViscoelasticParams, ViscoelasticAnalysis> = {
  kind: 'ode',
  id: 'viscoelastic',
  title: 'Viscoelastic solids: Maxwell, Kelvin–Voigt and the standard linear solid',
  chapter: '5',
  chapterTitle: 'Linear viscoelasticity',
  tryThis:
    'Switch the test to dynamic: the stress leads the strain by δ, and the σ–ε loop’s area is the energy lost a cycle.',
  summary:
    'Springs and dashpots under creep, relaxation and a sinusoidal strain: the relaxation time, creep recovery, the hysteresis loop and tan δ, each beside its closed form.',
  params: viscoelasticParams.specs,
  presets: [
    { name: 'maxwell-relaxation', label: 'Maxwell: stress relaxation', values: {} },
    {
      name: 'kv-creep',
      label: 'Kelvin–Voigt: creep and recovery at 3 s',
      values: { solid: 'kelvin-voigt', test: 'creep', t_unload: 3 },
    },
    { name: 'sls-relaxation', label: 'Standard linear solid: relaxation to E₁', values: { solid: 'sls' } },
    {
      name: 'sls-dynamic',
      label: 'Standard linear solid: sinusoidal strain, ωτ = 1',
      values: { solid: 'sls', test: 'dynamic' },
    },
    {
      name: 'maxwell-creep',
      label: 'Maxwell: creep that never stops, recovery at 5 s',
      values: { test: 'creep', t_unload: 5 },
    },
  ],
  stateNames: STATE,
  observableNames: ['sigma', 'eps', 'J', 'Erel', 'sigma_exact', 'eps_exact'],
  observableInfo: {
    sigma: { label: 'stress σ', symbol: 'σ', unit: 'Pa' },
    eps: { label: 'strain ε', symbol: 'ε', unit: '1' },
    J: { label: 'creep compliance J = ε/σ₀', symbol: 'J', unit: '1/Pa' },
    Erel: { label: 'relaxation modulus E_rel = σ/ε₀', symbol: 'E_rel', unit: 'Pa' },
    sigma_exact: { label: 'stress σ, exact', symbol: 'σ_exact', unit: 'Pa' },
    eps_exact: { label: 'strain ε, exact', symbol: 'ε_exact', unit: '1' },
  },
  invariants: [],
  eventNames: ['unload'],
  defaults: { tEnd: 10, every: 0.01 },
  // auto: a stiff solid (τ of microseconds against a run of seconds) takes the implicit method by itself.
  solverDefaults: { method: 'auto', rtol: 1e-10, atol: 1e-16, dt: 0.001 },
  // Fifty samples a relaxation time and twenty a cycle, but never finer than 1e-4 s: a solid with
  // τ = 1 µs would otherwise send a page at speed 1 close to a million samples a frame.
  displayEvery: (p) =>
    Math.min(
      0.01,
      Math.max(relaxationTime(p) / 50, MIN_DISPLAY_EVERY),
      p.test === 'dynamic' ? Math.max(0.05 / p.omega, MIN_DISPLAY_EVERY / 2) : Number.POSITIVE_INFINITY,
    ),
  create(p) {
    const { lambda, kappa, mu, stress, strain } = constitution(p);
    const load = loading(p);
    const exact = exactViscousStrain(p);
    const { sigma0, eps0 } = p;
    const unloads = p.test === 'creep' && p.t_unload > 0;
    const write = (t: number, v: number, loaded: number, out: Float64Array, offset: number) => {
      const u = load.value(t, loaded);
      out[offset] = stress.v * v + stress.u * u + stress.du * load.rate(t);
      out[offset + 1] = strain.v * v + strain.u * u;
    };
    return {
      initialState: () => Float64Array.of(initialViscousStrain(p)),
      modes: [{ name: 'loaded', initial: 1 }],
      derivative(t, y, dydt, modes) {
        dydt[0] = -lambda * y[0]! + kappa * load.value(t, modes![0]!) + mu * load.rate(t);
      },
      jacobian(_t, _y, J) {
        J[0] = -lambda;
      },
      observe(t, y, out, modes) {
        const loaded = modes![0]!;
        write(t, y[0]!, loaded, out, 0);
        out[2] = out[1]! / sigma0;
        out[3] = out[0]! / eps0;
        write(t, exact(t), loaded, out, 4);
      },
      events: [],
      timeEvents: unloads
        ? [
            {
              name: 'unload',
              time: p.t_unload,
              valueNames: ['eps'],
              apply(_t, _y, modes) {
                modes[0] = 0;
                return null;
              },
              values(_t, y, out) {
                out[0] = strain.v * y[0]!;
              },
            },
          ]
        : [],
    };
  },
  script: viscoelasticScript,
  analysis: viscoelasticAnalysis,
};
