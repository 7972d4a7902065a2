import type { ScriptLet, ScriptSpec, ScriptState } from '../../scripts/spec';
import type { DoublePendulumParams } from './model';

/** The reader's (2.26) solved by Cramer's rule, for one pendulum whose state names carry `prefix`. */
function pendulum(prefix: string, theta2: string): { state: ScriptState[]; let: ScriptLet[] } {
  const n = (name: string) => `${prefix}${name}`;
  return {
    let: [
      { name: n('s'), expr: `sin(${n('theta1')} - ${n('theta2')})` },
      { name: n('c'), expr: `cos(${n('theta1')} - ${n('theta2')})` },
      { name: n('b1'), expr: `-l2 * ${n('omega2')}^2 * ${n('s')} - total * g * sin(${n('theta1')})` },
      { name: n('b2'), expr: `l1 * ${n('omega1')}^2 * ${n('s')} - g * sin(${n('theta2')})` },
      { name: n('det'), expr: `l1 * l2 * (m1 / m2 + ${n('s')}^2)` },
    ],
    state: [
      { name: n('theta1'), initial: 'theta1', rate: n('omega1') },
      { name: n('theta2'), initial: theta2, rate: n('omega2') },
      { name: n('omega1'), initial: 'omega1', rate: `(${n('b1')} * l2 - l2 * ${n('c')} * ${n('b2')}) / ${n('det')}` },
      {
        name: n('omega2'),
        initial: 'omega2',
        rate: `(total * l1 * ${n('b2')} - l1 * ${n('c')} * ${n('b1')}) / ${n('det')}`,
      },
    ],
  };
}

/** The energy of the pendulum whose state names carry `prefix`. */
const energy = (prefix: string) =>
  `(m1 + m2) * l1^2 * ${prefix}omega1^2 / 2 + m2 * l2^2 * ${prefix}omega2^2 / 2 + m2 * l1 * l2 * ${prefix}omega1 * ${prefix}omega2 * cos(${prefix}theta1 - ${prefix}theta2) + 2 * g * ((m1 + m2) * l1 * sin(${prefix}theta1 / 2)^2 + m2 * l2 * sin(${prefix}theta2 / 2)^2)`;

/** The pendulum and its twin, δ ahead in θ₂, integrated as one system so that both take the same steps. */
export const doublePendulumScript: ScriptSpec<DoublePendulumParams> = (p) => {
  const first = pendulum('', 'theta2');
  const twin = pendulum('twin_', 'theta2 + delta');
  const names = ['theta1', 'theta2', 'omega1', 'omega2'];
  const wrapped = (name: string) =>
    name.startsWith('theta') ? `wrap(twin_${name} - ${name})` : `(twin_${name} - ${name})`;
  return {
    constants: [
      { name: 'm1', value: p.m1 },
      { name: 'm2', value: p.m2 },
      { name: 'l1', value: p.l1 },
      { name: 'l2', value: p.l2 },
      { name: 'g', value: p.g },
      { name: 'theta1', value: p.theta1 },
      { name: 'theta2', value: p.theta2 },
      { name: 'omega1', value: p.omega1 },
      { name: 'omega2', value: p.omega2 },
      { name: 'delta', value: p.delta },
      { name: 'total', value: '(m1 + m2) / m2' },
    ],
    state: [...first.state, ...twin.state],
    let: [...first.let, ...twin.let],
    observables: [energy(''), energy('twin_'), `sqrt(${names.map((name) => `${wrapped(name)}^2`).join(' + ')})`],
  };
};
