import type { ScriptSpec } from '../../scripts/spec';
import { type KuramotoParams, oscillatorsOf } from './model';

/**
 * θ̇ = ω + coupling (or with inertia M θ̈ + θ̇ = ω + coupling), the coupling through the mean field
 * or the ring's window sums. The frequencies and initial phases are SimLab's own, drawn from the
 * seed, and written into the script as numbers: the same oscillators, not a re-draw.
 */
export const kuramotoScript: ScriptSpec<KuramotoParams> = (p) => {
  const { omega, theta0 } = oscillatorsOf(p);
  const ring = p.coupling === 'ring';
  const coupling = ring
    ? 'K / (2 * k) * ((ringsum(sin(theta), k) - sin(theta)) * cos(theta) - (ringsum(cos(theta), k) - cos(theta)) * sin(theta))'
    : 'K * (S * cos(theta) - C * sin(theta))';
  const inertia = p.M > 0;
  return {
    constants: [
      { name: 'N', value: p.N },
      { name: 'K', value: p.K },
      ...(ring ? [{ name: 'k', value: p.k_neighbors }] : []),
      ...(inertia ? [{ name: 'M', value: p.M }] : []),
      {
        name: 'omega',
        value: Array.from(omega),
        note: `natural frequencies: SimLab's draw (${p.dist}, γ = ${p.gamma}, ${p.sampling}, seed ${p.seed})`,
      },
      { name: 'theta_0', value: Array.from(theta0), note: `initial phases from the same seed` },
    ],
    state: inertia
      ? [
          { name: 'theta', size: p.N, initial: 'theta_0', rate: 'dtheta' },
          { name: 'dtheta', size: p.N, initial: 'omega', rate: `(omega + ${coupling} - dtheta) / M` },
        ]
      : [{ name: 'theta', size: p.N, initial: 'theta_0', rate: `omega + ${coupling}` }],
    let: [
      { name: 'S', expr: 'mean(sin(theta))' },
      { name: 'C', expr: 'mean(cos(theta))' },
    ],
    observables: ['hypot(S, C)', 'atan2(S, C)'],
  };
};
