import type { ScriptSpec } from '../../scripts/spec';
import type { MotorParams } from './model';

/** The armature circuit and the rotor, and the exact motion from the exponential of (ω, i, angle, 1). */
export const motorScript: ScriptSpec<MotorParams> = (p) => ({
  constants: (['R', 'L', 'kv', 'kt', 'I', 'B', 'V', 'omega0', 'i0'] as const).map((name) => ({ name, value: p[name] })),
  state: [
    { name: 'omega', initial: 'omega0', rate: '(kt * i - B * omega) / I' },
    { name: 'i', initial: 'i0', rate: '(V - R * i - kv * omega) / L' },
  ],
  observables: ['kt * i', 'kv * omega', 'angle_e', 'omega_e', 'i_e'],
  exact: {
    names: ['omega_e', 'i_e', 'angle_e', 'one_e'],
    matrix: [
      ['-B / I', 'kt / I', '0', '0'],
      ['-kv / L', '-R / L', '0', 'V / L'],
      ['1', '0', '0', '0'],
      ['0', '0', '0', '0'],
    ],
    initial: ['omega0', 'i0', '0', '1'],
  },
});
