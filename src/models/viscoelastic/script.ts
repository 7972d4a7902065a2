import type { ScriptSpec } from '../../scripts/spec';
import { type ViscoelasticParams, constitution, exactViscousStrain, initialViscousStrain } from './model';

/** The load as an expression: σ0 while loaded in creep, ε0, or ε0 sin ωt; and its rate. */
function loadExpressions(p: ViscoelasticParams): { u: string; du: string } {
  if (p.test === 'creep') return { u: 'sigma0 * loaded', du: '0' };
  if (p.test === 'relaxation') return { u: 'eps0', du: '0' };
  return { u: 'eps0 * sin(omega * t)', du: 'eps0 * omega * cos(omega * t)' };
}

/**
 * The closed form of ε_v as an expression, as `exactViscousStrain` computes it: the transient and
 * steady cycle of the dynamic test, or the step load and its removal at t_unload (the mode
 * `loaded` switches there).
 */
function exactExpression(p: ViscoelasticParams): { expr: string; constants: { name: string; value: number }[] } {
  const { lambda } = constitution(p);
  if (p.solid === 'kelvin-voigt' && p.test !== 'creep') return { expr: 'u', constants: [] };
  if (p.test === 'dynamic') {
    const { kappa } = constitution(p);
    const scale = (kappa * p.eps0) / (lambda * lambda + p.omega * p.omega);
    return {
      expr: 'scale * (rate_v * sin(omega * t) - omega * cos(omega * t)) + scale * omega * exp(-rate_v * t)',
      constants: [{ name: 'scale', value: scale }],
    };
  }
  const U = p.test === 'creep' ? p.sigma0 : p.eps0;
  const tu = p.test === 'creep' && p.t_unload > 0 ? p.t_unload : 0;
  const atUnload = tu > 0 ? exactViscousStrain(p)(tu) : 0;
  const constants = [
    { name: 'U', value: U },
    { name: 'tu', value: tu },
    { name: 'vu', value: atUnload },
  ];
  if (lambda === 0) return { expr: 'loaded * (v0 + kappa * U * t) + (1 - loaded) * vu', constants };
  return {
    expr: 'loaded * (v0 * exp(-rate_v * t) + kappa * U / rate_v * (1 - exp(-rate_v * t))) + (1 - loaded) * vu * exp(-rate_v * (t - tu))',
    constants,
  };
}

/** ε̇_v = −λ ε_v + κ u + μ u̇, with σ and ε linear in ε_v, u and u̇ (see `constitution`). */
export const viscoelasticScript: ScriptSpec<ViscoelasticParams> = (p) => {
  const { lambda, kappa, mu, stress, strain } = constitution(p);
  const { u, du } = loadExpressions(p);
  const exact = exactExpression(p);
  return {
    constants: [
      { name: 'rate_v', value: lambda, note: 'the decay rate of the dashpot strain (1/s)' },
      { name: 'kappa', value: kappa },
      { name: 'mu', value: mu },
      { name: 'sv', value: stress.v, note: 'σ = sv ε_v + su u + sdu du' },
      { name: 'su', value: stress.u },
      { name: 'sdu', value: stress.du },
      { name: 'ev', value: strain.v, note: 'ε = ev ε_v + eu u' },
      { name: 'eu', value: strain.u },
      { name: 'sigma0', value: p.sigma0 },
      { name: 'eps0', value: p.eps0 },
      { name: 'omega', value: p.omega },
      { name: 'v0', value: initialViscousStrain(p) },
      ...exact.constants,
    ],
    state: [{ name: 'eps_v', initial: 'v0', rate: '-rate_v * eps_v + kappa * u + mu * du' }],
    modes: [{ name: 'loaded' }],
    let: [
      { name: 'u', expr: u },
      { name: 'du', expr: du },
      { name: 'sigma', expr: 'sv * eps_v + su * u + sdu * du' },
      { name: 'eps', expr: 'ev * eps_v + eu * u' },
      { name: 'v_exact', expr: exact.expr },
    ],
    observables: [
      'sigma',
      'eps',
      'eps / sigma0',
      'sigma / eps0',
      'sv * v_exact + su * u + sdu * du',
      'ev * v_exact + eu * u',
    ],
    timeEvents:
      p.test === 'creep' && p.t_unload > 0 ? [{ name: 'unload', time: p.t_unload, modes: { loaded: 0 } }] : [],
  };
};
