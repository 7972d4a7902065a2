import type { Tableau } from './tableau';

/** The classic fourth-order Runge–Kutta method, fixed step, with a cubic Hermite interpolant. */
export const rk4: Tableau = {
  name: 'rk4',
  title: 'Classic RK4 (fixed step)',
  order: 4,
  stages: 4,
  c: [0, 0.5, 0.5, 1],
  a: [[], [0.5], [0, 0.5], [0, 0, 1]],
  b: [1 / 6, 1 / 3, 1 / 3, 1 / 6],
  dense: { kind: 'hermite' },
};
