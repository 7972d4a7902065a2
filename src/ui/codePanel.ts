import type { OdeModel } from '../core/model';
import type { Language } from '../scripts';
import { h } from './dom';
import type { Lab } from './lab';
import { strings } from './strings';

/**
 * The code tab: a script in Python (solve_ivp) or MATLAB/Octave (ode45) that reproduces the current
 * run, rewritten on every restart while it is open, with a copy button. The generator (and mathjs's
 * parser) load only when the tab is first opened. A model without a script description says so.
 */
export function codePanel(lab: Lab): HTMLElement {
  const text = strings.scripts;
  const model = lab.model;
  const summary = h('summary', { text: text.title });
  const panel = h('details', { class: 'code-panel', 'data-testid': 'code-panel' }, summary);
  if (model.kind !== 'ode' || !model.script) {
    panel.append(
      h('p', {
        class: 'code-note',
        'data-testid': 'code-none',
        text: text.none(model.title, model.id, model.kind === 'table'),
      }),
    );
    return panel;
  }
  const ode: OdeModel = model;
  let language: Language = 'python';
  const tabs = (['python', 'octave'] as const).map((name) =>
    h('button', {
      type: 'button',
      role: 'tab',
      class: 'code-tab',
      'data-testid': `code-${name}`,
      'aria-selected': String(name === language),
      text: text.languages[name],
    }),
  );
  const copy = h('button', { type: 'button', class: 'code-copy', 'data-testid': 'copy-script', text: text.copy });
  const status = h('span', { class: 'code-status', role: 'status' });
  const note = h('p', { class: 'code-note' });
  const code = h('code', { 'data-testid': 'code-script' });
  const pre = h('pre', { class: 'code-script', tabindex: 0, 'aria-label': text.scriptLabel }, code);
  panel.append(
    h(
      'div',
      { class: 'code-bar' },
      h('div', { role: 'tablist', 'aria-label': text.languageLabel }, ...tabs),
      copy,
      status,
    ),
    note,
    pre,
  );

  let generator: typeof import('../scripts') | null = null;
  const write = () => {
    if (!panel.open || !generator) return;
    const solver = lab.solver ?? ode.solverDefaults;
    const { tEnd, every } = ode.defaults;
    const command = generator.runCommandLine(ode, lab.params, solver, tEnd, every);
    try {
      code.textContent = generator.generateScript(
        { model: ode, params: lab.params, solver, tEnd, every, command },
        language,
      );
      note.textContent = text.howToRun(language, ode.id, tEnd, every);
    } catch (error) {
      code.textContent = '';
      note.textContent = text.failed(error instanceof Error ? error.message : String(error));
    }
    status.textContent = '';
  };
  lab.listen(panel, 'toggle', () => {
    if (!panel.open || generator) return write();
    void import('../scripts').then((loaded) => {
      generator = loaded;
      write();
    });
  });
  tabs.forEach((tab, i) =>
    lab.listen(tab, 'click', () => {
      language = i === 0 ? 'python' : 'octave';
      tabs.forEach((other) => other.setAttribute('aria-selected', String(other === tab)));
      write();
    }),
  );
  lab.listen(copy, 'click', () => {
    navigator.clipboard.writeText(code.textContent ?? '').then(
      () => (status.textContent = text.copied),
      () => (status.textContent = text.copyFailed),
    );
  });
  lab.on('restart', write);
  return panel;
}
