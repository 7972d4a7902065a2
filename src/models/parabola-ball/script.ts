import type { ScriptSpec } from '../../scripts/spec';
import type { BallParams } from './model';

/** Ballistic flight, the floor y = a x² as a located event, and the reflection v − (1 + e)(v·n) n at each impact. */
export const ballScript: ScriptSpec<BallParams> = (p) => ({
  constants: [
    { name: 'a', value: p.a },
    { name: 'g', value: p.g },
    { name: 'e', value: p.e },
    { name: 'x0', value: p.x0 },
    { name: 'y0', value: p.y0 },
    { name: 'vx0', value: p.vx0 },
    { name: 'vy0', value: p.vy0 },
    { name: 'focus', value: '1 / (4 * a)', note: 'the parabola’s focus height, in K' },
  ],
  state: [
    { name: 'x', initial: 'x0', rate: 'vx' },
    { name: 'y', initial: 'y0', rate: 'vy' },
    { name: 'vx', initial: 'vx0', rate: '0' },
    { name: 'vy', initial: 'vy0', rate: '-g' },
  ],
  observables: ['(vx^2 + vy^2) / 2 + g * y', 'vx * (x * vy - (y - focus) * vx) + g * x^2 / 2'],
  events: [
    {
      name: 'bounce',
      value: 'y - a * x^2',
      direction: -1,
      jump: {
        let: [
          { name: 'length', expr: 'sqrt(4 * a^2 * x^2 + 1)' },
          { name: 'nx', expr: '-2 * a * x / length' },
          { name: 'ny', expr: '1 / length' },
          { name: 'vn', expr: 'vx * nx + vy * ny' },
        ],
        state: { vx: 'vx - (1 + e) * vn * nx', vy: 'vy - (1 + e) * vn * ny' },
      },
    },
  ],
  maxStep: 0.05,
  note: 'The naive method SimLab draws beside it is left out, as simlab run leaves it out; SimLab also stops a ball that slides, which this script does not check.',
});
