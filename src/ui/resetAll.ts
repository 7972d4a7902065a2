import { initialLabState } from '../store/urlState';
import { h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

/**
 * "Reset all": every parameter, the solver and the speed back to the model's defaults, and the run
 * from t = 0. Whether it plays is left as it is. The controls follow through the lab's reset.
 */
export function resetAllButton(lab: Lab): HTMLButtonElement {
  const button = h('button', {
    type: 'button',
    class: 'reset-all',
    'data-testid': 'reset-all',
    text: strings.resetAll.label,
    title: strings.resetAll.title,
  });
  lab.listen(button, 'click', () => {
    const { params, solver, speed } = initialLabState(lab.model);
    lab.report([]);
    lab.store.set({ params, solver, speed });
    lab.reset();
  });
  return button;
}
