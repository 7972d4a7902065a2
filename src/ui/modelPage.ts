import type { ModelEntry } from '../models/registry';
import type { LabState } from '../store/urlState';
import { alertPanel } from './alertPanel';
import { controlsPanel } from './controlsPanel';
import { h } from './dom';
import { explainPanel } from './explainPanel';
import { codePanel } from './codePanel';
import { bindKeys } from './keys';
import { Lab } from './lab';
import type { ViewContext } from './modelView';
import { closedFormPlots } from './plots';
import { plotsPanel } from './plotsPanel';
import { readoutsPanel } from './readouts';
import { solverPanel } from './solverPanel';
import { stagePanel } from './stagePanel';
import { strings } from './strings';
import { sweepPanel } from './sweepPanel';
import type { Theme } from './theme';
import { transportPanel } from './transport';
import { syncUrl } from './urlSync';

export interface ModelPageOptions {
  readonly entry: ModelEntry;
  readonly state: LabState;
  readonly errors: readonly string[];
  readonly embed: boolean;
  readonly theme: Theme;
}

/**
 * A model's page: one lab, and the panels that show and drive it (stage, transport, controls,
 * readouts, plots, equations), laid out by the stylesheet. Returns the lab; its `dispose()` ends it all.
 */
export async function mountModelPage(root: HTMLElement, options: ModelPageOptions): Promise<Lab> {
  const { entry, theme } = options;
  const { model } = entry;
  const createView = await entry.loadView();
  const lab = new Lab(entry, options.state, theme, options.embed ? { embed: '1' } : {});
  const context: ViewContext = {
    theme,
    params: () => lab.params,
    solver: () => lab.solver,
    interact: (action) => lab.interact(action),
    invalidatePlots: () => lab.invalidatePlots(),
    onDispose: (teardown) => lab.own(teardown),
  };
  const view = createView(context);

  const alert = alertPanel(lab);
  const { stage, notices } = stagePanel(lab, view);
  const sweep = view.sweep ? sweepPanel(lab, view.sweep) : null;
  const plots = plotsPanel(lab, [...view.plots, ...closedFormPlots(model), ...(sweep ? [sweep.plot] : [])]);
  const share = h('a', { class: 'share', href: '#', 'data-testid': 'share', text: strings.shareLink });
  // The page's own buttons (share, export, present, fullscreen, theme), each part adding its own.
  const actions = h('div', { class: 'page-actions', role: 'toolbar', 'aria-label': 'Page' }, share);

  root.replaceChildren(
    h(
      'header',
      { class: 'topbar' },
      h('a', { href: './', class: 'brand', text: strings.brand }),
      h('span', { class: 'crumb', text: `Chapter ${model.chapter} · ${model.chapterTitle}` }),
      h('h1', { text: model.title }),
      actions,
    ),
    alert,
    h(
      'main',
      { class: 'model-page' },
      h('section', { class: 'stage-panel' }, stage, transportPanel(lab), ...notices, sweep?.element),
      h(
        'aside',
        { class: 'controls', 'aria-label': 'Controls' },
        ...controlsPanel(lab, view),
        solverPanel(lab),
        readoutsPanel(lab),
      ),
      plots.element,
      explainPanel(lab, view),
    ),
  );
  // The code tab sits with the equations it prints.
  root.querySelector('.explain')?.append(codePanel(lab));
  document.body.classList.toggle('embed', options.embed);
  lab.own(() => document.body.classList.remove('embed'));
  lab.report(options.errors);
  syncUrl(lab, share);
  bindKeys(lab);

  // Start once Plotly is parsed, so that its one long task falls before the run, not during it.
  await plots.ready.catch(() => lab.report(['the plots could not load; the simulation runs without them']));
  lab.start();
  return lab;
}
