import type { ScriptSpec } from '../../scripts/spec';
import type { TwoCartsParams } from './model';

/** M ẍ + B ẋ + K x = 0, and the exact motion as the exponential of its state matrix. */
export const twoCartsScript: ScriptSpec<TwoCartsParams> = (p) => ({
  constants: (['m1', 'm2', 'k1', 'k2', 'k3', 'b1', 'b2', 'b3', 'x1', 'x2', 'v1', 'v2'] as const).map((name) => ({
    name,
    value: p[name],
  })),
  state: [
    { name: 'x1', initial: 'x1', rate: 'v1' },
    { name: 'x2', initial: 'x2', rate: 'v2' },
    { name: 'v1', initial: 'v1', rate: '(-(k1 + k2) * x1 + k2 * x2 - (b1 + b2) * v1 + b2 * v2) / m1' },
    { name: 'v2', initial: 'v2', rate: '(k2 * x1 - (k2 + k3) * x2 + b2 * v1 - (b2 + b3) * v2) / m2' },
  ],
  observables: ['(m1 * v1^2 + m2 * v2^2 + k1 * x1^2 + k2 * (x2 - x1)^2 + k3 * x2^2) / 2', 'x1_e', 'x2_e'],
  exact: {
    names: ['x1_e', 'x2_e', 'v1_e', 'v2_e'],
    matrix: [
      ['0', '0', '1', '0'],
      ['0', '0', '0', '1'],
      ['-(k1 + k2) / m1', 'k2 / m1', '-(b1 + b2) / m1', 'b2 / m1'],
      ['k2 / m2', '-(k2 + k3) / m2', 'b2 / m2', '-(b2 + b3) / m2'],
    ],
    initial: ['x1', 'x2', 'v1', 'v2'],
  },
});
