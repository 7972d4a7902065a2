import type { ScriptSpec } from '../../scripts/spec';
import type { PulleyParams } from './model';

/** The pulleys' equations for the code tab and `simlab script`: the same Lagrange equations as model.ts. */
export const pulleyScript: ScriptSpec<PulleyParams> = (p) => ({
  constants: [
    { name: 'omega', value: p.omega },
    { name: 'x1', value: p.x1 },
    { name: 'x2', value: p.x2 },
    { name: 'v1', value: p.v1 },
    { name: 'v2', value: p.v2 },
  ],
  state: [
    { name: 'x1', initial: 'x1', rate: 'v1' },
    { name: 'x2', initial: 'x2', rate: 'v2' },
    { name: 'v1', initial: 'v1', rate: '-(4 * x1 * v1^2 + omega^2 * (x1 - x2 + 2 * x1 * s)) / (1 + 4 * x1^2)' },
    { name: 'v2', initial: 'v2', rate: '-(4 * x2 * v2^2 + omega^2 * (x2 - x1 + 2 * x2 * s)) / (1 + 4 * x2^2)' },
  ],
  let: [{ name: 's', expr: 'x1^2 + x2^2 + 2' }],
  observables: ['((1 + 4 * x1^2) * v1^2 + (1 + 4 * x2^2) * v2^2) / 2 + omega^2 * ((x1 - x2)^2 + s^2) / 2'],
  events: [{ name: 'poincare', value: 'v2', direction: 1 }],
});
