import type { SolverSettings } from '../core/model';
import { solverSpecs } from '../core/solverSettings';
import { ParamControl } from './controls';
import { h } from './dom';
import type { Lab } from './lab';

/** Whether a solver setting has any effect with a method (greyed out where not). */
const settingApplies = (method: string, name: string) => name !== 'dt' || method === 'rk4';

/** Method and tolerances, for models solved by the shared steppers; null for models with their own. */
export function solverPanel(lab: Lab): HTMLElement | null {
  const initial = lab.solver;
  if (!initial) return null;
  const sink = {
    change: (name: string, value: number | string) => lab.setSolver({ ...lab.solver!, [name]: value } as SolverSettings),
    reject: (message: string) => lab.report([message]),
  };
  const controls = solverSpecs.map((spec) => [spec.name, new ParamControl(spec, initial[spec.name as keyof SolverSettings], sink, 'solver')] as const);
  lab.watch((state) => {
    for (const [name, control] of controls) control.element.classList.toggle('inactive', !settingApplies(state.solver?.method ?? '', name));
  });
  return h('fieldset', { class: 'group solver' }, h('legend', { text: 'Solver' }), ...controls.map(([, control]) => control.element));
}
