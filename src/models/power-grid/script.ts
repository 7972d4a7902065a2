import type { ScriptSpec } from '../../scripts/spec';
import type { GridParams } from './model';
import { networkOf, operatingPoint } from './network';

/**
 * Mi δ̈i + Di δ̇i = Pi − lines·Σj aij sin(δi − δj), the sum as sin δ ∘ (A cos δ) − cos δ ∘ (A sin δ);
 * `lines` drops to fault_factor while the fault (a mode switched by two time events) is on.
 */
export const gridScript: ScriptSpec<GridParams> = (p) => {
  const network = networkOf(p);
  const { n } = network;
  const capacity = Array.from({ length: n }, () => new Array<number>(n).fill(0));
  for (let l = 0; l < network.from.length; l++) {
    capacity[network.from[l]!]![network.to[l]!] = network.capacity[l]!;
    capacity[network.to[l]!]![network.from[l]!] = network.capacity[l]!;
  }
  const start = operatingPoint(network);
  const faulty = p.t_clear > p.t_fault;
  return {
    constants: [
      { name: 'inertia', value: Array.from(network.inertia) },
      { name: 'damping', value: Array.from(network.damping) },
      { name: 'power', value: Array.from(network.power) },
      { name: 'A', value: capacity, note: `line capacities (${n === 2 ? 'one line' : p.topology})` },
      { name: 'capacity_total', value: network.capacity.reduce((sum, a) => sum + a, 0) },
      { name: 'fault_factor', value: p.fault_factor },
      {
        name: 'delta_0',
        value: Array.from(start.delta),
        note: "SimLab's synchronous operating point (Newton on the power flow)",
      },
      { name: 'frequency_0', value: start.frequency, note: 'the common frequency deviation there' },
    ],
    state: [
      { name: 'delta', size: n, initial: 'delta_0', rate: 'domega' },
      {
        name: 'domega',
        size: n,
        initial: 'frequency_0 + 0 * delta_0',
        rate: '(power - damping * domega - lines * (sin(delta) * matmul(A, cos(delta)) - cos(delta) * matmul(A, sin(delta)))) / inertia',
      },
    ],
    modes: [{ name: 'fault' }],
    let: [{ name: 'lines', expr: '1 + fault * (fault_factor - 1)' }],
    observables: [
      'delta[1] - delta[2]',
      'lines * (capacity_total - (dot(cos(delta), matmul(A, cos(delta))) + dot(sin(delta), matmul(A, sin(delta)))) / 2) + dot(inertia, domega^2) / 2 - dot(power, delta)',
    ],
    timeEvents: faulty
      ? [
          { name: 'fault', time: p.t_fault, modes: { fault: 1 } },
          { name: 'clear', time: p.t_clear, modes: { fault: 0 } },
        ]
      : [],
  };
};
