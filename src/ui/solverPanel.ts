import type { SolverSettings } from '../core/model';
import { solverSettingApplies, solverSpecs } from '../core/solverSettings';
import { ParamControl } from './controls';
import { h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

/** Method and tolerances, for models solved by the shared steppers; null for models with their own. */
export function solverPanel(lab: Lab): HTMLElement | null {
  const initial = lab.solver;
  if (!initial) return null;
  const sink = {
    change: (name: string, value: number | string) => lab.setSolver({ ...lab.solver!, [name]: value }),
    reject: (message: string) => lab.report([message]),
  };
  const controls = solverSpecs.map(
    (spec) => [spec.name, new ParamControl(spec, initial[spec.name as keyof SolverSettings], sink, 'solver')] as const,
  );
  // A reset drops what was typed and not entered, and shows the settings the run goes on with.
  lab.on('reset', (state) => {
    for (const [name, control] of controls) control.show(state.solver![name as keyof SolverSettings]);
  });
  // Settings the chosen method does not use are greyed out, as the method table says.
  lab.watch((state) => {
    const method = state.solver?.method;
    for (const [name, control] of controls)
      control.element.classList.toggle('inactive', method !== undefined && !solverSettingApplies(method, name));
  });
  return h(
    'fieldset',
    { class: 'group solver' },
    h('legend', { text: strings.solver }),
    ...controls.map(([, control]) => control.element),
  );
}
