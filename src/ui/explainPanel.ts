import katex from 'katex';
import { h } from './dom';
import type { Lab } from './lab';
import type { ModelView } from './modelView';

/** The model's equations (KaTeX) and the view's notes, rewritten for each run's parameters. */
export function explainPanel(lab: Lab, view: ModelView): HTMLElement {
  const equations = h('div', { class: 'equations' });
  for (const tex of view.equations)
    equations.insertAdjacentHTML('beforeend', katex.renderToString(tex, { displayMode: true, throwOnError: false }));
  const notes = h('div', { class: 'notes', 'data-testid': 'notes' });
  const write = () => {
    if (view.notes) notes.innerHTML = view.notes(lab.params, lab.analysis());
  };
  write();
  lab.on('restart', write);
  return h('section', { class: 'explain' }, h('h2', { text: 'Equations' }), equations, notes);
}
