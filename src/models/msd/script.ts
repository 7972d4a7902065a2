import type { ScriptSpec } from '../../scripts/spec';
import type { MsdParams } from './model';

/** m z̈ + c ż + k z = F(t), and z_exact from the exponential of the system with the drive as two more states. */
export const msdScript: ScriptSpec<MsdParams> = (p) => ({
  constants: [
    { name: 'm', value: p.m },
    { name: 'k', value: p.k },
    { name: 'c', value: p.c },
    { name: 'level', value: p.force === 'step' ? p.F0 : 0, note: `the step's F0 (force = ${p.force})` },
    { name: 'swing', value: p.force === 'sine' ? p.F0 : 0, note: `the sine's F0 (force = ${p.force})` },
    { name: 'Omega', value: p.Omega },
    { name: 'z0', value: p.z0 },
    { name: 'v0', value: p.v0 },
  ],
  state: [
    { name: 'z', initial: 'z0', rate: 'v' },
    { name: 'v', initial: 'v0', rate: '(F - c * v - k * z) / m' },
  ],
  let: [{ name: 'F', expr: 'level + swing * sin(Omega * t)' }],
  observables: ['(m * v^2 + k * z^2) / 2', 'F', 'z_e'],
  // (z, v, sin Ωt, cos Ωt, 1): linear, so its exponential is the exact motion.
  exact: {
    names: ['z_e', 'v_e', 'sine_e', 'cosine_e', 'one_e'],
    matrix: [
      ['0', '1', '0', '0', '0'],
      ['-k / m', '-c / m', 'swing / m', '0', 'level / m'],
      ['0', '0', '0', 'Omega', '0'],
      ['0', '0', '-Omega', '0', '0'],
      ['0', '0', '0', '0', '0'],
    ],
    initial: ['z0', 'v0', '0', '1', '1'],
  },
  events: [{ name: 'turn', value: 'v', direction: 0 }],
});
