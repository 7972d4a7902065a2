import type { ScriptEvent, ScriptSpec } from '../../scripts/spec';
import { G, type TankParams, tankFlows } from './model';

/** Reaching 0 or the rim, each switching its mode, while neither holds. */
const tankEvents: readonly ScriptEvent[] = [
  {
    name: 'empty',
    value: 'h',
    direction: -1,
    when: { empty: 0, full: 0 },
    jump: { state: { h: '0' }, modes: { empty: 1 } },
  },
  {
    name: 'overflow',
    value: 'h - H',
    direction: 1,
    when: { empty: 0, full: 0 },
    jump: { state: { h: 'H' }, modes: { full: 1 } },
  },
];

/** The mass balance with its bounds: the modes `empty` and `full` hold the level at 0 or at the rim. */
export const tankScript: ScriptSpec<TankParams> = (p) => {
  const { A, inflow, pumped, gravity } = tankFlows(p);
  return {
    constants: [
      { name: 'A', value: A, note: 'π D² / 4' },
      { name: 'H', value: p.H },
      { name: 'h0', value: p.h0 },
      { name: 'Q_in', value: inflow, note: 'π d1² / 4 · v1' },
      { name: 'pumped', value: pumped, note: 'the prescribed outflows, a_i v_i' },
      { name: 'c', value: gravity, note: 'Torricelli: Cd · π d3² / 4 · √(2g), 0 when outlet 3 is pumped' },
      { name: 'Cd', value: p.Cd },
      { name: 'g', value: G },
      { name: 'v3', value: p.v3 },
    ],
    state: [{ name: 'h', initial: 'h0', rate: '(1 - empty - full) * (Q_in - demand) / A' }],
    modes: [{ name: 'empty' }, { name: 'full' }],
    let: [
      // √|h|: the level's continuation just below 0 stays smooth, so that the empty event is found.
      { name: 'demand', expr: 'pumped + c * sqrt(abs(h))' },
      { name: 'taken', expr: 'empty * min(Q_in, pumped) + (1 - empty) * demand' },
    ],
    observables: [
      '(1 - empty - full) * (Q_in - taken) / A',
      'A * h',
      'Q_in',
      'taken',
      'full * max(0, Q_in - taken)',
      p.outflow === 'torricelli' ? 'Cd * sqrt(2 * g * max(0, h))' : 'v3',
    ],
    events: tankEvents,
    maxStep: 5,
  };
};
