import { hertzStiffness } from '../../core/hertz';
import type { ScriptSpec } from '../../scripts/spec';
import { contactEvents } from '../bouncing-ball/script';
import type { BouncingPendulumParams } from './model';

/** The pendulum, the wall's Hertz force through its lever arm L cos θ while in contact, and the drive from t_ext. */
export const bouncingPendulumScript: ScriptSpec<BouncingPendulumParams> = (p) => {
  const { g, L, theta0, omega0, A, t_ext } = p;
  return {
    constants: [
      { name: 'g', value: g },
      { name: 'L', value: L },
      { name: 'm', value: p.m },
      { name: 'R', value: p.R },
      { name: 'Estar', value: p.Estar },
      { name: 'alpha', value: p.alpha },
      { name: 'xw', value: p.xw },
      { name: 'A', value: A },
      { name: 'Omega', value: p.Omega },
      { name: 'theta0', value: theta0 },
      { name: 'omega0', value: omega0 },
      { name: 'stiffness', value: hertzStiffness(p.Estar, p.R), note: 'Hertz: (4/3) E* √R' },
    ],
    state: [
      { name: 'theta', initial: 'theta0', rate: 'omega' },
      {
        name: 'omega',
        initial: 'omega0',
        rate: '-g / L * sin(theta) - alpha * omega + drive * A * cos(Omega * t) + contact * stiffness / (m * L) * w^1.5 * cos(theta)',
      },
    ],
    modes: [{ name: 'contact' }, { name: 'drive' }],
    let: [{ name: 'w', expr: 'max(0, R - (L * sin(theta) - xw))' }],
    observables: ['m * L^2 * omega^2 / 2 + 2 * m * g * L * sin(theta / 2)^2 + 0.4 * stiffness * w^2.5', 'w'],
    events: contactEvents('L * sin(theta) - xw - R'),
    timeEvents: A > 0 ? [{ name: 'drive', time: t_ext, modes: { drive: 1 } }] : [],
    maxStep: 0.02,
    note: 'SimLab also stops a release too slight to tell from the next contact, which this script does not check.',
  };
};
