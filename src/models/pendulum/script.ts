import type { ScriptSpec } from '../../scripts/spec';
import type { PendulumParams } from './model';

/** θ̈ + αθ̇ + (g/L) sin θ = A cos Ωt, and the small-angle motion from the exponential of its linear system. */
export const pendulumScript: ScriptSpec<PendulumParams> = (p) => ({
  constants: [
    { name: 'g', value: p.g },
    { name: 'L', value: p.L },
    { name: 'alpha', value: p.alpha },
    { name: 'A', value: p.A },
    { name: 'Omega', value: p.Omega },
    { name: 'theta0', value: p.theta0 },
    { name: 'omega0', value: p.omega0 },
  ],
  state: [
    { name: 'theta', initial: 'theta0', rate: 'omega' },
    { name: 'omega', initial: 'omega0', rate: 'A * cos(Omega * t) - alpha * omega - g / L * sin(theta)' },
  ],
  observables: ['L^2 * omega^2 / 2 + 2 * g * L * sin(theta / 2)^2', 'theta_e'],
  // (θ, ω, sin Ωt, cos Ωt) of θ̈ + αθ̇ + (g/L)θ = A cos Ωt: linear, so its exponential is the exact small-angle motion.
  exact: {
    names: ['theta_e', 'omega_e', 'sine_e', 'cosine_e'],
    matrix: [
      ['0', '1', '0', '0'],
      ['-g / L', '-alpha', '0', 'A'],
      ['0', '0', '0', 'Omega'],
      ['0', '0', '-Omega', '0'],
    ],
    initial: ['theta0', 'omega0', '0', '1'],
  },
  events: [
    { name: 'turn', value: 'omega', direction: 0 },
    { name: 'strobe', value: 'sin(Omega * t / 2)', direction: 0 },
  ],
  ...(p.Omega > 0 ? { maxStep: Math.PI / (2 * p.Omega) } : {}),
});
