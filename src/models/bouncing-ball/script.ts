import { hertzStiffness } from '../../core/hertz';
import type { ScriptEvent, ScriptSpec } from '../../scripts/spec';
import type { BouncingBallParams } from './model';

/** The contact and release events: the gap closing in flight and opening in contact, each switching the mode. */
export function contactEvents(gap: string): ScriptEvent[] {
  return [
    { name: 'contact', value: gap, direction: -1, when: { contact: 0 }, jump: { modes: { contact: 1 } } },
    { name: 'release', value: gap, direction: 1, when: { contact: 1 }, jump: { modes: { contact: 0 } } },
  ];
}

/** Flight under gravity, and in contact Hertz's force with Hunt–Crossley damping, the contact a mode. */
export const bouncingBallScript: ScriptSpec<BouncingBallParams> = (p) => ({
  constants: [
    { name: 'm', value: p.m },
    { name: 'R', value: p.R },
    { name: 'Estar', value: p.Estar },
    { name: 'g', value: p.g },
    { name: 'damping', value: p.damping },
    { name: 'z0', value: p.z0 },
    { name: 'v0', value: p.v0 },
    { name: 'stiffness', value: hertzStiffness(p.Estar, p.R), note: 'Hertz: (4/3) E* √R' },
  ],
  state: [
    { name: 'z', initial: 'z0', rate: 'v' },
    { name: 'v', initial: 'v0', rate: 'contact * stiffness / m * w^1.5 * (1 - 1.5 * damping * v) - g' },
  ],
  modes: [{ name: 'contact' }],
  let: [{ name: 'w', expr: 'max(0, R - z)' }],
  observables: ['m * v^2 / 2 + m * g * z + 0.4 * stiffness * w^2.5', 'w'],
  events: contactEvents('z - R'),
  maxStep: 0.01,
  note: `SimLab also stops a release too slight to tell from the next contact, which this script does not check.`,
});
